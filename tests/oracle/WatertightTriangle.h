// Woop, Benthin and Wald's watertight ray-triangle test (JCGT 2013), in double with an exact-sign fallback.
#pragma once

#include <cmath>
#include <utility>

#include "cavern/math/Types.h"

namespace cavern::oracle {

// A ray prepared for the watertight test: the axis of largest |direction| becomes z (kz), x and
// y follow it cyclically (swapped when direction[kz] < 0 to keep the winding), and the shear
// (sx, sy, sz) maps the direction to (0, 0, 1). Every triangle is tested against the same
// sheared frame, so an edge shared by two triangles gives exactly opposite edge functions and
// a ray through it hits at least one of them (never slips through).
struct WatertightRay {
  Vec3d origin{0.0};     // room frame, metres
  Vec3d direction{0.0};  // room frame, any length (t is in units of it)
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 0;

  WatertightRay(const Vec3d& o, const Vec3d& d) : origin(o), direction(d) {
    const Vec3d a = glm::abs(d);
    kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0.0) std::swap(kx, ky);
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }
};

// a*b - c*d with an exact sign (Kahan's algorithm with fused multiply-adds; its relative error
// is below 2 ulp, and it returns exactly 0 only when a*b == c*d exactly).
inline double exactSignDifferenceOfProducts(double a, double b, double c, double d) noexcept {
  const double w = c * d;
  const double e = std::fma(-c, d, w);  // w - c*d, exactly
  const double f = std::fma(a, b, -w);  // a*b - w, rounded once
  return f + e;
}

// Where the ray meets a triangle: the ray parameter and the sign of the sheared determinant.
struct TriangleHit {
  bool hit = false;
  double t = 0;    // hit point = origin + t * direction
  double det = 0;  // U + V + W: > 0 or < 0 by the triangle's winding as seen along the ray
};

// The watertight test (no culling here: the caller decides by facing). Edges and vertices count
// as inside; a ray in the triangle's plane (det = 0) misses.
inline TriangleHit intersectWatertight(const WatertightRay& r, const Vec3d& v0, const Vec3d& v1,
                                       const Vec3d& v2) noexcept {
  const Vec3d a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
  const double ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const double bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const double cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  double u = cx * by - cy * bx;
  double v = ax * cy - ay * cx;
  double w = bx * ay - by * ax;
  // The paper's fallback: an edge function that is exactly zero in working precision is
  // recomputed (all three) in higher precision; here with an exact sign.
  if (u == 0.0 || v == 0.0 || w == 0.0) {
    u = exactSignDifferenceOfProducts(cx, by, cy, bx);
    v = exactSignDifferenceOfProducts(ax, cy, ay, cx);
    w = exactSignDifferenceOfProducts(bx, ay, by, ax);
  }
  TriangleHit h;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return h;
  const double det = u + v + w;
  if (det == 0.0) return h;
  const double az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const double t = (u * az + v * bz + w * cz) / det;
  h.hit = true;
  h.t = t;
  h.det = det;
  return h;
}

}  // namespace cavern::oracle
