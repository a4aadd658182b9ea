// Multi-sample shading position: a pixel that a triangle covers only in part is shaded inside
// the triangle (at the mean of its covered samples), not at its centre, where the interpolated
// texture coordinates would run past the triangle's own.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

// Texel 0 red, texel 1 blue: nearest sampling shows red for u < 0.5 and blue from 0.5 on.
struct RedBlue {
  float texels[8] = {1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f};
  TextureView view;
  RedBlue() {
    view.texels = texels;
    view.width = 2;
    view.height = 1;
    view.wrapS = view.wrapT = WrapMode::ClampToEdge;
    view.filter = TextureFilter::Nearest;
  }
};

class MsaaCentroid : public ::testing::TestWithParam<int> {};

// A triangle whose texture coordinates stay at u <= 0.499 (red), with a long edge along which
// u = 0.499: at that edge's partly covered pixels, shading at the pixel centre (up to 0.71 px
// outside) would extrapolate u past 0.5 and show blue. Every pixel must be red over black.
TEST_P(MsaaCentroid, PartlyCoveredPixelsShadeInsideTheTriangle) {
  constexpr int W = 64, H = 64;
  static const RedBlue texture;
  Mesh m;
  const double px[3] = {10.3, 40.6, 37.2}, py[3] = {30.1, 8.4, 55.7};
  const float u[3] = {0.0f, 0.499f, 0.499f};
  for (int k = 0; k < 3; ++k) {
    addPixelVertex(m, px[k], py[k], 1.0, W, H);
    m.uvs.insert(m.uvs.end(), {u[k], 0.5f});
  }
  m.indices = {0, 1, 2};
  DrawItem d = m.draw();
  d.material.unlit = true;
  d.material.doubleSided = true;
  d.material.baseColourTexture = &texture.view;
  View view = makeView(W, H, ShadingMode::Lit, identityLikeClipFromEye(0.1f));
  view.clearColour = Vec4f(0.0f, 0.0f, 0.0f, 1.0f);
  view.samples = GetParam();
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t);
  ASSERT_EQ(t.colour.size(), size_t(W) * H);
  int red = 0, partial = 0, blue = 0;
  for (uint32_t c : t.colour) {
    const uint32_t r = c & 255u, b = (c >> 16) & 255u;
    red += r == 255;
    partial += r > 0 && r < 255;
    blue += b > 0;
  }
  EXPECT_GT(red, 500);     // the triangle is drawn (about 700 px)...
  EXPECT_GT(partial, 40);  // ...with partly covered edge pixels
  EXPECT_EQ(blue, 0);
}

INSTANTIATE_TEST_SUITE_P(Samples, MsaaCentroid, ::testing::Values(4, 16));

}  // namespace
}  // namespace rastertest
