// Kooima's generalized perspective projection, in double, with the eye subtracted first.
#include "cavern/display/Projection.h"

#include <algorithm>
#include <cmath>


namespace cavern {

Mat4d offAxisReversedInfinite(double l, double r, double b, double t, double n) noexcept {
  Mat4d m(0.0);
  m[0][0] = 2.0 * n / (r - l);
  m[2][0] = (r + l) / (r - l);
  m[1][1] = 2.0 * n / (t - b);
  m[2][1] = (t + b) / (t - b);
  m[3][2] = n;     // z_clip = n, so z/w = n / -z_eye: 1 at the near plane, 0 at infinity
  m[2][3] = -1.0;  // w_clip = -z_eye
  return m;
}

namespace {

Plane planeThroughEye(const Vec3d& eye, const Vec3d& a, const Vec3d& b, const Vec3d& inside) noexcept {
  Vec3d n = glm::cross(a - eye, b - eye);
  const double len = glm::length(n);
  n /= len;
  Plane p = Plane::throughPoint(n, eye);
  if (p.signedDistance(inside) < 0) p = Plane{-p.normal, -p.offset};
  return p;
}

}  // namespace

ViewSpec computeViewSpec(const Screen& s, const Vec3d& eye, Eye which, double nearCap) noexcept {
  ViewSpec v;
  v.eye = which;
  v.eyeInRoom = eye;
  // Eye-to-corner vectors first, in double: everything after is eye-relative.
  const Vec3d va = s.lowerLeft - eye;
  const Vec3d vb = s.lowerRight - eye;
  const Vec3d vc = s.upperLeft - eye;
  const double d = -glm::dot(s.normal, va);
  v.distance = d;
  if (!(d > MIN_VISIBLE_DISTANCE) || !std::isfinite(d) || !isFinite(eye)) {
    v.visible = false;
    return v;
  }
  v.visible = true;
  const double n = std::min(nearCap, 0.5 * d);
  v.nearPlane = n;
  const double k = n / d;
  // Edge offsets in the screen basis, measured from the eye (metres on the screen plane).
  const double al = glm::dot(s.right, va), ar = glm::dot(s.right, vb);
  const double ab = glm::dot(s.up, va), at = glm::dot(s.up, vc);
  v.left = al * k;
  v.right = ar * k;
  v.bottom = ab * k;
  v.top = at * k;

  // eyeFromRoom: rows vr, vu, vn, after translating by -eye.
  Mat4d rot(1.0);
  for (int c = 0; c < 3; ++c) {
    rot[c][0] = s.right[c];
    rot[c][1] = s.up[c];
    rot[c][2] = s.normal[c];
  }
  Mat4d m = rot;
  m[3] = Vec4d(-glm::dot(s.right, eye), -glm::dot(s.up, eye), -glm::dot(s.normal, eye), 1.0);
  v.eyeFromRoom = m;

  // clipFromEye written in the n-free form (x and y do not depend on n): 2n/(r-l) = 2d/(ar-al),
  // (r+l)/(r-l) = (ar+al)/(ar-al); only the depth row uses n.
  Mat4d p(0.0);
  p[0][0] = 2.0 * d / (ar - al);
  p[2][0] = (ar + al) / (ar - al);
  p[1][1] = 2.0 * d / (at - ab);
  p[2][1] = (at + ab) / (at - ab);
  p[3][2] = n;
  p[2][3] = -1.0;
  v.clipFromEye = p;

  const Vec3d inside = s.centre() - s.normal * d;  // behind the screen, on the eye's axis side
  const Vec3d pa = s.lowerLeft, pb = s.lowerRight, pc = s.upperLeft, pd = s.upperRight();
  v.roomPlanes[0] = planeThroughEye(eye, pa, pc, inside);  // left
  v.roomPlanes[1] = planeThroughEye(eye, pb, pd, inside);  // right
  v.roomPlanes[2] = planeThroughEye(eye, pa, pb, inside);  // bottom
  v.roomPlanes[3] = planeThroughEye(eye, pc, pd, inside);  // top
  v.roomPlanes[4] = Plane::throughPoint(-s.normal, eye - s.normal * n);  // near
  return v;
}

}  // namespace cavern
