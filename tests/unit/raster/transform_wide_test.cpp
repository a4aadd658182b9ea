// The transform stage's eight-lane float stage (two batches at once, AVX builds): every vertex of
// a draw transformed in a run of eight equals, byte for byte, the same vertex transformed alone
// (the one-vertex tail path), and a non-finite position, normal or uv in any of the eight lanes
// is reported.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../../../engine/raster/Transform.h"
#include "StageTestUtil.h"

namespace rastertest {
namespace {

Mat4f skewedProjection() {
  Mat4f m(0.0f);
  m[0][0] = 1.3f;
  m[2][0] = 0.2f;
  m[1][1] = 1.7f;
  m[2][1] = -0.1f;
  m[3][2] = 0.1f;
  m[2][3] = -1.0f;
  return m;
}

struct Soup {
  std::vector<float> positions, normals, uvs;
  explicit Soup(uint32_t n, uint32_t seed) : positions(3 * n), normals(3 * n), uvs(2 * n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (uint32_t i = 0; i < n; ++i) {
      const float spread = i % 5 == 0 ? 300.0f : 2.0f;  // some outside the guard band
      for (int k = 0; k < 3; ++k) positions[3 * i + k] = spread * u(rng);
      if (i % 9 == 0) positions[3 * i + 2] = 4.0f;  // behind the eye
      for (int k = 0; k < 3; ++k) normals[3 * i + k] = u(rng);
      for (int k = 0; k < 2; ++k) uvs[2 * i + k] = 3.0f * u(rng);
    }
  }
  DrawItem draw(bool withNormals, bool withUvs) const {
    DrawItem d;
    d.positions = positions.data();
    d.normals = withNormals ? normals.data() : nullptr;
    d.uvs = withUvs ? uvs.data() : nullptr;
    d.vertexCount = uint32_t(positions.size() / 3);
    d.eyeFromModel = Mat4f(1.0f);
    d.eyeFromModel[3] = Vec4f(0.3f, -0.2f, -3.0f, 1.0f);
    d.eyeFromModel[0][1] = 0.25f;
    d.eyeNormalFromModel = Mat3f(glm::transpose(glm::inverse(d.eyeFromModel)));
    return d;
  }
};

TEST(TransformWide, RunsOfEightEqualOneVertexAtATime) {
  const ViewConstants view = viewConstants(1024, 768, skewedProjection());
  const Soup soup(61, 3);
  for (int variant = 0; variant < 4; ++variant) {
    const DrawItem d = soup.draw(variant & 1, variant & 2);
    for (uint32_t first : {0u, 1u, 4u, 7u}) {
      const uint32_t count = d.vertexCount - first;
      std::vector<TransformedVertex> batch(d.vertexCount), single(d.vertexCount);
      EXPECT_TRUE(transformVertices(d, view, first, count, batch.data()));
      for (uint32_t i = first; i < d.vertexCount; ++i) EXPECT_TRUE(transformVertices(d, view, i, 1, single.data()));
      for (uint32_t i = first; i < d.vertexCount; ++i)
        EXPECT_EQ(std::memcmp(&batch[i], &single[i], sizeof(TransformedVertex)), 0) << "variant " << variant << " vertex " << i;
    }
  }
}

TEST(TransformWide, NonFiniteDataIsReportedInEveryLane) {
  const ViewConstants view = viewConstants(640, 480, skewedProjection());
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (uint32_t bad = 0; bad < 16; ++bad)
    for (int field = 0; field < 3; ++field)
      for (float value : {inf, nan}) {
        Soup soup(16, 7);
        for (uint32_t i = 0; i < 16; ++i) soup.positions[3 * i + 2] = -2.0f - 0.1f * float(i);
        if (field == 0) soup.positions[3 * bad + bad % 3] = value;
        if (field == 1) soup.normals[3 * bad + bad % 3] = value;
        if (field == 2) soup.uvs[2 * bad + bad % 2] = value;
        const DrawItem d = soup.draw(true, true);
        std::vector<TransformedVertex> out(16);
        EXPECT_FALSE(transformVertices(d, view, 0, 16, out.data())) << "vertex " << bad << " field " << field;
      }
  Soup clean(16, 7);
  std::vector<TransformedVertex> out(16);
  EXPECT_TRUE(transformVertices(clean.draw(true, true), view, 0, 16, out.data()));
}

}  // namespace
}  // namespace rastertest
