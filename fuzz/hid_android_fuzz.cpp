// Fuzz target for the Android head-tracker driver: any input report is a finite unit-quaternion measurement or a reject.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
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

// The device (set up once): the reference descriptor and a valid description; the driver is
// started on it, then each fuzz input is one input report and, separately, a description report.
struct Fixture {
  ScriptedHidBackend backend;
  std::unique_ptr<HidDevice> handle;
  AndroidHeadTrackerDriver driver;
  Fixture() {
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
    handle = backend.openPath("fuzz");
    std::string error;
    if (!handle || !driver.start(*handle, 0.0, error)) std::abort();
  }
};

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static Fixture f;
  CheckingSink sink;
  f.driver.onReport(std::span<const uint8_t>(data, size), 1.0, sink);
  // The same bytes as a sensor description report: recognised or not, never a crash.
  (void)readAndroidSensorDescription(f.driver.layout(), std::span<const uint8_t>(data, size));
  return 0;
}
