// Fuzz target for the SpaceMouse driver: any report sequence gives six finite axes in [-1, 1] or rejects.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/hid/SixDofNavigation.h"
#include "cavern/trackers/hid/SpaceMouse.h"

using namespace cavern;
using namespace cavern::hid;

namespace {

struct CheckingSink final : MeasurementSink {
  SixDofNavigation nav;
  void push(const TrackerMeasurement& m) override {
    if (m.axisCount != 6 || m.hasOrientation || m.hasPosition) std::abort();
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(m.axes[i]) || m.axes[i] < -1.0f || m.axes[i] > 1.0f) std::abort();
    nav.apply(m, 0.016);
    const Pose& p = nav.roomFromScene();
    if (!std::isfinite(p.position.x) || !std::isfinite(p.orientation.w)) std::abort();
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // A stream of reports, each preceded by its length byte (so separate, combined and short reports mix).
  SpaceMouseDriver driver;
  CheckingSink sink;
  std::size_t at = 0;
  while (at < size) {
    const std::size_t n = data[at++];
    const std::size_t take = n < size - at ? n : size - at;
    driver.onReport(std::span<const uint8_t>(data + at, take), 0.0, sink);
    at += take;
  }
  // And the whole input as one report.
  driver.onReport(std::span<const uint8_t>(data, size), 0.0, sink);
  return 0;
}
