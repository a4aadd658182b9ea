// White-box test of the transform stage (engine/raster/Transform.cpp): its vector lanes give,
// bit for bit, what the scalar definition gives (VertexTransform.h's per-vertex float transform,
// computeOutcode's double outcodes, pixelFromClip and nearbyint snapping), for every batch
// position and tail length, including vertices behind the eye, far outside and not finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../../../engine/raster/Transform.h"
#include "StageTestUtil.h"
#include "cavern/raster/VertexTransform.h"

namespace rastertest {
namespace {

// The scalar definition of one transformed vertex (the stage's pre-vector code).
struct Reference {
  Vec4f clip, eye;
  Vec3f normal;
  Vec2f uv;
  uint32_t outcode;
  bool inside;
  int32_t sx, sy;
  double px, py, invW, depth;
  bool finite;
};

Reference reference(const DrawItem& d, const ViewConstants& view, uint32_t i) {
  Reference r{};
  const float* p = d.positions + 3 * size_t(i);
  const Mat4f clipFromModel = drawClipFromModel(d, view.clipFromEye);
  r.eye = eyeFromModelPoint(d.eyeFromModel, Vec3f(p[0], p[1], p[2]));
  r.clip = clipFromModelPoint(clipFromModel, Vec3f(p[0], p[1], p[2]));
  r.normal = d.normals ? d.eyeNormalFromModel * Vec3f(d.normals[3 * i], d.normals[3 * i + 1], d.normals[3 * i + 2])
                       : Vec3f(0.0f);
  r.uv = d.uvs ? Vec2f(d.uvs[2 * i], d.uvs[2 * i + 1]) : Vec2f(0.0f);
  r.outcode = computeOutcode(r.clip, view);
  const bool clipFinite = std::isfinite(r.clip.x) && std::isfinite(r.clip.y) && std::isfinite(r.clip.z) &&
                          std::isfinite(r.clip.w);
  r.finite = clipFinite && std::isfinite(r.eye.x) && std::isfinite(r.eye.y) && std::isfinite(r.eye.z) &&
             std::isfinite(r.normal.x) && std::isfinite(r.normal.y) && std::isfinite(r.normal.z) &&
             std::isfinite(r.uv.x) && std::isfinite(r.uv.y);
  r.inside = clipFinite && !(r.outcode & OUT_CLIP_MASK);
  if (r.inside) {
    pixelFromClip(r.clip.x, r.clip.y, r.clip.w, view, r.px, r.py);
    r.sx = int32_t(std::nearbyint(r.px * double(SUBPIXEL_ONE)));
    r.sy = int32_t(std::nearbyint(r.py * double(SUBPIXEL_ONE)));
    r.invW = 1.0 / double(r.clip.w);
    r.depth = double(r.clip.z) / double(r.clip.w);
  }
  return r;
}

void expectMatches(const DrawItem& d, const ViewConstants& view, uint32_t i, const TransformedVertex& v) {
  const Reference r = reference(d, view, i);
  SCOPED_TRACE(testing::Message() << "vertex " << i);
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_POSITION + 0], r.eye.x));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_POSITION + 1], r.eye.y));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_POSITION + 2], r.eye.z));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_NORMAL + 0], r.normal.x));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_NORMAL + 1], r.normal.y));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_EYE_NORMAL + 2], r.normal.z));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_UV + 0], r.uv.x));
  EXPECT_TRUE(sameBits(v.varyings[VARYING_UV + 1], r.uv.y));
  EXPECT_EQ(v.outcode, r.outcode);
  if (r.inside) {
    EXPECT_EQ(v.sx, r.sx);
    EXPECT_EQ(v.sy, r.sy);
    EXPECT_TRUE(sameBits(v.px, r.px));
    EXPECT_TRUE(sameBits(v.py, r.py));
    EXPECT_TRUE(sameBits(v.invW, r.invW));
    EXPECT_TRUE(sameBits(v.depth, r.depth));
  }
}

// An off-axis frustum for an eye near a wall corner, and an affine model transform.
Mat4f skewedClipFromEye() { return Frustum{-0.2, 3.1, -1.7, 0.4, 0.05}.clipFromEye(); }

Mat4f modelTransform(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Mat4f m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = (c == r ? 1.5f : 0.0f) + 0.4f * u(rng);
  m[3] = Vec4f(2.0f * u(rng), 2.0f * u(rng), -3.0f + u(rng), 1.0f);
  return m;
}

