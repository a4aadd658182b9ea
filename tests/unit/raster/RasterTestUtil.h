// Helpers for the rasterizer tests: scene building and independent references (exact integer
// coverage by the top-left rule, double-precision frusta, rays and polygon clipping).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cavern/raster/Rasterizer.h"

namespace rastertest {

using namespace cavern;
using namespace cavern::raster;

inline constexpr int64_t SUB = 256;  // the sub-pixel grid of the spec (8 bits)

// ---------------------------------------------------------------------------------------------
// Views.

// An "identity-like" clip matrix: clip = (x, y, n, -z) for an eye-frame vertex (x, y, z). A
// vertex meant to have clip coordinates (xc, yc, n, w) is given as eye position (xc, yc, -w),
// so tests choose w per vertex and pass through the production path unchanged.
inline Mat4f identityLikeClipFromEye(float nearPlane) {
  Mat4f m(0.0f);
  m[0][0] = 1.0f;
  m[1][1] = 1.0f;
  m[3][2] = nearPlane;
  m[2][3] = -1.0f;
  return m;
}

inline View makeView(int width, int height, ShadingMode mode, const Mat4f& clipFromEye) {
  View v;
  v.width = width;
  v.height = height;
  v.mode = mode;
  v.clipFromEye = clipFromEye;
  return v;
}

// The reversed-Z infinite off-axis frustum of the conventions, in double (written from the spec:
// x_c = a x + c z, y_c = b y + e z, z_c = n, w_c = -z).
struct Frustum {
  double l, r, b, t, n;
  double a() const { return 2 * n / (r - l); }
  double c() const { return (r + l) / (r - l); }
  double bb() const { return 2 * n / (t - b); }
  double e() const { return (t + b) / (t - b); }
  Mat4f clipFromEye() const {
    Mat4f m(0.0f);
    m[0][0] = float(a());
    m[2][0] = float(c());
    m[1][1] = float(bb());
    m[2][1] = float(e());
    m[3][2] = float(n);
    m[2][3] = -1.0f;
    return m;
  }
};

struct D3 {
  double x = 0, y = 0, z = 0;
};
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(D3 a) { return std::sqrt(dot(a, a)); }
inline D3 normalize(D3 a) { return a * (1.0 / length(a)); }

// The eye-frame ray direction through pixel position (px, py) (pixel centres at +0.5; y down).
inline D3 rayThroughPixel(const Frustum& f, int width, int height, double px, double py) {
  const double ndcX = 2.0 * px / width - 1.0;
  const double ndcY = 1.0 - 2.0 * py / height;
  return D3{(ndcX + f.c()) / f.a(), (ndcY + f.e()) / f.bb(), -1.0};
}

// Projection of an eye-frame point (z < 0) to pixel coordinates, in double.
inline void projectToPixel(const Frustum& f, int width, int height, D3 p, double& px, double& py) {
  const double w = -p.z;
  const double ndcX = (f.a() * p.x + f.c() * p.z) / w;
  const double ndcY = (f.bb() * p.y + f.e() * p.z) / w;
  px = (ndcX + 1.0) * 0.5 * width;
  py = (1.0 - ndcY) * 0.5 * height;
}

// ---------------------------------------------------------------------------------------------
// Meshes.

struct Mesh {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<float> uvs;
  std::vector<uint32_t> indices;

