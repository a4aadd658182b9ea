// Fuzz target for the VRPN stream decoder: any byte stream, split anywhere, gives finite poses or rejections, never a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/VrpnProtocol.h"

#include "CheckingSink.h"

namespace {

// The common checks, and this decoder's own.
struct CheckingSink final : fuzzcheck::CheckingSink {
  void check(const cavern::TrackerMeasurement& m) override {
    if (!std::isfinite(m.deviceTime)) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The whole stream at once, and the same stream split at a point the input chooses: the decoder
  // must give the same measurements however TCP cuts the bytes.
  CheckingSink whole, split;
  cavern::VrpnStreamDecoder a("Tracker0", std::nullopt), b("Tracker0", std::nullopt);
  const bool okA = a.feed(data, size, 1.0, whole);
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  bool okB = b.feed(data, cut, 1.0, split);
  if (okB) okB = b.feed(data + cut, size - cut, 1.0, split);
  if (okA != okB || whole.pushed != split.pushed || whole.rejected != split.rejected) std::abort();
  if (!okA && !a.failed()) std::abort();
  return 0;
}
