// Bilinear sampling of linear RGBA float textures with repeat or clamp-to-edge wrapping.
#include "TextureSampler.h"

#include <cmath>

namespace cavern::raster {

bool isUsable(const TextureView& texture) noexcept {
  return texture.texels != nullptr && texture.width > 0 && texture.height > 0;
}

namespace {

// The two texel indices either side of coordinate s (in [0,1) units) and the weight of the
// second: position s * size - 0.5 between texel centres.
void footprint(float s, int size, bool repeat, int& i0, int& i1, float& frac) noexcept {
  if (!std::isfinite(s)) s = 0.0f;
  double x;
  if (repeat) {
    const double r = double(s) - std::floor(double(s));  // [0, 1]
    x = r * size - 0.5;
  } else {
    const double c = s < 0.0f ? 0.0 : (s > 1.0f ? 1.0 : double(s));
    x = c * size - 0.5;
  }
  const double fl = std::floor(x);
  frac = float(x - fl);
  int a = int(fl), b = a + 1;
  if (repeat) {
    a = ((a % size) + size) % size;
    b = ((b % size) + size) % size;
  } else {
    a = a < 0 ? 0 : (a >= size ? size - 1 : a);
    b = b < 0 ? 0 : (b >= size ? size - 1 : b);
  }
  i0 = a;
  i1 = b;
}

Vec4f texel(const TextureView& t, int i, int j) noexcept {
  const float* p = t.texels + (size_t(j) * size_t(t.width) + size_t(i)) * 4;
  return Vec4f(p[0], p[1], p[2], p[3]);
}

}  // namespace

Vec4f sampleBilinear(const TextureView& t, float u, float v) noexcept {
  int i0, i1, j0, j1;
  float fx, fy;
  footprint(u, t.width, t.repeatS, i0, i1, fx);
  footprint(v, t.height, t.repeatT, j0, j1, fy);
  const Vec4f top = texel(t, i0, j0) * (1.0f - fx) + texel(t, i1, j0) * fx;
  const Vec4f bottom = texel(t, i0, j1) * (1.0f - fx) + texel(t, i1, j1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

}  // namespace cavern::raster

namespace cavern::raster {

float textureLod(const TextureView& t, float dudx, float dvdx, float dudy, float dvdy) noexcept {
  const float ax = dudx * float(t.width), ay = dvdx * float(t.height);
  const float bx = dudy * float(t.width), by = dvdy * float(t.height);
  const float rho2 = std::fmax(ax * ax + ay * ay, bx * bx + by * by);
  return 0.5f * std::log2(rho2);
}

Vec4f sampleTexture(const TextureView& t, TextureFilter, float u, float v, float) noexcept {
  return sampleBilinear(t, u, v);
}

}  // namespace cavern::raster
