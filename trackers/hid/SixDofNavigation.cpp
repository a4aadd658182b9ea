// Rate-controlled scene navigation from six device axes (dead zone, axis remap, exact rotation steps).
#include "cavern/trackers/hid/SixDofNavigation.h"

#include <algorithm>
#include <cmath>

#include "cavern/math/Quaternion.h"

namespace cavern::hid {

void SixDofNavigation::apply(const TrackerMeasurement& m, double dt) noexcept {
  if (m.axisCount < 6 || !(dt > 0.0) || !std::isfinite(dt)) return;
  auto axis = [&](int i) {
    const double v = std::isfinite(m.axes[i]) ? double(m.axes[i]) : 0.0;
    return std::abs(v) < mOptions.deadZone ? 0.0 : std::clamp(v, -1.0, 1.0);
  };
  const Vec3d move = mOptions.roomFromDeviceAxes * Vec3d(axis(0), axis(1), axis(2)) * (mOptions.metresPerSecond * dt);
  const Vec3d turn = mOptions.roomFromDeviceAxes * Vec3d(axis(3), axis(4), axis(5)) * (mOptions.radiansPerSecond * dt);
  // The viewer travels by `move` and turns by `turn`: the scene does the inverse about the room origin.
  Pose step;
  const double angle = glm::length(turn);
  if (angle > 0.0) step.orientation = quatFromAxisAngle(-turn / angle, angle);
  step.position = -move;
  mRoomFromScene = step * mRoomFromScene;
  mRoomFromScene.orientation = glm::normalize(mRoomFromScene.orientation);
}

}  // namespace cavern::hid
