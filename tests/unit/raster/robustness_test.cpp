// Robustness: invalid draws and views are skipped and counted, never crash; targets are cleared;
// statistics add up.
#include <gtest/gtest.h>

#include <limits>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

constexpr int W = 32, H = 24;
const Frustum FRUSTUM{-0.05, 0.05, -0.04, 0.04, 0.05};

Mesh facingQuad() {
  Mesh m;
  m.addVertex(-1, -1, -1);
  m.addVertex(1, -1, -1);
  m.addVertex(1, 1, -1);
  m.addVertex(-1, 1, -1);
  for (int k = 0; k < 4; ++k) m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

size_t drawnPixels(const Target& t) {
  size_t n = 0;
  for (uint32_t id : t.id) n += id != NO_PRIMITIVE;
  return n;
}

TEST(Robustness, InvalidDrawsAreSkippedAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Mesh good = facingQuad();
  Mesh badIndex = good;
  badIndex.indices[4] = 4;  // == vertexCount
  Mesh nanVertex = good;
  nanVertex.positions[4] = nan;
  Mesh infVertex = good;
  infVertex.positions[6] = inf;
  Mesh nanNormal = good;
  nanNormal.normals[2] = nan;

  std::vector<DrawItem> draws;
  draws.push_back(badIndex.draw());
  draws.push_back(nanVertex.draw());
  draws.push_back(infVertex.draw());
  draws.push_back(nanNormal.draw());
  DrawItem nullPositions = good.draw();
  nullPositions.positions = nullptr;
  draws.push_back(nullPositions);
  DrawItem nullIndices = good.draw();
  nullIndices.indices = nullptr;
  draws.push_back(nullIndices);
  DrawItem nanMatrix = good.draw();
  nanMatrix.eyeFromModel[3][1] = nan;
  draws.push_back(nanMatrix);
  DrawItem noVertices = good.draw();
  noVertices.vertexCount = 0;
  draws.push_back(noVertices);
  DrawItem empty;  // no triangles: nothing to do, not invalid
  draws.push_back(empty);
  DrawItem valid = good.draw();
  valid.firstPrimitiveId = 7;
  draws.push_back(valid);

  Target t;
  Stats s;
  Rasterizer().render(makeView(W, H, ShadingMode::Lit, FRUSTUM.clipFromEye()), draws, t, &s);
  EXPECT_EQ(s.drawsIn, draws.size());
  EXPECT_EQ(s.drawsInvalid, 8u);
  EXPECT_EQ(s.trianglesIn, 2u);
  EXPECT_EQ(drawnPixels(t), size_t(W * H));
  for (uint32_t id : t.id) EXPECT_TRUE(id == 7 || id == 8);
  for (float d : t.depth) EXPECT_TRUE(std::isfinite(d));
}

TEST(Robustness, InvalidViewsDrawNothing) {
  const Mesh good = facingQuad();
  const DrawItem d = good.draw();
  for (auto [w, h] : {std::pair{0, 10}, std::pair{10, -3}, std::pair{MAX_VIEWPORT_PX + 1, 8}}) {
    Target t;
    t.resize(5, 5);
    Stats s;
    Rasterizer().render(makeView(w, h, ShadingMode::Lit, FRUSTUM.clipFromEye()), std::span<const DrawItem>(&d, 1), t, &s);
    EXPECT_EQ(t.width, 0);
    EXPECT_EQ(t.height, 0);
    EXPECT_TRUE(t.colour.empty());
    EXPECT_EQ(s.drawsInvalid, 1u);
  }
  Mat4f nanMatrix = FRUSTUM.clipFromEye();
  nanMatrix[2][0] = std::numeric_limits<float>::quiet_NaN();
  Target t;
  Stats s;
  Rasterizer().render(makeView(W, H, ShadingMode::Lit, nanMatrix), std::span<const DrawItem>(&d, 1), t, &s);
  EXPECT_EQ(t.width, W);
  EXPECT_EQ(drawnPixels(t), 0u);
  EXPECT_EQ(s.drawsInvalid, 1u);
}

// Extreme but finite coordinates: no crash, no NaN, no pixel counted twice.
TEST(Robustness, ExtremeCoordinates) {
  for (double scale : {1e-30, 1e-12, 1e12, 1e30, 3e38}) {
    Mesh m;
    m.addVertex(-scale, -scale, -1);
    m.addVertex(scale, -scale, -1.0 - scale);
    m.addVertex(0, scale, 0.5 * scale);
    m.addTriangle(0, 1, 2);
    const DrawItem d = m.draw();
    for (ShadingMode mode : {ShadingMode::Lit, ShadingMode::CoverageCount}) {
      Target t;
      Rasterizer().render(makeView(W, H, mode, FRUSTUM.clipFromEye()), std::span<const DrawItem>(&d, 1), t);
      for (float v : t.depth) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
      for (uint32_t c : t.count) ASSERT_LE(c, 1u);
    }
  }
}

TEST(Robustness, TargetIsClearedAndStatsAdd) {
  const Mesh good = facingQuad();
  DrawItem d = good.draw();
  View view = makeView(W, H, ShadingMode::Lit, FRUSTUM.clipFromEye());
  view.clearColour = Vec4f(1.0f, 0.0f, 0.0f, 1.0f);
  Target t;
  t.resize(W, H);
  std::fill(t.depth.begin(), t.depth.end(), 1.0f);  // stale content from an earlier frame
  std::fill(t.id.begin(), t.id.end(), 5u);
  Stats s;
  DrawItem moved = d;
  moved.eyeFromModel[3] = Vec4f(100.0f, 0.0f, 0.0f, 1.0f);  // far off to the right: no pixels
  Rasterizer().render(view, std::span<const DrawItem>(&moved, 1), t, &s);
  for (size_t k = 0; k < t.id.size(); ++k) {
    EXPECT_EQ(t.id[k], NO_PRIMITIVE);
    EXPECT_EQ(t.depth[k], 0.0f);
    EXPECT_EQ(t.colour[k], 0xFF0000FFu);  // opaque red, R in the low byte
  }
  EXPECT_EQ(s.trianglesOutside, 2u);
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t, &s);
  EXPECT_EQ(s.drawsIn, 2u);
  EXPECT_EQ(s.trianglesIn, 4u);
  EXPECT_EQ(s.trianglesRasterized, 2u);
  EXPECT_EQ(s.fragmentsShaded, uint64_t(W * H));
  EXPECT_TRUE(t.count.empty());
  EXPECT_TRUE(t.surface.empty());
}

// A texture without texels and a draw without normals still render (base colour, flat normal).
TEST(Robustness, UnusableTextureAndMissingNormals) {
  Mesh m = facingQuad();
  m.normals.clear();
  m.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
  TextureView broken;  // no texels
  broken.width = 4;
  broken.height = 4;
  DrawItem d = m.draw();
  d.material.baseColourTexture = &broken;
  d.material.specular = 0.0f;
  View view = makeView(W, H, ShadingMode::Lit, FRUSTUM.clipFromEye());
  view.lights.ambient = Vec3f(0.0f);
  view.lights.directional.towardsLight = Vec3f(0.0f, 0.0f, 1.0f);
  view.lights.directional.colour = Vec3f(1.0f);
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t);
  for (uint32_t c : t.colour) EXPECT_EQ(c, 0xFFFFFFFFu);  // white, lit head-on by the flat normal
}

}  // namespace
}  // namespace rastertest
