// Stress (projection.md stress 5): the eye inside a closed tessellated sphere, so every pixel's
// ray meets the surface exactly once. Sub-pixel triangles, pole slivers, triangles crossing the
// eye plane (w < 0) and the guard band: coverage must still be exactly 1 at every pixel.
#include <gtest/gtest.h>

#include <numbers>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

// A UV sphere of radius 1 around the model origin: `rings` latitude bands of `segments` quads,
// split into two triangles each (the polar bands keep their zero-area triangles), outward CCW.
Mesh uvSphere(int segments, int rings) {
  Mesh m;
  for (int j = 0; j <= rings; ++j) {
    const double theta = std::numbers::pi * j / rings;
    for (int i = 0; i <= segments; ++i) {
      const double phi = 2 * std::numbers::pi * (i % segments) / segments;
      m.addVertex(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    }
  }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 2, d = a + segments + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

// eyeFromModel: a rotation about a random axis, then a translation that puts the eye (the eye
// frame's origin) at `offset` from the sphere centre (|offset| well below the radius).
Mat4f placement(std::mt19937& rng, double offsetLength) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Vec3f axis(unit(rng), unit(rng), unit(rng));
  if (glm::length(axis) < 0.1f) axis = Vec3f(0, 1, 0);
  const float angle = 3.14159f * unit(rng);
  const Mat4f rotation = Mat4f(glm::angleAxis(angle, glm::normalize(axis)));
  Vec3f offset(unit(rng), unit(rng), unit(rng));
  offset = glm::normalize(offset) * float(offsetLength);
  Mat4f m = rotation;
  m[3] = Vec4f(-offset, 1.0f);  // sphere centre at -offset in the eye frame
  return m;
}

void expectCoveredOnce(const Mesh& sphere, const Mat4f& eyeFromModel, const Frustum& f, int width, int height,
                       const char* what) {
  DrawItem d = sphere.draw();
  d.eyeFromModel = eyeFromModel;
  d.boundsRadius = 1.0f;
  Target t;
  Stats stats;
  Rasterizer().render(makeView(width, height, ShadingMode::CoverageCount, f.clipFromEye()),
                      std::span<const DrawItem>(&d, 1), t, &stats);
  int wrong = 0;
  for (uint32_t c : t.count) wrong += c != 1;
  EXPECT_EQ(wrong, 0) << what;
  EXPECT_EQ(stats.drawsCulled, 0u);

  // Lit, with the faces turned inwards (they face the eye): every pixel drawn, finite depth.
  Mesh inward = sphere;
  for (size_t k = 0; k < inward.indices.size(); k += 3) std::swap(inward.indices[k + 1], inward.indices[k + 2]);
  DrawItem li = inward.draw();
  li.eyeFromModel = eyeFromModel;
  Target lit;
  Rasterizer().render(makeView(width, height, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&li, 1), lit);
  int missing = 0;
  for (size_t k = 0; k < lit.id.size(); ++k) {
    missing += lit.id[k] == NO_PRIMITIVE;
    ASSERT_TRUE(lit.depth[k] > 0.0f && lit.depth[k] <= 1.0f) << what;
  }
  EXPECT_EQ(missing, 0) << what;
}

TEST(Stress, EyeInsideClosedSphereEveryPixelCoveredOnce) {
  std::mt19937 rng(12);
  const Frustum frusta[] = {{-0.05, 0.05, -0.04, 0.04, 0.05}, {-0.09, 0.01, -0.01, 0.07, 0.05}, {-0.02, 0.02, -0.1, 0.1, 0.01}};
  uint64_t clipped = 0;
  // Coarse spheres have big triangles reaching from in front of the eye to behind it (clipped
  // at the near plane, their vertices far outside the guard band); fine ones have slivers.
  for (auto [segments, rings] : {std::pair{6, 3}, std::pair{9, 5}, std::pair{16, 8}, std::pair{64, 32}}) {
    const Mesh sphere = uvSphere(segments, rings);
    for (int pose = 0; pose < 12; ++pose) {
      expectCoveredOnce(sphere, placement(rng, 0.1 + 0.06 * pose), frusta[pose % 3], 160 + pose, 120 - pose, "uv sphere");
      DrawItem d = sphere.draw();
      d.eyeFromModel = placement(rng, 0.3);
      Target t;
      Stats s;
      Rasterizer().render(makeView(64, 48, ShadingMode::CoverageCount, frusta[0].clipFromEye()),
                          std::span<const DrawItem>(&d, 1), t, &s);
      clipped += s.trianglesClipped;
    }
  }
  EXPECT_GT(clipped, 20u);
}

// Half a million triangles, most smaller than a pixel.
TEST(Stress, EyeInsideFinelyTessellatedSphere) {
  std::mt19937 rng(99);
  const Mesh sphere = uvSphere(720, 360);
  ASSERT_GT(sphere.indices.size() / 3, 500000u);
  expectCoveredOnce(sphere, placement(rng, 0.5), Frustum{-0.06, 0.04, -0.03, 0.045, 0.05}, 240, 180, "uv sphere 720x360");
}

}  // namespace
}  // namespace rastertest
