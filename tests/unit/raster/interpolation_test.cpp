// Perspective-correct interpolation and depth: attributes and n/w at pixel centres against a
// double-precision ray-plane intersection (projection.md check 8: within 2^-16 relative).
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

constexpr double TOLERANCE = 1.0 / 65536.0;

struct Quad {
  D3 origin, e1, e2;  // the parallelogram origin + s e1 + t e2, s, t in [0, 1]
};

// uv(s, t) = (1 + 2 s, 3 - 1.5 t): an affine function on the surface, away from zero.
double uOf(double s) { return 1.0 + 2.0 * s; }
double vOf(double t) { return 3.0 - 1.5 * t; }

void checkQuad(const Quad& q, const Frustum& f, int width, int height, bool expectClipped) {
  Mesh m;
  const D3 corners[4] = {q.origin, q.origin + q.e1, q.origin + q.e1 + q.e2, q.origin + q.e2};
  const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const D3 normal = normalize(cross(q.e1, q.e2));
  for (int k = 0; k < 4; ++k) {
    m.addVertex(corners[k]);
    m.uvs.push_back(float(uOf(st[k][0])));
    m.uvs.push_back(float(vOf(st[k][1])));
    m.normals.insert(m.normals.end(), {float(normal.x), float(normal.y), float(normal.z)});
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  DrawItem d = m.draw();
  d.material.doubleSided = true;
  View view = makeView(width, height, ShadingMode::Lit, f.clipFromEye());
  view.writeSurface = true;
  Target t;
  Stats stats;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t, &stats);
  EXPECT_EQ(stats.trianglesClipped > 0, expectClipped);

  int judged = 0;
  double worstUv = 0, worstPosition = 0, worstDepth = 0;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const D3 dir = rayThroughPixel(f, width, height, i + 0.5, j + 0.5);
      // Ray-plane intersection: origin + s e1 + t e2 = h dir.
      const double denom = dot(normal, dir);
      if (std::fabs(denom) < 1e-12) continue;
      const double h = dot(normal, q.origin) / denom;
      if (h <= 0) continue;
      const D3 hit = dir * h;
      if (-hit.z < f.n * 1.001) continue;  // nearer than the near plane (or on it): clipped
      const D3 r = hit - q.origin;
      const double a11 = dot(q.e1, q.e1), a12 = dot(q.e1, q.e2), a22 = dot(q.e2, q.e2);
      const double det = a11 * a22 - a12 * a12;
      const double s = (dot(r, q.e1) * a22 - dot(r, q.e2) * a12) / det;
      const double tt = (dot(r, q.e2) * a11 - dot(r, q.e1) * a12) / det;
      if (s < 0.005 || s > 0.995 || tt < 0.005 || tt > 0.995) continue;  // interior only
      const size_t idx = size_t(j) * width + i;
      ASSERT_NE(t.id[idx], NO_PRIMITIVE) << i << "," << j;
      const SurfaceSample& sample = t.surface[idx];
      const double du = std::fabs(sample.uv.x - uOf(s)) / uOf(s);
      const double dv = std::fabs(sample.uv.y - vOf(tt)) / vOf(tt);
      const D3 got{sample.eyePosition.x, sample.eyePosition.y, sample.eyePosition.z};
      const double dp = length(got - hit) / length(hit);
      const double depthRef = f.n / -hit.z;
      const double dd = std::fabs(t.depth[idx] - depthRef) / depthRef;
      worstUv = std::max({worstUv, du, dv});
      worstPosition = std::max(worstPosition, dp);
      worstDepth = std::max(worstDepth, dd);
      ++judged;
    }
  EXPECT_GT(judged, width * height / 8);
  EXPECT_LE(worstUv, TOLERANCE);
  EXPECT_LE(worstPosition, TOLERANCE);
  EXPECT_LE(worstDepth, TOLERANCE);
}

// A strongly slanted quad receding from 1.2 m to 9 m under an asymmetric frustum.
TEST(Interpolation, SlantedQuadAttributesAndDepthAtPixelCentres) {
  const Frustum f{-0.09, 0.035, -0.025, 0.06, 0.05};
  checkQuad(Quad{D3{-2.5, -1.0, -1.2}, D3{4.0, 0.3, -0.6}, D3{0.5, 3.0, -8.0}}, f, 320, 240, false);
  checkQuad(Quad{D3{-3.0, 2.0, -2.0}, D3{3.5, -0.5, -6.0}, D3{0.0, -3.5, 0.4}}, f, 257, 199, false);
}

// The same with the quad crossing the near plane: attributes interpolated in clip space by the
// clipper must still land on the reference.
TEST(Interpolation, NearClippedQuadAttributesAndDepth) {
  const Frustum f{-0.06, 0.05, -0.04, 0.045, 0.1};
  checkQuad(Quad{D3{-1.0, -0.5, 0.3}, D3{2.0, 0.1, -0.2}, D3{0.1, 1.0, -6.0}}, f, 300, 220, true);
}

// Far surfaces under the infinite far plane: a quad 1e6 m away is not clipped and gets n/w.
TEST(Interpolation, DepthIsNOverWAtHugeDistance) {
  const Frustum f{-0.05, 0.05, -0.04, 0.04, 0.05};
  const double z = -1e6;
  checkQuad(Quad{D3{-2e6, -2e6, z}, D3{4e6, 0, -1e5}, D3{0, 4e6, 1e5}}, f, 128, 96, false);
}

}  // namespace
}  // namespace rastertest
