// Building screens from corners and moving them between frames.
#include "cavern/display/Screen.h"

#include <cmath>

namespace cavern {

std::optional<Screen> Screen::fromCorners(const Vec3d& ll, const Vec3d& lr, const Vec3d& ul) noexcept {
  const Vec3d ex = lr - ll, ey = ul - ll;
  const double w = glm::length(ex), h = glm::length(ey);
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) return std::nullopt;
  const Vec3d n = glm::cross(ex, ey);
  const double nl = glm::length(n);
  if (!(nl > 1e-12 * w * h)) return std::nullopt;
  Screen s;
  s.lowerLeft = ll;
  s.lowerRight = lr;
  s.upperLeft = ul;
  s.right = ex / w;
  s.normal = n / nl;
  s.up = glm::cross(s.normal, s.right);  // exactly orthogonal to right, along ey when rectangular
  s.width = w;
  s.height = h;
  return s;
}

Screen Screen::transformed(const Pose& aFromThis) const noexcept {
  Screen s = *this;
  s.lowerLeft = aFromThis.transformPoint(lowerLeft);
  s.lowerRight = aFromThis.transformPoint(lowerRight);
  s.upperLeft = aFromThis.transformPoint(upperLeft);
  s.right = aFromThis.transformVector(right);
  s.up = aFromThis.transformVector(up);
  s.normal = aFromThis.transformVector(normal);
  return s;
}

}  // namespace cavern
