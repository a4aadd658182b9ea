// Fuzz target for the Android head-tracker driver: any input report is a finite unit-quaternion measurement or a reject.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/ScriptedHid.h"

using namespace cavern;
using namespace cavern::hid;

namespace {

struct CheckingSink final : MeasurementSink {
  void push(const TrackerMeasurement& m) override {
    const Quatd& q = m.trackerFromSensor.orientation;
    if (!m.hasOrientation || !std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      std::abort();
    if (std::abs(glm::length(q) - 1.0) > 1e-9) std::abort();
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(m.angularVelocity[i]) || std::abs(m.angularVelocity[i]) > 32.0 + 1e-9) std::abort();
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The device: the reference descriptor, a valid description, then the fuzz input as its input
  // report and (separately) as its description feature report.
  ScriptedHidBackend backend;
  ScriptedDevice dev;
  dev.info.path = "fuzz";
  const auto desc = androidHeadTrackerReferenceDescriptor();
  dev.descriptor.assign(desc.begin(), desc.end());
  std::vector<uint8_t> description(40, 0);
  const char* text = "#AndroidHeadTracker#1.0";
  description[0] = 2;
  for (int i = 0; i < 23; ++i) description[std::size_t(1 + i)] = uint8_t(text[i]);
  dev.featureReports[2] = description;
  backend.plug(dev);
  auto handle = backend.openPath("fuzz");
  AndroidHeadTrackerDriver driver;
  std::string error;
  if (!handle || !driver.start(*handle, 0.0, error)) std::abort();
  CheckingSink sink;
  driver.onReport(std::span<const uint8_t>(data, size), 1.0, sink);

  // The same bytes as a sensor description report: recognised or not, never a crash.
  (void)readAndroidSensorDescription(driver.layout(), std::span<const uint8_t>(data, size));
  return 0;
}
