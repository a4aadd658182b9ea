// Private helper: a 3x3 matrix from a wire format accepted only when it is (close to) a proper rotation.
#pragma once

#include <optional>

#include "cavern/math/Types.h"

namespace cavern::net {

// The unit quaternion of r when r is orthonormal within `tolerance` (max |R^T R - I| entry; wire
// formats print 3-6 decimals) with determinant > 0; nullopt otherwise (also for NaN/Inf).
std::optional<Quatd> rotationFromMatrix(const Mat3d& r, double tolerance = 0.02) noexcept;

}  // namespace cavern::net
