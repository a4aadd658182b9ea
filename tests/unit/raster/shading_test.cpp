// Shading: a lit plane against a double Blinn-Phong reference, bilinear textures (repeat and
// clamp) against a double sampler, texture row order and sRGB encoding, within 1/255.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"
#include "SrgbReference.h"

namespace rastertest {
namespace {

// A quad facing the eye (normal towards it, counter-clockwise) through the given corners.
Mesh quad(D3 origin, D3 e1, D3 e2, bool withNormals) {
  Mesh m;
  const D3 n = normalize(cross(e1, e2));
  const D3 corners[4] = {origin, origin + e1, origin + e1 + e2, origin + e2};
  const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) {
    m.addVertex(corners[k]);
    if (withNormals) m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
    m.uvs.insert(m.uvs.end(), {float(uv[k][0]), float(uv[k][1])});
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// Where the ray through pixel centre (i, j) meets the quad: surface coordinates (s, t), hit point.
bool hitQuad(const Frustum& f, int w, int h, int i, int j, D3 origin, D3 e1, D3 e2, double& s, double& t, D3& hit) {
  const D3 n = cross(e1, e2);
  const D3 dir = rayThroughPixel(f, w, h, i + 0.5, j + 0.5);
  const double hd = dot(n, origin) / dot(n, dir);
  if (!(hd > 0)) return false;
  hit = dir * hd;
  const D3 r = hit - origin;
  const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2), det = a11 * a22 - a12 * a12;
  s = (dot(r, e1) * a22 - dot(r, e2) * a12) / det;
  t = (dot(r, e2) * a11 - dot(r, e1) * a12) / det;
  return true;
}

TEST(Shading, LitPlaneMatchesBlinnPhongReference) {
  constexpr int W = 160, H = 120;
  const Frustum f{-0.05, 0.04, -0.03, 0.035, 0.05};
  const D3 origin{-1.6, -1.2, -1.4}, e1{3.0, 0.2, -1.5}, e2{0.3, 2.6, -0.8};
  const Mesh m = quad(origin, e1, e2, true);
  DrawItem d = m.draw();
  d.material.baseColour = Vec4f(0.8f, 0.5f, 0.3f, 0.75f);
  d.material.specular = 0.4f;
  d.material.shininess = 24.0f;
  View view = makeView(W, H, ShadingMode::Lit, f.clipFromEye());
  view.lights.ambient = Vec3f(0.05f, 0.06f, 0.07f);
  const D3 towards = normalize(D3{0.3, 0.5, 0.8});
  view.lights.directional.towardsLight = Vec3f(float(towards.x), float(towards.y), float(towards.z));
  view.lights.directional.colour = Vec3f(0.6f, 0.55f, 0.5f);
  const D3 lamp{0.4, 0.7, -0.9};
  view.lights.point.position = Vec3f(float(lamp.x), float(lamp.y), float(lamp.z));
  view.lights.point.colour = Vec3f(0.5f, 0.4f, 0.35f);
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t);

  const D3 n = normalize(cross(e1, e2));
  const double base[3] = {0.8, 0.5, 0.3}, ambient[3] = {0.05, 0.06, 0.07};
  const double dirColour[3] = {0.6, 0.55, 0.5}, pointColour[3] = {0.5, 0.4, 0.35};
  int judged = 0, worst = 0, specularPixels = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      double s, tt;
      D3 p;
      if (!hitQuad(f, W, H, i, j, origin, e1, e2, s, tt, p) || s < 0.01 || s > 0.99 || tt < 0.01 || tt > 0.99) continue;
      const D3 v = normalize(p * -1.0);
      double rgb[3];
      for (int c = 0; c < 3; ++c) rgb[c] = base[c] * ambient[c];
      auto addLight = [&](D3 l, const double* colour, double atten) {
        const double ndl = dot(n, l);
        if (ndl <= 0) return;
        const D3 hv = normalize(l + v);
        const double spec = 0.4 * std::pow(std::max(dot(n, hv), 0.0), 24.0);
        specularPixels += spec * atten > 0.02;
        for (int c = 0; c < 3; ++c) rgb[c] += colour[c] * atten * (base[c] * ndl + spec);
      };
      addLight(towards, dirColour, 1.0);
      const D3 toLamp = lamp - p;
      addLight(normalize(toLamp), pointColour, 1.0 / dot(toLamp, toLamp));
      const uint32_t got = t.colour[size_t(j) * W + i];
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(channel(got, c) - srgbByte(rgb[c]));
        worst = std::max(worst, diff);
        EXPECT_LE(diff, 1) << "pixel " << i << "," << j << " channel " << c;
      }
      EXPECT_EQ(channel(got, 3), int(std::lround(0.75 * 255)));
      ++judged;
    }
  EXPECT_GT(judged, W * H / 4);
  EXPECT_GT(specularPixels, 50);  // the highlight is in view
}

