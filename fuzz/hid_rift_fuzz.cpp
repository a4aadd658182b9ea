// Fuzz target for the Rift DK2/CV1 driver and its fusion: any report sequence gives finite unit orientations or rejects.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/hid/RiftDriver.h"

using namespace cavern;
using namespace cavern::hid;

namespace {

struct CheckingSink final : MeasurementSink {
  void push(const TrackerMeasurement& m) override {
    const Quatd& q = m.trackerFromSensor.orientation;
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) std::abort();
    if (std::abs(glm::length(q) - 1.0) > 1e-6) std::abort();
    if (!std::isfinite(m.deviceTime) || !std::isfinite(m.angularVelocity.x)) std::abort();
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The input is a stream of reports, 64 bytes each (the last one may be short).
  RiftDriver driver;
  CheckingSink sink;
  double t = 0.0;
  for (std::size_t at = 0; at < size; at += RIFT_SENSOR_REPORT_BYTES) {
    const std::size_t n = size - at < RIFT_SENSOR_REPORT_BYTES ? size - at : RIFT_SENSOR_REPORT_BYTES;
    driver.onReport(std::span<const uint8_t>(data + at, n), t, sink);
    t += 0.002;
  }
  (void)decodeRiftSensorReport(std::span<const uint8_t>(data, size), nullptr);
  return 0;
}
