// Binning sends a record to exactly the tiles of its bounding box that none of its edges
// excludes (E_k + its largest step over the tile's pixels + the sample reach < 0 excludes): the
// tiles a render counts as covered equal those of the spec's test, evaluated here in int64 on
// the set-up record, for random triangles over many tiles, with and without sample offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "../../../engine/raster/Setup.h"
#include "../../../engine/raster/Transform.h"
#include "StageTestUtil.h"
#include "cavern/raster/SamplePattern.h"

namespace rastertest {
namespace {

// Tiles of t's box the spec's test keeps (a box in one tile keeps it without the test).
uint64_t referenceTiles(const TriangleRecord& t, int32_t sampleReach) {
  const int tx0 = t.bounds.x0 / TILE_SIZE, tx1 = (t.bounds.x1 - 1) / TILE_SIZE;
  const int ty0 = t.bounds.y0 / TILE_SIZE, ty1 = (t.bounds.y1 - 1) / TILE_SIZE;
  if (tx0 == tx1 && ty0 == ty1) return 1;
  uint64_t kept = 0;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      const int x0 = std::max(tx * TILE_SIZE, t.bounds.x0), x1 = std::min((tx + 1) * TILE_SIZE, t.bounds.x1) - 1;
      const int y0 = std::max(ty * TILE_SIZE, t.bounds.y0), y1 = std::min((ty + 1) * TILE_SIZE, t.bounds.y1) - 1;
      bool outside = false;
      for (int k = 0; k < 3; ++k) {
        const int64_t e = t.edgeC[k] + int64_t(x0 - t.originX) * t.edgeA[k] + int64_t(y0 - t.originY) * t.edgeB[k];
        const int64_t dx = t.edgeA[k] * int64_t(x1 - x0), dy = t.edgeB[k] * int64_t(y1 - y0);
        const int64_t reach = (std::abs(int64_t(t.edgeSubA[k])) + std::abs(int64_t(t.edgeSubB[k]))) * sampleReach;
        outside |= e + std::max<int64_t>(dx, 0) + std::max<int64_t>(dy, 0) + reach < 0;
      }
      kept += !outside;
    }
  return kept;
}

TEST(Binning, TilesCoveredAreThoseTheEdgeTestKeeps) {
  std::mt19937 rng(17);
  const int W = 700, H = 500;  // 11 x 8 tiles, partial ones at the right and bottom
  std::uniform_real_distribution<double> where(-60.0, 760.0), size(2.0, 400.0), unit(-1.0, 1.0), w(0.5, 3.0);
  const Mat4f clipFromEye = identityLikeClipFromEye(0.1f);
  int multiTile = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int samples = trial % 3 == 0 ? 4 : 1;
    Mesh mesh;
    const double cx = where(rng), cy = where(rng) * H / W, s = size(rng);
    for (int i = 0; i < 3; ++i) addPixelVertex(mesh, cx + s * unit(rng), cy + s * unit(rng), w(rng), W, H);
    mesh.addTriangle(0, 1, 2);
    DrawItem d = mesh.draw();
    d.material.doubleSided = true;
    View view = makeView(W, H, ShadingMode::Lit, clipFromEye);
    view.samples = samples;
    Target target;
    Stats stats;
    Rasterizer().render(view, std::span<const DrawItem>(&d, 1), target, &stats);

    // The same record, set up from the transform stage's vertices.
    ViewConstants constants = viewConstants(W, H, clipFromEye);
    for (const Vec2f& o : samplePattern(samples))
      constants.sampleReach = std::max({constants.sampleReach, std::abs(int32_t(std::lround(o.x * SUBPIXEL_ONE))),
                                        std::abs(int32_t(std::lround(o.y * SUBPIXEL_ONE)))});
    TransformedVertex v[3];
    ASSERT_TRUE(transformVertices(d, constants, 0, 3, v));
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    if ((v[0].outcode | v[1].outcode | v[2].outcode) & OUT_CLIP_MASK) continue;  // clipped: not this test's
    const int64_t area = (int64_t(v[1].sx) - v[0].sx) * (int64_t(v[2].sy) - v[0].sy) -
                         (int64_t(v[2].sx) - v[0].sx) * (int64_t(v[1].sy) - v[0].sy);
    if (area == 0) continue;
    TriangleRecord t;
    if (setupTransformedTriangle(v[0], v[1], v[2], area, constants, t) != SetupResult::Ok) {
      EXPECT_EQ(stats.tilesCovered, 0u);
      continue;
    }
    const uint64_t expected = referenceTiles(t, constants.sampleReach);
    EXPECT_EQ(stats.tilesCovered, expected);
    multiTile += expected > 1;
  }
  EXPECT_GT(multiTile, 200);
}

}  // namespace
}  // namespace rastertest
