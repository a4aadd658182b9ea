// Fuzz target for the VRPN stream decoder: any byte stream, split anywhere, gives finite poses or rejections, never a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/VrpnProtocol.h"

namespace {

struct CheckingSink final : cavern::MeasurementSink {
  int pushed = 0, rejected = 0;
  void push(const cavern::TrackerMeasurement& m) override {
    const auto& p = m.trackerFromSensor;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z)) std::abort();
    const auto& q = p.orientation;
    if (!(std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) <= 1e-9)) std::abort();
    if (!std::isfinite(m.deviceTime)) std::abort();
    ++pushed;
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
    ++rejected;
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
