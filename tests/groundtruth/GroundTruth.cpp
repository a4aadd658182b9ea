// Long-double ray-plane ground truth (see GroundTruth.h); standard library only.
#include "GroundTruth.h"

#include <cmath>

namespace gt {

V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 scale(V3 a, Real s) { return {a.x * s, a.y * s, a.z * s}; }
Real dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Real length(V3 a) { return std::sqrt(dot(a, a)); }

namespace {

Q mul(Q a, Q b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

}  // namespace

V3 rotate(Q q, V3 v) {
  const Real n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q = {q.w / n, q.x / n, q.y / n, q.z / n};
  const Q p{0, v.x, v.y, v.z};
  const Q conj{q.w, -q.x, -q.y, -q.z};
  const Q r = mul(mul(q, p), conj);
  return {r.x, r.y, r.z};
}

V3 eyeInRoom(V3 headPosition, Q headOrientation, V3 eyeInHead) {
  return add(headPosition, rotate(headOrientation, eyeInHead));
}

Hit hitWall(const Wall& w, V3 eye, V3 point) {
  Hit h;
  const V3 ex = sub(w.lowerRight, w.lowerLeft);
  const V3 ey = sub(w.upperLeft, w.lowerLeft);
  const V3 n = cross(ex, ey);
  const V3 dir = sub(point, eye);
  const Real denom = dot(n, dir);
  if (denom == 0) return h;
  const Real t = dot(n, sub(w.lowerLeft, eye)) / denom;
  h.t = t;
  h.inFront = t > 0;
  const V3 hit = add(eye, scale(dir, t));
  const V3 rel = sub(hit, w.lowerLeft);
  // Solve rel = u ex + v ey in the plane (2x2 normal equations; exact for a parallelogram).
  const Real a = dot(ex, ex), b = dot(ex, ey), c = dot(ey, ey);
  const Real p = dot(rel, ex), q = dot(rel, ey);
  const Real det = a * c - b * b;
  h.u = (p * c - q * b) / det;
  h.v = (a * q - b * p) / det;
  return h;
}

Pixel hitPixel(const Wall& w, V3 eye, V3 point) {
  const Hit h = hitWall(w, eye, point);
  Pixel px;
  px.inFront = h.inFront;
  px.x = h.u * w.pixelsX;
  px.y = (1 - h.v) * w.pixelsY;
  return px;
}

Real eyeDistance(const Wall& w, V3 eye) {
  const V3 n = cross(sub(w.lowerRight, w.lowerLeft), sub(w.upperLeft, w.lowerLeft));
  return dot(n, sub(eye, w.lowerLeft)) / length(n);
}

}  // namespace gt
