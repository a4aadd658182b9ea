// White-box tests of the clipper (engine/raster/Clip.cpp): shared edges clip to bit-identical
// vertices whatever the traversal direction, outputs lie inside the planes, attributes follow.
#include <gtest/gtest.h>

#include <cstring>

#include "../../../engine/raster/Clip.h"
#include "StageTestUtil.h"

namespace rastertest {
namespace {

// A clip-space vertex from float coordinates (as the transform stage produces), z = n, with
// attributes (a0, a1, a2, 0, ...).
ClipVertex vertex(float x, float y, float n, float w, double a0, double a1 = 0, double a2 = 0) {
  ClipVertex v{};
  v.x = x;
  v.y = y;
  v.z = n;
  v.w = w;
  v.varyings[0] = a0;
  v.varyings[1] = a1;
  v.varyings[2] = a2;
  return v;
}

bool sameBits(const ClipVertex& a, const ClipVertex& b) {
  return std::memcmp(&a, &b, sizeof(ClipVertex)) == 0;
}

bool samePosition(const ClipVertex& a, const ClipVertex& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

// Triangles (a, b, c) and (b, a, d) share edge ab, which crosses the near plane and guard planes;
// every clipped vertex on ab of one polygon must be bit-identical to one of the other.
TEST(ClipStage, SharedEdgeClipsToIdenticalVertices) {
  const ViewConstants view = viewConstants(640, 480);
  const float n = 0.05f;
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // a nearer than the near plane (or behind the eye), b beyond it; x up to 1e3 w: guard band.
    const float wa = -1.0f + 1.04f * unit(rng), wb = 0.06f + 3.0f * unit(rng);
    auto anyX = [&](float w) { return (unit(rng) - 0.5f) * 2.0f * (trial % 2 ? 1e3f : 2.0f) * std::fabs(w); };
    // Attribute 2 is 0 exactly on edge ab and positive elsewhere in either triangle.
    const ClipVertex a = vertex(anyX(wa), anyX(wa), n, wa, 1, 0, 0);
    const ClipVertex b = vertex(anyX(wb), anyX(wb), n, wb, 0, 1, 0);
    const ClipVertex c = vertex(anyX(1.0f), anyX(1.0f), n, 0.5f + unit(rng), 0, 0, 1);
    const ClipVertex d = vertex(anyX(1.0f), anyX(1.0f), n, 0.5f + unit(rng), 0, 0, 1);
    ClipVertex p[CLIP_CAPACITY] = {a, b, c};
    ClipVertex q[CLIP_CAPACITY] = {b, a, d};
    const int np = clipPolygon(p, 3, OUT_CLIP_MASK, view);
    const int nq = clipPolygon(q, 3, OUT_CLIP_MASK, view);
    ASSERT_LE(np, MAX_CLIPPED_VERTICES);
    ASSERT_LE(nq, MAX_CLIPPED_VERTICES);
    // Vertices of p cut from edge ab (not a or b themselves).
    for (int i = 0; i < np; ++i) {
      const bool onAb = p[i].varyings[2] == 0.0 && p[i].varyings[0] != 1.0 && p[i].varyings[1] != 1.0;
      if (!onAb) continue;
      bool found = false;
      for (int k = 0; k < nq; ++k) found |= sameBits(p[i], q[k]);
      bool foundPosition = false;
      for (int k = 0; k < nq; ++k) foundPosition |= samePosition(p[i], q[k]);
      ASSERT_TRUE(foundPosition) << "trial " << trial;
      EXPECT_TRUE(found) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

// Outputs satisfy every plane (up to rounding) and attributes are the clip-space interpolation.
TEST(ClipStage, OutputInsidePlanesWithInterpolatedAttributes) {
  const ViewConstants view = viewConstants(300, 200);
  const float n = 0.1f;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 500; ++trial) {
    ClipVertex tri[3];
    for (int k = 0; k < 3; ++k) {
      const float w = -0.5f + 3.0f * unit(rng);
      const float range = trial % 3 == 0 ? 1e4f : 3.0f;
      tri[k] = vertex((unit(rng) - 0.5f) * range, (unit(rng) - 0.5f) * range, n, w, 0.0);
      for (int m = 0; m < VARYING_COUNT; ++m) tri[k].varyings[m] = unit(rng);
    }
    ClipVertex poly[CLIP_CAPACITY] = {tri[0], tri[1], tri[2]};
    const int count = clipPolygon(poly, 3, OUT_CLIP_MASK, view);
    // Attributes and positions are an affine function of the input on the same barycentrics:
    // solve for them from x, y, w (the triangle's clip coordinates are independent there).
    const double m[3][3] = {{tri[0].x, tri[1].x, tri[2].x}, {tri[0].y, tri[1].y, tri[2].y}, {tri[0].w, tri[1].w, tri[2].w}};
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    for (int i = 0; i < count; ++i) {
      const ClipVertex& v = poly[i];
      const double scale = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.w);
      EXPECT_GE(v.w - v.z, -1e-9 * scale);
      EXPECT_GE(view.guardX * v.w - std::fabs(v.x), -1e-9 * scale);
      EXPECT_GE(view.guardY * v.w - std::fabs(v.y), -1e-9 * scale);
      if (std::fabs(det) < 1e-3) continue;
      // Cramer's rule for the barycentrics b with m b = (x, y, w).
      const double r[3] = {v.x, v.y, v.w};
      double b[3];
      for (int col = 0; col < 3; ++col) {
        double mm[3][3];
        for (int rr = 0; rr < 3; ++rr)
          for (int cc = 0; cc < 3; ++cc) mm[rr][cc] = cc == col ? r[rr] : m[rr][cc];
        b[col] = (mm[0][0] * (mm[1][1] * mm[2][2] - mm[1][2] * mm[2][1]) - mm[0][1] * (mm[1][0] * mm[2][2] - mm[1][2] * mm[2][0]) +
                  mm[0][2] * (mm[1][0] * mm[2][1] - mm[1][1] * mm[2][0])) / det;
      }
      EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, 1e-6);
      for (int k = 0; k < VARYING_COUNT; ++k) {
        const double expected = b[0] * tri[0].varyings[k] + b[1] * tri[1].varyings[k] + b[2] * tri[2].varyings[k];
        EXPECT_NEAR(v.varyings[k], expected, 1e-6) << "trial " << trial;
      }
    }
  }
}

// Planes no vertex is outside of are skipped: a polygon inside them comes back unchanged.
TEST(ClipStage, InsidePolygonUntouched) {
  const ViewConstants view = viewConstants(64, 64);
  ClipVertex poly[CLIP_CAPACITY] = {vertex(-0.5f, -0.5f, 0.05f, 1, 1), vertex(0.5f, -0.5f, 0.05f, 2, 2),
                                    vertex(0, 0.5f, 0.05f, 1.5f, 3)};
  const ClipVertex copy[3] = {poly[0], poly[1], poly[2]};
  ASSERT_EQ(clipPolygon(poly, 3, OUT_CLIP_MASK, view), 3);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(poly[k], copy[k]));
  // Entirely nearer than the near plane: nothing left.
  ClipVertex behind[CLIP_CAPACITY] = {vertex(0, 0, 0.05f, 0.01f, 0), vertex(1, 0, 0.05f, -1, 0), vertex(0, 1, 0.05f, 0.04f, 0)};
  EXPECT_LT(clipPolygon(behind, 3, OUT_CLIP_MASK, view), 3);
}

}  // namespace
}  // namespace rastertest