TEST(TransformStage, VectorLanesMatchTheScalarDefinitionBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const ViewConstants view = viewConstants(1024, 768, skewedClipFromEye());
  const uint32_t n = 1000;
  std::vector<float> positions(3 * n), normals(3 * n), uvs(2 * n);
  for (uint32_t i = 0; i < n; ++i) {
    // Mostly near the view, some far beside it (outside the guard band), some behind the eye.
    const float spread = i % 7 == 0 ? 400.0f : (i % 11 == 0 ? 1e5f : 2.0f);
    for (int k = 0; k < 3; ++k) positions[3 * i + k] = spread * u(rng);
    if (i % 13 == 0) positions[3 * i + 2] = 5.0f;  // behind the eye
    for (int k = 0; k < 3; ++k) normals[3 * i + k] = u(rng);
    for (int k = 0; k < 2; ++k) uvs[2 * i + k] = 4.0f * u(rng);
  }
  for (int variant = 0; variant < 4; ++variant) {
    DrawItem d;
    d.positions = positions.data();
    d.normals = variant & 1 ? normals.data() : nullptr;
    d.uvs = variant & 2 ? uvs.data() : nullptr;
    d.vertexCount = n;
    d.eyeFromModel = modelTransform(rng);
    d.eyeNormalFromModel = Mat3f(glm::transpose(glm::inverse(d.eyeFromModel)));
    if (variant == 3) d.clipFromModel = Mat4f(Mat4d(view.clipFromEye) * Mat4d(d.eyeFromModel));
    // Every start offset and tail length of a four-lane batch.
    for (uint32_t first : {0u, 1u, 2u, 3u, 5u})
      for (uint32_t count : {1u, 2u, 3u, 4u, 7u, 994u}) {
        std::vector<TransformedVertex> out(n);
        const bool ok = transformVertices(d, view, first, count, out.data());
        EXPECT_TRUE(ok);
        for (uint32_t i = first; i < first + count; ++i) expectMatches(d, view, i, out[i]);
      }
  }
}

TEST(TransformStage, NonFiniteVerticesAreReportedInEveryLane) {
  const ViewConstants view = viewConstants(640, 480, skewedClipFromEye());
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (uint32_t bad = 0; bad < 6; ++bad)
    for (float value : {inf, -inf, nan, 3e38f}) {
      std::vector<float> positions(3 * 6, 0.25f), uvs(2 * 6, 0.5f);
      for (uint32_t i = 0; i < 6; ++i) positions[3 * i + 2] = -2.0f;
      DrawItem d;
      d.positions = positions.data();
      d.vertexCount = 6;
      // 3e38 is finite, but 2.0 * 3e38 overflows the float transform to infinity.
      d.eyeFromModel = Mat4f(2.0f);
      d.eyeFromModel[3][3] = 1.0f;
      if (bad % 2) {
        d.uvs = uvs.data();
        uvs[2 * bad] = value;
      } else {
        positions[3 * bad + bad % 3] = value;
      }
      std::vector<TransformedVertex> out(6);
      const bool ok = transformVertices(d, view, 0, 6, out.data());
      const bool expectOk = d.uvs && value == 3e38f;  // a large uv is just a uv
      EXPECT_EQ(ok, expectOk) << "vertex " << bad << " value " << value;
      for (uint32_t i = 0; i < 6; ++i) expectMatches(d, view, i, out[i]);
    }
}

TEST(TransformStage, VerticesExactlyOnThePlanesGetTheScalarOutcodes) {
  // Identity-like clip: eye (xc, yc, -w) has clip (xc, yc, n, w); vertices on and next to the
  // near and viewport planes (where a float comparison could disagree with the double one).
  const float n = 0.25f;
  const ViewConstants view = viewConstants(800, 600, identityLikeClipFromEye(n));
  std::vector<float> positions;
  for (float w : {n, std::nextafter(n, 0.0f), std::nextafter(n, 1.0f), 1.0f, 3.5f})
    for (float fx : {-1.0f, 1.0f, 0.5f})
      for (float fy : {-1.0f, 1.0f, 0.0f})
        for (float nudge : {0.0f, 1e-7f, -1e-7f}) {
          positions.push_back(fx * w * (1.0f + nudge));
          positions.push_back(fy * w);
          positions.push_back(-w);
        }
  DrawItem d;
  d.positions = positions.data();
  d.vertexCount = uint32_t(positions.size() / 3);
  std::vector<TransformedVertex> out(d.vertexCount);
  EXPECT_TRUE(transformVertices(d, view, 0, d.vertexCount, out.data()));
  uint32_t onPlane = 0;
  for (uint32_t i = 0; i < d.vertexCount; ++i) {
    expectMatches(d, view, i, out[i]);
    const Reference r = reference(d, view, i);
    onPlane += out[i].outcode == 0 && (std::fabs(r.clip.x) == r.clip.w || r.clip.z == r.clip.w);
  }
  EXPECT_GT(onPlane, 0u);  // some vertices lie exactly on a plane (inside it)
}

}  // namespace
}  // namespace rastertest
