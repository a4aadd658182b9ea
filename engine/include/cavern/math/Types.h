// Vector, matrix and quaternion types used across cavern: GLM, double for set-up, float for streaming.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace cavern {

using Vec2d = glm::dvec2;
using Vec3d = glm::dvec3;
using Vec4d = glm::dvec4;
using Mat3d = glm::dmat3;
using Mat4d = glm::dmat4;  // column-major: m[column][row]
using Quatd = glm::dquat;  // glm::dquat(w, x, y, z)

using Vec2f = glm::vec2;
using Vec3f = glm::vec3;
using Vec4f = glm::vec4;
using Mat3f = glm::mat3;
using Mat4f = glm::mat4;

// Applies an affine 4x4 to a point (w = 1) and drops w.
inline Vec3d transformPoint(const Mat4d& m, const Vec3d& p) { return Vec3d(m * Vec4d(p, 1.0)); }
// Applies the linear part of a 4x4 to a direction (w = 0).
inline Vec3d transformVector(const Mat4d& m, const Vec3d& v) { return Vec3d(m * Vec4d(v, 0.0)); }

// True when every component is finite.
bool isFinite(const Vec3d& v) noexcept;
bool isFinite(const Mat4d& m) noexcept;
bool isFinite(const Mat4f& m) noexcept;

}  // namespace cavern
