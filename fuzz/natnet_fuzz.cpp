// Fuzz target for the NatNet 3.x frame decoder: any datagram gives finite unit-quaternion rigid bodies or one rejection.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/NatNetDecoder.h"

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
  const int n = cavern::decodeNatNetPacket(data, size, 1.0, std::nullopt, sink);
  if (n < 0 ? (sink.rejected != 1 || sink.pushed != 0) : (sink.rejected != 0 || sink.pushed != n)) std::abort();
  return 0;
}
