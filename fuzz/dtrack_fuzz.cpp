// Fuzz target for the DTrack ASCII decoder: any datagram is decoded into finite, unit-quaternion measurements or rejected once.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cavern/trackers/net/DTrackDecoder.h"

namespace {

// Aborts on a measurement no pose source could use; counts rejections.
struct CheckingSink final : cavern::MeasurementSink {
  int pushed = 0, rejected = 0;
  void push(const cavern::TrackerMeasurement& m) override {
    const auto& p = m.trackerFromSensor;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z)) std::abort();
    const auto& q = p.orientation;
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) std::abort();
    if (std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) > 1e-9) std::abort();
    if (!m.hasPosition && !m.hasOrientation) std::abort();
    if (std::isfinite(m.latency) && !(m.hostTime <= m.arrivalTime)) std::abort();
    for (int i = 0; i < m.axisCount; ++i)
      if (!(m.axes[i] >= -1.0f && m.axes[i] <= 1.0f)) std::abort();
    if (m.axisCount < 0 || m.axisCount > 6) std::abort();
    ++pushed;
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
    ++rejected;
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
