// Quaternion helpers: construction from w x y z, checked normalization, shortest-path slerp.
#pragma once

#include <optional>

#include "cavern/math/Types.h"

namespace cavern {

// Builds a quaternion from components written in cavern's order (w x y z).
inline Quatd quatFromWxyz(double w, double x, double y, double z) { return Quatd(w, x, y, z); }

// Normalizes q; empty if any component is non-finite or the norm is below 1e-12 (not a rotation).
std::optional<Quatd> normalizedRotation(const Quatd& q) noexcept;

// Spherical interpolation from a to b by s in [0,1], taking the shorter arc (q and -q are one
// rotation), falling back to normalized lerp when the two are within 1e-9 rad.
Quatd slerpShortest(const Quatd& a, const Quatd& b, double s) noexcept;

// Rotation of `angleRad` radians about the unit axis `axis`.
Quatd quatFromAxisAngle(const Vec3d& axis, double angleRad) noexcept;

}  // namespace cavern
