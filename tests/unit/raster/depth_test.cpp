// Depth test: reversed-Z (n/w, GREATER, cleared to 0): the nearer of two overlapping surfaces wins
// whatever the draw order, and depth values are n/w.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

// A square facing the eye at depth z (eye frame), centred at (cx, cy), counter-clockwise.
void addSquare(Mesh& m, double cx, double cy, double half, double z) {
  const uint32_t a = m.addVertex(cx - half, cy - half, z);
  const uint32_t b = m.addVertex(cx + half, cy - half, z);
  const uint32_t c = m.addVertex(cx + half, cy + half, z);
  const uint32_t d = m.addVertex(cx - half, cy + half, z);
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

TEST(Depth, NearerSurfaceWinsInEitherOrder) {
  constexpr int W = 128, H = 96;
  const Frustum f{-0.05, 0.05, -0.0375, 0.0375, 0.05};
  // Square A at 2 m covers the left two thirds, square B at 3 m the right two thirds.
  Mesh a, b;
  addSquare(a, -0.5, 0.0, 1.0, -2.0);
  addSquare(b, 0.75, 0.0, 1.5, -3.0);
  for (bool aFirst : {true, false}) {
    DrawItem da = a.draw(), db = b.draw();
    da.firstPrimitiveId = 10;
    db.firstPrimitiveId = 20;
    const DrawItem draws[2] = {aFirst ? da : db, aFirst ? db : da};
    Target t;
    Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), draws, t);
    int both = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const D3 dir = rayThroughPixel(f, W, H, i + 0.5, j + 0.5);
        const D3 hitA = dir * 2.0, hitB = dir * 3.0;
        const bool inA = std::fabs(hitA.x + 0.5) < 0.999 && std::fabs(hitA.y) < 0.999;
        const bool inB = std::fabs(hitB.x - 0.75) < 1.499 && std::fabs(hitB.y) < 1.499;
        const bool edge = std::fabs(std::fabs(hitA.x + 0.5) - 1.0) < 0.002 || std::fabs(std::fabs(hitA.y) - 1.0) < 0.002 ||
                          std::fabs(std::fabs(hitB.x - 0.75) - 1.5) < 0.003 || std::fabs(std::fabs(hitB.y) - 1.5) < 0.003;
        if (edge) continue;
        const size_t k = size_t(j) * W + i;
        both += inA && inB;
        if (inA) {
          EXPECT_TRUE(t.id[k] == 10 || t.id[k] == 11) << i << "," << j;
          EXPECT_NEAR(t.depth[k], f.n / 2.0, 1e-7);
        } else if (inB) {
          EXPECT_TRUE(t.id[k] == 20 || t.id[k] == 21) << i << "," << j;
          EXPECT_NEAR(t.depth[k], f.n / 3.0, 1e-7);
        } else {
          EXPECT_EQ(t.id[k], NO_PRIMITIVE);
          EXPECT_EQ(t.depth[k], 0.0f);
        }
      }
    EXPECT_GT(both, W * H / 10);
  }
}

// Two surfaces 1e-6 relative apart at 500 m still order correctly (reversed float depth).
TEST(Depth, ReversedZResolvesCloseLayersFarAway) {
  constexpr int W = 32, H = 32;
  const Frustum f{-0.05, 0.05, -0.05, 0.05, 0.05};
  const double z = -500.0;
  Mesh nearer, farther;
  addSquare(nearer, 0, 0, 600, z * (1 - 2e-6));
  addSquare(farther, 0, 0, 600, z);
  for (bool nearFirst : {true, false}) {
    DrawItem dn = nearer.draw(), df = farther.draw();
    dn.firstPrimitiveId = 1;
    df.firstPrimitiveId = 5;
    const DrawItem draws[2] = {nearFirst ? dn : df, nearFirst ? df : dn};
    Target t;
    Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), draws, t);
    for (size_t k = 0; k < t.id.size(); ++k) {
      ASSERT_TRUE(t.id[k] == 1 || t.id[k] == 2) << k;
      ASSERT_GT(t.depth[k], 0.0f);
      ASSERT_NEAR(t.depth[k], f.n / (-z * (1 - 2e-6)), 1e-6 * f.n / -z);
    }
  }
}

// A surface exactly as deep as the stored one does not replace it (GREATER, not GEQUAL).
TEST(Depth, EqualDepthKeepsFirst) {
  constexpr int W = 16, H = 16;
  const Frustum f{-0.05, 0.05, -0.05, 0.05, 0.05};
  Mesh m;
  addSquare(m, 0, 0, 1, -1.0);
  DrawItem first = m.draw(), second = m.draw();
  first.firstPrimitiveId = 100;
  second.firstPrimitiveId = 200;
  const DrawItem draws[2] = {first, second};
  Target t;
  Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), draws, t);
  for (uint32_t id : t.id) EXPECT_TRUE(id == 100 || id == 101);
}

}  // namespace
}  // namespace rastertest
