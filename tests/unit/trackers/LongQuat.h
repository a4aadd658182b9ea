// Independent long-double quaternion and rotation-matrix reference for the tracker tests (no engine code).
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace cavern_test {

using LD = long double;

struct LQuat {
  LD w = 1, x = 0, y = 0, z = 0;
};
struct LVec {
  LD x = 0, y = 0, z = 0;
};
using LMat = std::array<std::array<LD, 3>, 3>;  // m[row][column]

inline LQuat mul(const LQuat& a, const LQuat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline LQuat conj(const LQuat& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline LD dot(const LQuat& a, const LQuat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline LD norm(const LQuat& q) { return std::sqrt(dot(q, q)); }
inline LQuat normalized(const LQuat& q) {
  const LD n = norm(q);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
inline LQuat axisAngle(LVec axis, LD angle) {
  const LD n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const LD s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), axis.x * s, axis.y * s, axis.z * s};
}
// Angle (radians, in [0, pi]) of the rotation taking a to b, treating q and -q as one rotation.
inline LD angleBetween(const LQuat& a, const LQuat& b) {
  const LQuat r = mul(conj(normalized(a)), normalized(b));
  const LD v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  return 2 * std::atan2(v, std::fabs(r.w));
}
// Rotates v by the unit quaternion q as q v q*.
inline LVec rotate(const LQuat& q, const LVec& v) {
  const LQuat p = mul(mul(q, LQuat{0, v.x, v.y, v.z}), conj(q));
  return {p.x, p.y, p.z};
}
// The rotation matrix of a unit quaternion, written out from its definition (columns = rotated axes).
inline LMat matrix(const LQuat& q) {
  const LVec ex = rotate(q, {1, 0, 0}), ey = rotate(q, {0, 1, 0}), ez = rotate(q, {0, 0, 1});
  return {{{ex.x, ey.x, ez.x}, {ex.y, ey.y, ez.y}, {ex.z, ey.z, ez.z}}};
}
inline LMat mul(const LMat& a, const LMat& b) {
  LMat r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
inline LMat rotX(LD a) { return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }
inline LMat rotY(LD a) { return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }
inline LMat rotZ(LD a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }
inline LD maxAbsDiff(const LMat& a, const LMat& b) {
  LD m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m = std::fmax(m, std::fabs(a[i][j] - b[i][j]));
  return m;
}

// Reference slerp built from axis and angle: a * exp(s * log(a* b)) on the shorter arc.
inline LQuat slerpReference(LQuat a, LQuat b, LD s) {
  a = normalized(a);
  b = normalized(b);
  if (dot(a, b) < 0) b = {-b.w, -b.x, -b.y, -b.z};
  const LQuat r = mul(conj(a), b);
  const LD v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  if (v == 0) return a;
  const LD angle = 2 * std::atan2(v, r.w);
  return mul(a, axisAngle({r.x, r.y, r.z}, s * angle));
}

}  // namespace cavern_test
