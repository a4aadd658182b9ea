// The room-from-scene navigation transform and the motions that compose with it.
#include "cavern/nav/NavigationTransform.h"

#include <cmath>

#include "cavern/math/Quaternion.h"

namespace cavern {

Quatd NavigationTransform::rotation() const noexcept { return quatFromAxisAngle(up, yaw); }

Vec3d NavigationTransform::roomFromScenePoint(const Vec3d& p) const noexcept {
  return translation + rotation() * (scale * p);
}

Vec3d NavigationTransform::sceneFromRoomPoint(const Vec3d& p) const noexcept {
  return (glm::conjugate(rotation()) * (p - translation)) / scale;
}

Vec3d NavigationTransform::roomFromSceneVector(const Vec3d& v) const noexcept { return rotation() * (scale * v); }

Vec3d NavigationTransform::sceneFromRoomVector(const Vec3d& v) const noexcept {
  return (glm::conjugate(rotation()) * v) / scale;
}

Mat4d NavigationTransform::roomFromScene() const noexcept {
  const Mat3d r = glm::mat3_cast(rotation()) * scale;
  Mat4d m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c][row] = r[c][row];
  m[3] = Vec4d(translation, 1.0);
  return m;
}

Pose NavigationTransform::sceneFromRoomPose(const Pose& roomPose) const noexcept {
  return Pose{sceneFromRoomPoint(roomPose.position), glm::conjugate(rotation()) * roomPose.orientation};
}

void NavigationTransform::turnAbout(double angle, const Vec3d& pivot) noexcept {
  // p' = pivot + R(a) (p - pivot) applied after the current transform.
  const Quatd r = quatFromAxisAngle(up, angle);
  translation = pivot + r * (translation - pivot);
  yaw = std::remainder(yaw + angle, 2.0 * M_PI);
}

void NavigationTransform::scaleAbout(double factor, const Vec3d& pivot) noexcept {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  translation = pivot + factor * (translation - pivot);
  scale *= factor;
}

bool NavigationTransform::valid() const noexcept {
  const bool finite = std::isfinite(translation.x) && std::isfinite(translation.y) && std::isfinite(translation.z) &&
                      std::isfinite(yaw) && std::isfinite(scale);
  return finite && scale > 0.0 && std::abs(glm::length(up) - 1.0) < 1e-12;
}

}  // namespace cavern
