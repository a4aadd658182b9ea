// Axis-aligned boxes and bounding spheres for culling and scene placement.
#pragma once

#include <limits>

#include "cavern/math/Types.h"

namespace cavern {

struct Aabb {
  Vec3d lower{std::numeric_limits<double>::infinity()};
  Vec3d upper{-std::numeric_limits<double>::infinity()};

  bool empty() const noexcept { return !(lower.x <= upper.x && lower.y <= upper.y && lower.z <= upper.z); }
  void extend(const Vec3d& p) noexcept { lower = glm::min(lower, p); upper = glm::max(upper, p); }
  void extend(const Aabb& b) noexcept { if (!b.empty()) { extend(b.lower); extend(b.upper); } }
  Vec3d centre() const noexcept { return 0.5 * (lower + upper); }
  Vec3d extent() const noexcept { return upper - lower; }
  // The box of this box's eight corners under an affine transform.
  Aabb transformed(const Mat4d& m) const noexcept;
};

struct Sphere {
  Vec3d centre{0.0};
  double radius = -1.0;  // negative: empty
};

inline Sphere boundingSphere(const Aabb& b) noexcept {
  if (b.empty()) return Sphere{};
  return Sphere{b.centre(), 0.5 * glm::length(b.extent())};
}

}  // namespace cavern
