// Pose matrices and inverses.
#include "cavern/math/Pose.h"

#include <glm/gtc/quaternion.hpp>

namespace cavern {

Mat4d Pose::matrix() const noexcept {
  Mat4d m = Mat4d(glm::mat3_cast(orientation));
  m[3] = Vec4d(position, 1.0);
  return m;
}

Pose Pose::inverse() const noexcept {
  const Quatd inv = glm::conjugate(orientation);
  return Pose{-(inv * position), inv};
}

}  // namespace cavern