// Bilinear sampling of a 5 x 3 texture with uv beyond [0, 1]: repeat in s, clamp in t and the
// other way round, on an unlit screen-aligned quad (uv affine in screen space).
TEST(Shading, BilinearTextureMatchesReference) {
  constexpr int W = 150, H = 110, TW = 5, TH = 3;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> texels(TW * TH * 4);
  for (float& v : texels) v = unit(rng);
  const Frustum f{-0.05, 0.05, -0.04, 0.04, 0.05};
  const double z = -2.0;
  // Quad covering most of the view; uv from (-0.6, -0.4) to (1.7, 1.45).
  const D3 origin{-1.8, -1.4, z}, e1{3.6, 0, 0}, e2{0, 2.8, 0};
  const double u0 = -0.6, u1 = 1.7, v0 = -0.4, v1 = 1.45;
  for (int mode = 0; mode < 2; ++mode) {
    TextureView tex;
    tex.texels = texels.data();
    tex.width = TW;
    tex.height = TH;
    tex.repeatS = mode == 0;
    tex.repeatT = mode == 1;
    Mesh m = quad(origin, e1, e2, false);
    const double uvs[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    m.uvs.clear();
    for (const auto& uv : uvs) m.uvs.insert(m.uvs.end(), {float(uv[0]), float(uv[1])});
    DrawItem d = m.draw();
    d.material.unlit = true;
    d.material.baseColour = Vec4f(1.0f, 0.9f, 0.8f, 1.0f);
    d.material.baseColourTexture = &tex;
    Target t;
    Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&d, 1), t);

    auto wrap = [](double c, int size, bool repeat, int& a, int& b, double& frac) {
      if (repeat) c -= std::floor(c);
      else c = std::clamp(c, 0.0, 1.0);
      const double x = c * size - 0.5;
      const double fl = std::floor(x);
      frac = x - fl;
      a = int(fl);
      b = a + 1;
      if (repeat) {
        a = (a % size + size) % size;
        b = (b % size + size) % size;
      } else {
        a = std::clamp(a, 0, size - 1);
        b = std::clamp(b, 0, size - 1);
      }
    };
    const double factor[3] = {1.0, 0.9, 0.8};
    int judged = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        double s, tt;
        D3 p;
        if (!hitQuad(f, W, H, i, j, origin, e1, e2, s, tt, p) || s < 0.005 || s > 0.995 || tt < 0.005 || tt > 0.995)
          continue;
        const double u = u0 + s * (u1 - u0), v = v0 + tt * (v1 - v0);
        int ia, ib, ja, jb;
        double fx, fy;
        wrap(u, TW, tex.repeatS, ia, ib, fx);
        wrap(v, TH, tex.repeatT, ja, jb, fy);
        const uint32_t got = t.colour[size_t(j) * W + i];
        for (int c = 0; c < 3; ++c) {
          auto at = [&](int x, int y) { return double(texels[size_t((y * TW + x) * 4 + c)]); };
          const double ref = ((1 - fx) * (1 - fy) * at(ia, ja) + fx * (1 - fy) * at(ib, ja) +
                              (1 - fx) * fy * at(ia, jb) + fx * fy * at(ib, jb)) * factor[c];
          EXPECT_LE(std::abs(channel(got, c) - srgbByte(ref)), 1) << "mode " << mode << " pixel " << i << "," << j;
        }
        ++judged;
      }
    EXPECT_GT(judged, W * H / 2);
  }
}

// uv (0, 0) is texel row 0, the first row of the array: a 1 x 2 texture, first row red, second
// blue, clamped, on an unlit quad whose v grows downwards.
TEST(Shading, TextureRowZeroIsVZeroAndUnlitIsBaseColour) {
  constexpr int W = 40, H = 40;
  const float texels[8] = {1, 0, 0, 1, 0, 0, 1, 1};
  TextureView tex;
  tex.texels = texels;
  tex.width = 1;
  tex.height = 2;
  tex.repeatS = tex.repeatT = false;
  const Frustum f{-0.05, 0.05, -0.05, 0.05, 0.05};
  Mesh m = quad(D3{-2, -2, -1}, D3{4, 0, 0}, D3{0, 4, 0}, false);
  const double uvs[4][2] = {{0, 2}, {1, 2}, {1, -1}, {0, -1}};  // v from -1 at the top to 2
  m.uvs.clear();
  for (const auto& uv : uvs) m.uvs.insert(m.uvs.end(), {float(uv[0]), float(uv[1])});
  DrawItem d = m.draw();
  d.material.unlit = true;
  d.material.baseColourTexture = &tex;
  Target t;
  Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&d, 1), t);
  // The quad is twice the view: the top image row has v < 0 (clamped: row 0), the bottom v > 1.
  EXPECT_EQ(t.colour[0] & 0xFFFFFFu, 0x0000FFu);              // red in the low byte
  EXPECT_EQ(t.colour[(H - 1) * W] & 0xFFFFFFu, 0xFF0000u);    // blue
  // Without the texture an unlit material outputs its base colour, sRGB-encoded.
  d.material.baseColourTexture = nullptr;
  d.material.baseColour = Vec4f(0.5f, 0.2f, 0.01f, 1.0f);
  Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&d, 1), t);
  for (uint32_t c : t.colour) {
    ASSERT_EQ(channel(c, 0), srgbByte(0.5));
    ASSERT_EQ(channel(c, 1), srgbByte(0.2));
    ASSERT_EQ(channel(c, 2), srgbByte(0.01));
    ASSERT_EQ(channel(c, 3), 255);
  }
}

}  // namespace
}  // namespace rastertest
