// A rigid pose: the position and orientation of one frame expressed in another (metres, unit quaternion).
#pragma once

#include "cavern/math/Types.h"

namespace cavern {

// Pose of frame B in frame A, read as "aFromB": maps B coordinates to A coordinates.
struct Pose {
  Vec3d position{0.0};               // origin of B in A coordinates, metres
  Quatd orientation{1.0, 0.0, 0.0, 0.0};  // rotation taking B axes to A axes, unit

  // p in B -> p in A
  Vec3d transformPoint(const Vec3d& p) const noexcept { return position + orientation * p; }
  Vec3d transformVector(const Vec3d& v) const noexcept { return orientation * v; }
  Mat4d matrix() const noexcept;
  Pose inverse() const noexcept;
  // (aFromB * bFromC) = aFromC
  Pose operator*(const Pose& bFromC) const noexcept {
    return Pose{transformPoint(bFromC.position), orientation * bFromC.orientation};
  }
};

}  // namespace cavern
