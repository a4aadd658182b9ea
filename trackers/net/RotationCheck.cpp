// rotationFromMatrix: orthonormality and handedness check, then quaternion extraction (glm) and normalization.
#include "RotationCheck.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "cavern/math/Quaternion.h"

namespace cavern::net {

std::optional<Quatd> rotationFromMatrix(const Mat3d& r, double tolerance) noexcept {
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(r[c][k])) return std::nullopt;
  const Mat3d g = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (std::fabs(g[c][k] - (c == k ? 1.0 : 0.0)) > tolerance) return std::nullopt;
  if (!(glm::determinant(r) > 0.0)) return std::nullopt;
  return normalizedRotation(glm::quat_cast(r));
}

}  // namespace cavern::net
