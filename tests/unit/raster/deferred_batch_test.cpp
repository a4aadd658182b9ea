// The deferred path's shading batches (a triangle's own eight-lane splats, and mixed batches of
// several small triangles' pixels) against the forward path, which shades each fragment as it
// passes the depth test: colour, id and surface must agree bit for bit in every shading model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

constexpr int W = 192, H = 144;

// A wavy height field in front of the eye: a grid of cols x rows cells over [x0, x1] x [y0, y1]
// at depth about z, with analytic normals and uvs. Fine grids give triangles of one to three
// pixels (the mixed batches), coarse ones triangles of hundreds (the splat path).
struct Field {
  std::vector<float> positions, normals, uvs;
  std::vector<uint32_t> indices;
};

Field makeField(int cols, int rows, float x0, float x1, float y0, float y1, float z, float amplitude) {
  Field f;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const float u = float(i) / float(cols), v = float(j) / float(rows);
      const float x = x0 + (x1 - x0) * u, y = y0 + (y1 - y0) * v;
      const float h = amplitude * std::sin(7.0f * x) * std::cos(5.0f * y);
      f.positions.insert(f.positions.end(), {x, y, z + h});
      // n ~ (-dh/dx, -dh/dy, 1)
      const float dx = amplitude * 7.0f * std::cos(7.0f * x) * std::cos(5.0f * y);
      const float dy = -amplitude * 5.0f * std::sin(7.0f * x) * std::sin(5.0f * y);
      const float len = std::sqrt(dx * dx + dy * dy + 1.0f);
      f.normals.insert(f.normals.end(), {-dx / len, -dy / len, 1.0f / len});
      f.uvs.insert(f.uvs.end(), {3.0f * u, 2.0f * v});
    }
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const uint32_t a = uint32_t(j * (cols + 1) + i), b = a + 1, c = a + uint32_t(cols + 1), d = c + 1;
      f.indices.insert(f.indices.end(), {a, b, d, a, d, c});  // counter-clockwise seen from +z
    }
  return f;
}

// A 16 x 16 checker texture with its mip chain (box-filtered), linear RGBA.
struct Checker {
  std::vector<std::vector<float>> texels;
  std::vector<TextureLevel> levels;
  TextureView view;

  Checker() {
    for (int w = 16; w >= 1; w /= 2) {
      std::vector<float> level(size_t(w) * size_t(w) * 4);
      for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x) {
          const bool odd = ((x * 16 / w) / 2 + (y * 16 / w) / 2) % 2 != 0;
          float* p = &level[(size_t(y) * size_t(w) + size_t(x)) * 4];
          p[0] = odd ? 0.9f : 0.2f;
          p[1] = odd ? 0.8f : 0.4f;
          p[2] = odd ? 0.3f : 0.7f;
          p[3] = 1.0f;
        }
      texels.push_back(std::move(level));
    }
    int w = 16;
    for (const auto& level : texels) {
      levels.push_back(TextureLevel{level.data(), w, w});
      w /= 2;
    }
    view.texels = texels[0].data();
    view.width = view.height = 16;
    view.levels = levels.data();
    view.levelCount = int(levels.size());
  }
};

DrawItem drawOf(const Field& f, const Material& m, uint32_t firstId) {
  DrawItem d;
  d.positions = f.positions.data();
  d.normals = f.normals.data();
  d.uvs = f.uvs.data();
  d.indices = f.indices.data();
  d.vertexCount = uint32_t(f.positions.size() / 3);
  d.triangleCount = uint32_t(f.indices.size() / 3);
  d.firstPrimitiveId = firstId;
  d.material = m;
  d.eyeFromModel = Mat4f(1.0f);
  return d;
}

View litView() {
  const Frustum fr{-0.6, 0.6, -0.45, 0.45, 0.5};
  View v = makeView(W, H, ShadingMode::Lit, fr.clipFromEye());
  v.writeSurface = true;
  v.lights.ambient = Vec3f(0.05f, 0.05f, 0.06f);
  v.lights.directional.towardsLight = glm::normalize(Vec3f(0.3f, 0.5f, 0.8f));
  v.lights.directional.colour = Vec3f(0.55f, 0.5f, 0.45f);
  v.lights.point.position = Vec3f(0.3f, 0.6f, -1.2f);
  v.lights.point.colour = Vec3f(0.6f, 0.55f, 0.5f);
  return v;
}

// Renders the fine and coarse fields (or the coarse one alone: fine null) with the given
// material in the given alpha mode.
Target render(const Field* fine, const Field& coarse, Material m, AlphaMode mode) {
  m.alphaMode = mode;
  m.alphaCutoff = 0.0f;  // Mask: every fragment stays (alpha is 1), but it is shaded forward
  std::vector<DrawItem> draws = {drawOf(coarse, m, 1u << 20)};
  if (fine) draws.insert(draws.begin(), drawOf(*fine, m, 0));
  View view = litView();
  Target t;
  Rasterizer r;
  r.render(view, draws, t);
  return t;
}

