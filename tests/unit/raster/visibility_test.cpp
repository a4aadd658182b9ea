// Visibility against a ray caster (projection.md check 10): per-pixel primitive id of a random
// scene vs a double-precision Moller-Trumbore ray cast through every pixel centre.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

// Moller-Trumbore in double: the ray parameter of the hit, or +inf.
double intersect(D3 dir, D3 a, D3 b, D3 c) {
  const D3 e1 = b - a, e2 = c - a;
  const D3 p = cross(dir, e2);
  const double det = dot(e1, p);
  if (det == 0) return INFINITY;
  const double inv = 1.0 / det;
  const D3 s = D3{0, 0, 0} - a;
  const double u = dot(s, p) * inv;
  if (u < 0 || u > 1) return INFINITY;
  const D3 q = cross(s, e1);
  const double v = dot(dir, q) * inv;
  if (v < 0 || u + v > 1) return INFINITY;
  const double t = dot(e2, q) * inv;
  return t > 0 ? t : INFINITY;
}

// Distance in pixels from (px, py) to segment (a, b).
double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(ax + t * ex - px, ay + t * ey - py);
}

void runScene(uint32_t seed, int width, int height, const Frustum& f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Triangles in disjoint depth slabs (so none intersect): slab k around z = -(1 + 0.35 k).
  constexpr int COUNT = 64;
  std::vector<std::array<D3, 3>> tris;
  Mesh mesh;
  for (int k = 0; k < COUNT; ++k) {
    const double zc = -(1.0 + 0.35 * k);
    const double cx = (unit(rng) - 0.5) * 1.6 * -zc * (f.r - f.l) / f.n / 2 + -zc * (f.r + f.l) / f.n / 2;
    const double cy = (unit(rng) - 0.5) * 1.6 * -zc * (f.t - f.b) / f.n / 2 + -zc * (f.t + f.b) / f.n / 2;
    const double size = (0.4 + 0.8 * unit(rng)) * -zc;
    std::array<D3, 3> t;
    for (D3& p : t)
      p = D3{cx + (unit(rng) - 0.5) * size, cy + (unit(rng) - 0.5) * size, zc + (unit(rng) - 0.5) * 0.3};
    if (k % 7 == 3) t[2] = t[0] + (t[1] - t[0]) * 0.5 + D3{0.002, -0.001, 0.0};  // a sliver
    tris.push_back(t);
    for (const D3& p : t) mesh.addVertex(p);
    mesh.addTriangle(3 * k, 3 * k + 1, 3 * k + 2);
  }
  DrawItem d = mesh.draw();
  d.material.doubleSided = true;
  d.firstPrimitiveId = 1000;
  Target target;
  Rasterizer().render(makeView(width, height, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&d, 1),
                      target);

  // Projected edges for the ambiguity test.
  std::vector<std::array<double, 6>> projected;
  for (const auto& t : tris) {
    std::array<double, 6> p{};
    for (int v = 0; v < 3; ++v) projectToPixel(f, width, height, t[v], p[2 * v], p[2 * v + 1]);
    projected.push_back(p);
  }
  int clear = 0, clearAgree = 0, all = 0, allAgree = 0, occluded = 0;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double px = i + 0.5, py = j + 0.5;
      const D3 dir = rayThroughPixel(f, width, height, px, py);
      double best = INFINITY;
      uint32_t expected = NO_PRIMITIVE;
      int hits = 0;
      for (int k = 0; k < COUNT; ++k) {
        const double t = intersect(dir, tris[k][0], tris[k][1], tris[k][2]);
        hits += t < INFINITY;
        if (t < best) {
          best = t;
          expected = 1000 + k;
        }
      }
      double nearestEdge = INFINITY;
      for (const auto& p : projected)
        for (int e = 0; e < 3; ++e) {
          const int a = e, b = (e + 1) % 3;
          nearestEdge = std::min(nearestEdge, segmentDistance(px, py, p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1]));
        }
      occluded += hits >= 2;
      const bool agree = target.id[size_t(j) * width + i] == expected;
      ++all;
      allAgree += agree;
      if (nearestEdge > 1.0 / 256) {
        ++clear;
        clearAgree += agree;
        EXPECT_TRUE(agree) << "seed " << seed << " pixel " << i << "," << j << " expected " << expected
                           << " got " << target.id[size_t(j) * width + i];
      }
    }
  EXPECT_EQ(clearAgree, clear);
  EXPECT_GE(double(allAgree), 0.999 * all);
  EXPECT_GT(clear, all * 9 / 10);
  EXPECT_GT(occluded, all / 10);  // the depth test has work to do
}

TEST(Visibility, PrimitiveIdsMatchDoubleRayCaster) {
  runScene(1, 200, 150, Frustum{-0.06, 0.04, -0.03, 0.045, 0.05});
  runScene(2, 173, 211, Frustum{-0.02, 0.07, -0.05, 0.01, 0.05});
  runScene(3, 256, 128, Frustum{-0.05, 0.05, -0.025, 0.025, 0.05});
}

}  // namespace
}  // namespace rastertest
