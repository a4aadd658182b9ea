// Quaternion normalization and interpolation in double.
#include "cavern/math/Quaternion.h"

#include <cmath>

namespace cavern {

std::optional<Quatd> normalizedRotation(const Quatd& q) noexcept {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    return std::nullopt;
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(n > 1e-12) || !std::isfinite(n)) return std::nullopt;
  return Quatd(q.w / n, q.x / n, q.y / n, q.z / n);
}

Quatd slerpShortest(const Quatd& a, const Quatd& bIn, double s) noexcept {
  Quatd b = bIn;
  double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (c < 0.0) {
    b = Quatd(-b.w, -b.x, -b.y, -b.z);
    c = -c;
  }
  if (c > 1.0) c = 1.0;
  const double theta = std::acos(c);
  double wa, wb;
  if (theta < 1e-9) {
    wa = 1.0 - s;
    wb = s;
  } else {
    const double st = std::sin(theta);
    wa = std::sin((1.0 - s) * theta) / st;
    wb = std::sin(s * theta) / st;
  }
  Quatd r(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
  const double n = std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
  return Quatd(r.w / n, r.x / n, r.y / n, r.z / n);
}

Quatd quatFromAxisAngle(const Vec3d& axis, double angleRad) noexcept {
  const double h = 0.5 * angleRad;
  const double s = std::sin(h);
  return Quatd(std::cos(h), axis.x * s, axis.y * s, axis.z * s);
}

}  // namespace cavern