struct Case {
  ShadingModel shading;
  bool textured, doubleSided;
};

// The case's material (the checker texture when textured).
Material materialOf(const Case& c) {
  static const Checker checker;
  Material m;
  m.baseColour = Vec4f(0.7f, 0.45f, 0.3f, 1.0f);
  m.specular = 0.5f;
  m.shininess = 30.0f;
  m.shading = c.shading;
  m.doubleSided = c.doubleSided;
  if (c.textured) m.baseColourTexture = &checker.view;
  return m;
}

// The coarse field (cells of about 40 px, nearer than the fine one, over the left half).
Field coarseField() { return makeField(6, 6, -0.5f, 0.05f, -0.3f, 0.3f, -0.8f, 0.03f); }

class DeferredBatch : public ::testing::TestWithParam<Case> {};

TEST_P(DeferredBatch, EqualsForwardShadingBitForBit) {
  const Case c = GetParam();
  // Fine: cells of about 0.9 x 0.9 px; coarse (nearer, over the left half): cells of about 40 px.
  const Field fine = makeField(210, 160, -1.2f, 1.2f, -0.9f, 0.9f, -1.0f, 0.04f);
  const Field coarse = coarseField();
  const Material m = materialOf(c);
  Field fineBack = fine;
  if (c.doubleSided)  // wound clockwise: back faces, their normals flipped to the eye
    for (size_t i = 0; i < fineBack.indices.size(); i += 3) std::swap(fineBack.indices[i + 1], fineBack.indices[i + 2]);

  const Target deferred = render(&fineBack, coarse, m, AlphaMode::Opaque);
  const Target forward = render(&fineBack, coarse, m, AlphaMode::Mask);
  ASSERT_EQ(deferred.colour.size(), size_t(W) * H);
  ASSERT_EQ(forward.colour.size(), deferred.colour.size());

  // Both paths ran on what they are meant for: many triangles show one to five pixels (mixed
  // batches), some show dozens (their own splats).
  std::map<uint32_t, int> pixelsOf;
  for (uint32_t id : deferred.id)
    if (id != NO_PRIMITIVE) ++pixelsOf[id];
  int small = 0, large = 0;
  for (const auto& [id, n] : pixelsOf) {
    small += n <= 5;
    large += n >= 24;
  }
  EXPECT_GT(small, 2000);
  EXPECT_GT(large, 20);

  int colourDiff = 0, idDiff = 0, surfaceDiff = 0;
  for (size_t i = 0; i < deferred.colour.size(); ++i) {
    colourDiff += deferred.colour[i] != forward.colour[i];
    idDiff += deferred.id[i] != forward.id[i];
    surfaceDiff += std::memcmp(&deferred.surface[i], &forward.surface[i], sizeof(SurfaceSample)) != 0;
  }
  EXPECT_EQ(colourDiff, 0);
  EXPECT_EQ(idDiff, 0);
  EXPECT_EQ(surfaceDiff, 0);
  // Not a blank image: the checks above compare something.
  EXPECT_GT(pixelsOf.size(), 5000u);
}

// The coarse field alone: every tile holds only triangles of dozens of pixels, whose visible
// pixels the resolve sorts a triangle's lanes at a time (with the fine field, tiles of one to
// three pixels per triangle are sorted pixel by pixel). Same comparison.
TEST_P(DeferredBatch, LargeTrianglesAloneEqualForwardShadingBitForBit) {
  const Field coarse = coarseField();
  const Material m = materialOf(GetParam());
  const Target deferred = render(nullptr, coarse, m, AlphaMode::Opaque);
  const Target forward = render(nullptr, coarse, m, AlphaMode::Mask);
  ASSERT_EQ(forward.colour.size(), deferred.colour.size());
  size_t covered = 0;
  int colourDiff = 0, idDiff = 0, surfaceDiff = 0;
  for (size_t i = 0; i < deferred.colour.size(); ++i) {
    covered += deferred.id[i] != NO_PRIMITIVE;
    colourDiff += deferred.colour[i] != forward.colour[i];
    idDiff += deferred.id[i] != forward.id[i];
    surfaceDiff += std::memcmp(&deferred.surface[i], &forward.surface[i], sizeof(SurfaceSample)) != 0;
  }
  EXPECT_GT(covered, 3000u);  // 72 triangles of about 40-100 pixels each
  EXPECT_EQ(colourDiff, 0);
  EXPECT_EQ(idDiff, 0);
  EXPECT_EQ(surfaceDiff, 0);
}

INSTANTIATE_TEST_SUITE_P(Models, DeferredBatch,
                         ::testing::Values(Case{ShadingModel::Phong, false, false}, Case{ShadingModel::Phong, true, false},
                                           Case{ShadingModel::Phong, false, true}, Case{ShadingModel::Gouraud, false, false},
                                           Case{ShadingModel::Gouraud, true, true}, Case{ShadingModel::Flat, false, false},
                                           Case{ShadingModel::Flat, true, false}));

}  // namespace
}  // namespace rastertest
