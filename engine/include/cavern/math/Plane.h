// An oriented plane n.x + d = 0 in double; positive distance is the inside / front half-space.
#pragma once

#include "cavern/math/Types.h"

namespace cavern {

struct Plane {
  Vec3d normal{0.0, 0.0, 1.0};  // unit normal, pointing into the kept half-space
  double offset = 0.0;          // d in n.x + d = 0, metres

  static Plane throughPoint(const Vec3d& unitNormal, const Vec3d& point) noexcept {
    return Plane{unitNormal, -glm::dot(unitNormal, point)};
  }
  double signedDistance(const Vec3d& p) const noexcept { return glm::dot(normal, p) + offset; }
};

}  // namespace cavern
