// Set-up's rejections (outside, clipped, zero area, back face) keep, count and order the same
// triangles however a mesh is split into draws: a draw rendered whole equals, bit for bit and in
// every triangle count, the same triangles rendered as draws of at most seven. (It guarded an
// eight-at-a-time AVX2 rejection loop against the one-by-one loop; that loop was slower on this
// machine and was removed, and the test stays as the invariant of per-draw set-up.)
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "RasterTestUtil.h"
#include "cavern/raster/Rasterizer.h"

namespace rastertest {
namespace {

// Shared vertices in front of, beside and behind the eye (so triangles are visible, outside one
// side, near-clipped or guard-band clipped), with repeated and collinear index triples (zero
// area) and both windings.
struct CullSoup {
  Mesh mesh;

  explicit CullSoup(uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> kind(0, 9);
    for (int i = 0; i < 600; ++i) {
      const double z = -(0.6 + 3.0 * std::fabs(unit(rng)));
      switch (kind(rng)) {
        case 0:  // behind the eye or closer than the near plane
          mesh.addVertex(unit(rng), unit(rng), 0.3 * unit(rng));
          break;
        case 1:  // far outside the viewport (guard band)
          mesh.addVertex(800.0 * unit(rng), 800.0 * unit(rng), z);
          break;
        case 2:  // beside the viewport
          mesh.addVertex(2.0 + std::fabs(unit(rng)), unit(rng), -1.0);
          break;
        default:
          mesh.addVertex(unit(rng) * -z * 0.7, unit(rng) * -z * 0.5, z);
      }
      mesh.normals.insert(mesh.normals.end(), {float(unit(rng)), float(unit(rng)), 1.0f});
    }
    std::uniform_int_distribution<uint32_t> vertex(0, 599), near(0, 5);
    for (int t = 0; t < 1500; ++t) {
      const uint32_t a = vertex(rng);
      uint32_t b = std::min<uint32_t>(599, a + near(rng)), c = vertex(rng);
      if (t % 11 == 0) c = b;   // repeated vertex: zero area
      if (t % 13 == 0) b = a;
      mesh.addTriangle(a, b, c);
    }
  }
};

View soupView(ShadingMode mode) {
  Frustum f{-0.4, 0.5, -0.3, 0.35, 0.5};
  View v = makeView(200, 150, mode, f.clipFromEye());
  v.lights.directional.colour = Vec3f(0.8f);
  v.lights.directional.towardsLight = Vec3f(0.3f, 0.5f, 0.8f);
  return v;
}

void render(const View& view, const std::vector<DrawItem>& draws, Target& target, Stats& stats) {
  Rasterizer r;
  stats = Stats{};
  r.render(view, draws, target, &stats);
}

TEST(CullBatch, WholeDrawEqualsDrawsOfAtMostSeven) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const CullSoup soup(seed);
    for (const ShadingMode mode : {ShadingMode::Lit, ShadingMode::CoverageCount}) {
      for (int variant = 0; variant < 3; ++variant) {
        DrawItem whole = soup.mesh.draw();
        whole.firstPrimitiveId = 100;
        whole.material.doubleSided = variant == 1;
        whole.mirrored = variant == 2;
        std::vector<DrawItem> pieces;
        for (uint32_t first = 0; first < whole.triangleCount; first += 7) {
          DrawItem p = whole;
          p.indices = whole.indices + 3 * size_t(first);
          p.triangleCount = std::min<uint32_t>(7, whole.triangleCount - first);
          p.firstPrimitiveId = whole.firstPrimitiveId + first;
          pieces.push_back(p);
        }
        const View view = soupView(mode);
        Target a, b;
        Stats sa, sb;
        render(view, {whole}, a, sa);
        render(view, pieces, b, sb);
        SCOPED_TRACE(testing::Message() << "seed " << seed << " mode " << int(mode) << " variant " << variant);
        EXPECT_TRUE(a.colour == b.colour);
        EXPECT_TRUE(a.depth == b.depth);
        EXPECT_TRUE(a.id == b.id);
        EXPECT_TRUE(a.count == b.count);
        EXPECT_EQ(sa.trianglesIn, sb.trianglesIn);
        EXPECT_EQ(sa.trianglesOutside, sb.trianglesOutside);
        EXPECT_EQ(sa.trianglesClipped, sb.trianglesClipped);
        EXPECT_EQ(sa.trianglesDegenerate, sb.trianglesDegenerate);
        EXPECT_EQ(sa.trianglesBackfacing, sb.trianglesBackfacing);
        EXPECT_EQ(sa.trianglesRasterized, sb.trianglesRasterized);
        EXPECT_EQ(sa.fragmentsShaded, sb.fragmentsShaded);
        // The soup has every kind of triangle.
        EXPECT_GT(sa.trianglesOutside, 20u);
        EXPECT_GT(sa.trianglesClipped, 20u);
        EXPECT_GT(sa.trianglesDegenerate, 20u);
        EXPECT_GT(sa.trianglesRasterized, 100u);
        if (mode == ShadingMode::Lit && variant != 1) {
          EXPECT_GT(sa.trianglesBackfacing, 100u);
        }
      }
    }
  }
}

}  // namespace
}  // namespace rastertest
