// The pool and the batch change nothing: every view of a batch rendered on 1, 2 or 3 threads is
// bit-identical to rendering it alone on the calling thread (colour, depth, ids, counts, stats).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "RasterTestUtil.h"
#include "cavern/raster/Rasterizer.h"

namespace rastertest {
namespace {

// A random soup of overlapping lit triangles in front of the eye (several draws, some blended,
// some alpha-tested, some Gouraud / flat), deterministic per seed.
struct Soup {
  std::vector<float> positions, normals;
  std::vector<uint32_t> indices;
  std::vector<DrawItem> draws;

  explicit Soup(uint32_t seed, int drawCount) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> xy(-1.5f, 1.5f), z(-4.0f, -1.2f), n(-1.0f, 1.0f);
    const int trianglesPerDraw = 300;
    const size_t vertices = size_t(drawCount) * trianglesPerDraw * 3;
    positions.reserve(vertices * 3);
    normals.reserve(vertices * 3);
    for (size_t i = 0; i < vertices; ++i) {
      positions.insert(positions.end(), {xy(rng), xy(rng), z(rng)});
      normals.insert(normals.end(), {n(rng), n(rng), 1.0f});
      indices.push_back(uint32_t(i));
    }
    for (int d = 0; d < drawCount; ++d) {
      DrawItem item;
      const size_t first = size_t(d) * trianglesPerDraw * 3;
      item.positions = positions.data() + 3 * first;
      item.normals = normals.data() + 3 * first;
      item.indices = indices.data();  // every draw's vertices are its own 0..3T-1
      item.vertexCount = uint32_t(trianglesPerDraw * 3);
      item.triangleCount = uint32_t(trianglesPerDraw);
      item.firstPrimitiveId = uint32_t(d * trianglesPerDraw);
      item.material.doubleSided = d % 2 == 0;
      item.material.baseColour = Vec4f(0.2f + 0.1f * d, 0.8f - 0.1f * d, 0.5f, d % 3 == 2 ? 0.5f : 1.0f);
      item.material.alphaMode = d % 3 == 2 ? AlphaMode::Blend : (d % 4 == 1 ? AlphaMode::Mask : AlphaMode::Opaque);
      item.material.alphaCutoff = 0.6f;
      item.material.shading = d % 3 == 0 ? ShadingModel::Phong : (d % 3 == 1 ? ShadingModel::Gouraud : ShadingModel::Flat);
      item.boundsCentre = Vec3f(0.0f, 0.0f, -2.6f);
      item.boundsRadius = 3.0f;
      draws.push_back(item);
    }
  }
};

View makeLitView(int width, int height, int samples, float skew) {
  Frustum f{-0.6 + skew, 0.6 + skew, -0.45, 0.45, 0.5};
  View v = makeView(width, height, ShadingMode::Lit, f.clipFromEye());
  v.samples = samples;
  v.lights.directional.colour = Vec3f(0.8f);
  v.lights.directional.towardsLight = Vec3f(0.3f, 0.5f, 0.8f);
  v.lights.point.colour = Vec3f(0.5f);
  v.lights.point.position = Vec3f(0.5f, 0.5f, -1.0f);
  return v;
}

void expectSame(const Target& a, const Target& b, const Stats& sa, const Stats& sb, const char* what) {
  EXPECT_EQ(a.width, b.width) << what;
  EXPECT_EQ(a.height, b.height) << what;
  EXPECT_TRUE(a.colour == b.colour) << what;
  EXPECT_TRUE(a.depth == b.depth) << what;
  EXPECT_TRUE(a.id == b.id) << what;
  EXPECT_TRUE(a.count == b.count) << what;
  EXPECT_EQ(sa.trianglesRasterized, sb.trianglesRasterized) << what;
  EXPECT_EQ(sa.trianglesBackfacing, sb.trianglesBackfacing) << what;
  EXPECT_EQ(sa.fragmentsShaded, sb.fragmentsShaded) << what;
  EXPECT_EQ(sa.tilesCovered, sb.tilesCovered) << what;
}

TEST(BatchDeterminism, PoolAndBatchGiveWhatEachViewGivesAlone) {
  const Soup soup(7, 6);
  // Views of different sizes (partial edge tiles), sample counts and modes.
  std::vector<View> views = {makeLitView(300, 200, 1, 0.0f), makeLitView(257, 131, 4, 0.2f),
                             makeLitView(129, 97, 16, -0.3f), makeLitView(640, 64, 1, 0.1f)};
  View coverage = makeLitView(200, 150, 4, 0.0f);
  coverage.mode = ShadingMode::CoverageCount;
  views.push_back(coverage);

  std::vector<Target> alone(views.size());
  std::vector<Stats> aloneStats(views.size());
  Rasterizer inline0;
  for (size_t i = 0; i < views.size(); ++i) inline0.render(views[i], soup.draws, alone[i], &aloneStats[i]);
  // Sanity: the scene draws something everywhere it should, so equality means something.
  uint64_t fragments = 0;
  for (const Stats& s : aloneStats) fragments += s.fragmentsShaded;
  ASSERT_GT(fragments, 100000u);

  for (int threads : {1, 2, 3}) {
    Rasterizer pool(RasterizerOptions{threads});
    for (int round = 0; round < 2; ++round) {  // the second round reuses the pool's buffers
      std::vector<Target> batch(views.size());
      std::vector<Stats> batchStats(views.size());
      std::vector<ViewJob> jobs;
      for (size_t i = 0; i < views.size(); ++i) jobs.push_back(ViewJob{&views[i], soup.draws, &batch[i], &batchStats[i]});
      pool.render(jobs);
      for (size_t i = 0; i < views.size(); ++i)
        expectSame(alone[i], batch[i], aloneStats[i], batchStats[i],
                   ("threads " + std::to_string(threads) + " view " + std::to_string(i)).c_str());
    }
  }
}

TEST(BatchDeterminism, ColourOnlyViewsMatchFullOnes) {
  const Soup soup(11, 4);
  View full = makeLitView(320, 240, 1, 0.05f);
  View colourOnly = full;
  colourOnly.writeDepth = false;
  colourOnly.writeIds = false;
  Target a, b;
  Rasterizer r(RasterizerOptions{2});
  r.render(full, soup.draws, a);
  r.render(colourOnly, soup.draws, b);
  EXPECT_TRUE(a.colour == b.colour);
  EXPECT_TRUE(b.depth.empty());
  EXPECT_TRUE(b.id.empty());
  EXPECT_EQ(a.depth.size(), size_t(320 * 240));
}

}  // namespace
}  // namespace rastertest
