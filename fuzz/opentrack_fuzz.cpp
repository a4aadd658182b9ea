// Fuzz target for the opentrack UDP decoder: a datagram gives one finite unit-quaternion pose or one rejection.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/OpenTrackDecoder.h"

namespace {

struct CheckingSink final : cavern::MeasurementSink {
  int pushed = 0, rejected = 0;
  void push(const cavern::TrackerMeasurement& m) override {
    const auto& p = m.trackerFromSensor;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z)) std::abort();
    const auto& q = p.orientation;
    if (!(std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) <= 1e-9)) std::abort();
    ++pushed;
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
    ++rejected;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  CheckingSink sink;
  const bool ok = cavern::decodeOpenTrackDatagram(data, size, 1.0, sink);
  if (ok ? (sink.pushed != 1 || sink.rejected != 0) : (sink.pushed != 0 || sink.rejected != 1)) std::abort();
  if (ok && size != cavern::OPENTRACK_PACKET_SIZE) std::abort();
  return 0;
}
