// Transforming axis-aligned boxes.
#include "cavern/math/Bounds.h"

namespace cavern {

Aabb Aabb::transformed(const Mat4d& m) const noexcept {
  Aabb out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const Vec3d p((i & 1) ? upper.x : lower.x, (i & 2) ? upper.y : lower.y, (i & 4) ? upper.z : lower.z);
    out.extend(transformPoint(m, p));
  }
  return out;
}

}  // namespace cavern