  uint32_t addVertex(double x, double y, double z) {
    positions.push_back(float(x));
    positions.push_back(float(y));
    positions.push_back(float(z));
    return uint32_t(positions.size() / 3 - 1);
  }
  uint32_t addVertex(D3 p) { return addVertex(p.x, p.y, p.z); }
  void addTriangle(uint32_t a, uint32_t b, uint32_t c) {
    indices.push_back(a);
    indices.push_back(b);
    indices.push_back(c);
  }
  DrawItem draw() const {
    DrawItem d;
    d.positions = positions.data();
    d.normals = normals.empty() ? nullptr : normals.data();
    d.uvs = uvs.empty() ? nullptr : uvs.data();
    d.indices = indices.data();
    d.vertexCount = uint32_t(positions.size() / 3);
    d.triangleCount = uint32_t(indices.size() / 3);
    return d;
  }
};

// Adds a vertex that, under the identity-like view, has clip w = w and lands at pixel position
// (px, py) of a width x height viewport (before snapping).
inline uint32_t addPixelVertex(Mesh& m, double px, double py, double w, int width, int height) {
  const double ndcX = 2.0 * px / width - 1.0;
  const double ndcY = 1.0 - 2.0 * py / height;
  return m.addVertex(ndcX * w, ndcY * w, -w);
}

// ---------------------------------------------------------------------------------------------
// Exact coverage references on the 8-bit sub-pixel grid (integer coordinates, y down).

struct IPoint {
  int64_t x = 0, y = 0;
};

inline int64_t cross(IPoint a, IPoint b, IPoint p) {  // (b - a) x (p - a)
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

inline IPoint pixelCentre(int i, int j) { return IPoint{SUB * i + SUB / 2, SUB * j + SUB / 2}; }

// D3D's top-left rule, stated geometrically: an edge is a top edge when it is horizontal and the
// rest of the triangle lies below it (larger y), a left edge when it is not horizontal and the
// rest of the triangle lies to its right (larger x at the same y).
inline bool isTopOrLeft(IPoint a, IPoint b, IPoint third) {
  if (a.y == b.y) return third.y > a.y;
  // Sign of (third.x - x on the edge at third.y), times the sign of (b.y - a.y) to stay exact.
  const int64_t s = (third.x - a.x) * (b.y - a.y) - (third.y - a.y) * (b.x - a.x);
  return (b.y > a.y) ? s > 0 : s < 0;
}

// Whether pixel centre p is covered by triangle (a, b, c) (either winding, nonzero area).
inline bool triangleCovers(IPoint a, IPoint b, IPoint c, IPoint p) {
  const IPoint v[3] = {a, b, c};
  const int64_t area = cross(a, b, c);
  if (area == 0) return false;
  for (int k = 0; k < 3; ++k) {
    const IPoint e0 = v[k], e1 = v[(k + 1) % 3], third = v[(k + 2) % 3];
    const int64_t e = cross(e0, e1, p) * (area > 0 ? 1 : -1);
    if (e < 0) return false;
    if (e == 0 && !isTopOrLeft(e0, e1, third)) return false;
  }
  return true;
}

// Whether pixel centre p is covered by the simple polygon poly (either orientation), with the
// top-left rule on its boundary. p must not be a vertex of the polygon.
inline bool polygonCovers(const std::vector<IPoint>& poly, IPoint p) {
  const size_t n = poly.size();
  int64_t area2 = 0;
  for (size_t i = 0; i < n; ++i) {
    const IPoint a = poly[i], b = poly[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
  }
  const int s = area2 > 0 ? 1 : -1;  // interior is where cross(a, b, p) has sign s
  bool inside = false;
  for (size_t i = 0; i < n; ++i) {
    const IPoint a = poly[i], b = poly[(i + 1) % n];
    const int64_t e = cross(a, b, p);
    const bool onSegment = e == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
                           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
    if (onSegment) {
      const int64_t dx = b.x - a.x, dy = b.y - a.y;
      if (dy == 0) return dx * s > 0;  // top edge: interior below
      return -dy * s > 0;              // left edge: interior to the right
    }
    // Crossing test with the ray towards +x.
    if ((a.y > p.y) != (b.y > p.y)) {
      // x of the edge at p.y compared with p.x, exactly: sign(p.x - xEdge) * sign(b.y - a.y).
      const int64_t t = (p.x - a.x) * (b.y - a.y) - (p.y - a.y) * (b.x - a.x);
      if ((b.y > a.y) ? t < 0 : t > 0) inside = !inside;
    }
  }
  return inside;
}

// Snapped position of a pixel coordinate, the spec's way: nearest 1/256 px.
inline int64_t snap(double pixel) { return int64_t(std::llround(pixel * double(SUB))); }

// ---------------------------------------------------------------------------------------------
// Analytic clipping in double.

// Sutherland-Hodgman of an eye-frame polygon against z <= -n (the part beyond the near plane).
inline std::vector<D3> clipNear(const std::vector<D3>& poly, double n) {
  std::vector<D3> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const D3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double da = -a.z - n, db = -b.z - n;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// Signed distance of (px, py) to the boundary of a polygon in pixel coordinates: positive inside.
inline double signedDistanceToPolygon(const std::vector<std::pair<double, double>>& poly, double px,
                                      double py) {
  bool inside = false;
  double best = INFINITY;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const auto [ax, ay] = poly[i];
    const auto [bx, by] = poly[(i + 1) % n];
    const double ex = bx - ax, ey = by - ay;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0.0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    const double dx = ax + t * ex - px, dy = ay + t * ey - py;
    best = std::min(best, std::sqrt(dx * dx + dy * dy));
    if ((ay > py) != (by > py) && px < ax + (py - ay) * ex / ey) inside = !inside;
  }
  return inside ? best : -best;
}

inline double shoelaceArea(const std::vector<std::pair<double, double>>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto [ax, ay] = poly[i];
    const auto [bx, by] = poly[(i + 1) % poly.size()];
    a += ax * by - bx * ay;
  }
  return std::fabs(a) * 0.5;
}

inline double perimeter(const std::vector<std::pair<double, double>>& poly) {
  double p = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto [ax, ay] = poly[i];
    const auto [bx, by] = poly[(i + 1) % poly.size()];
    p += std::hypot(bx - ax, by - ay);
  }
  return p;
}

inline uint64_t totalCount(const Target& t) {
  uint64_t s = 0;
  for (uint32_t c : t.count) s += c;
  return s;
}

}  // namespace rastertest
