// Fuzz target for the DTrack ASCII decoder: any datagram is decoded into finite, unit-quaternion measurements or rejected once.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cavern/trackers/net/DTrackDecoder.h"

#include "CheckingSink.h"

namespace {

// Aborts on a measurement no pose source could use (the common checks, and this decoder's own).
struct CheckingSink final : fuzzcheck::CheckingSink {
  void check(const cavern::TrackerMeasurement& m) override {
    if (!m.hasPosition && !m.hasOrientation) std::abort();
    if (std::isfinite(m.latency) && !(m.hostTime <= m.arrivalTime)) std::abort();
    for (int i = 0; i < m.axisCount; ++i)
      if (!(m.axes[i] >= -1.0f && m.axes[i] <= 1.0f)) std::abort();
    if (m.axisCount < 0 || m.axisCount > 6) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string_view packet(reinterpret_cast<const char*>(data), size);
  CheckingSink all;
  const int n = cavern::decodeDTrackPacket(packet, 1.0, std::nullopt, all);
  // Exactly one of: rejected once with nothing pushed, or n pushed and no rejection.
  if (n < 0 ? (all.rejected != 1 || all.pushed != 0) : (all.rejected != 0 || all.pushed != n)) std::abort();
  CheckingSink one;
  const int m = cavern::decodeDTrackPacket(packet, 1.0, 0u, one);
  if ((m < 0) != (n < 0) || m > n) std::abort();
  return 0;
}
