// Builds mip chains by exact area averaging in linear light (floor halving for odd sizes).
#include "cavern/scene/Mipmap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cavern {

int mipSize(int size, int level) noexcept {
  if (size < 1) return 0;
  if (level >= 31) return 1;
  return std::max(1, size >> level);
}

int mipLevelCount(int width, int height) noexcept {
  if (width < 1 || height < 1) return 0;
  int n = 1;
  for (int m = std::max(width, height); m > 1; m >>= 1) ++n;
  return n;
}

namespace {

// The source texels and weights one destination texel reads along one axis.
struct Taps {
  int first = 0;
  int count = 0;
  float weight[3] = {0.0f, 0.0f, 0.0f};
};

// Destination texel i covers [i r, (i + 1) r) of the source (r = from / to, in [2, 3) or 1);
// source texel k gets weight |[k, k+1) intersected with that| / r. Computed in double.
std::vector<Taps> tapsFor(int from, int to) {
  std::vector<Taps> taps(static_cast<size_t>(to));
  const double r = double(from) / double(to);
  for (int i = 0; i < to; ++i) {
    // Footprint ends as exact quotients (i * from is an integer; the quotient is exact whenever
    // it is an integer, so no tap of zero weight appears).
    const double lo = double(int64_t(i) * from) / to, hi = double(int64_t(i + 1) * from) / to;
    Taps& t = taps[size_t(i)];
    t.first = int(std::floor(lo));
    const int last = std::min(from - 1, int(std::ceil(hi)) - 1);
    t.count = last - t.first + 1;
    for (int k = 0; k < t.count; ++k) {
      const double a = std::max(lo, double(t.first + k)), b = std::min(hi, double(t.first + k + 1));
      t.weight[k] = float((b - a) / r);
    }
  }
  return taps;
}

}  // namespace

Texture::Level downsample(const float* texels, int width, int height) {
  Texture::Level out;
  out.width = mipSize(width, 1);
  out.height = mipSize(height, 1);
  const std::vector<Taps> tx = tapsFor(width, out.width), ty = tapsFor(height, out.height);
  // Rows first: width x height -> out.width x height.
  std::vector<float> rows(size_t(out.width) * size_t(height) * 4);
  for (int y = 0; y < height; ++y) {
    const float* src = texels + size_t(y) * size_t(width) * 4;
    float* dst = rows.data() + size_t(y) * size_t(out.width) * 4;
    for (int x = 0; x < out.width; ++x) {
      const Taps& t = tx[size_t(x)];
      for (int c = 0; c < 4; ++c) {
        float sum = 0.0f;
        for (int k = 0; k < t.count; ++k) sum += t.weight[k] * src[size_t(t.first + k) * 4 + size_t(c)];
        dst[size_t(x) * 4 + size_t(c)] = sum;
      }
    }
  }
  // Then columns: out.width x height -> out.width x out.height.
  const size_t rowFloats = size_t(out.width) * 4;
  out.texels.assign(rowFloats * size_t(out.height), 0.0f);
  for (int y = 0; y < out.height; ++y) {
    const Taps& t = ty[size_t(y)];
    float* dst = out.texels.data() + size_t(y) * rowFloats;
    for (int k = 0; k < t.count; ++k) {
      const float* src = rows.data() + size_t(t.first + k) * rowFloats;
      const float w = t.weight[k];
      for (size_t i = 0; i < rowFloats; ++i) dst[i] += w * src[i];
    }
  }
  return out;
}

std::vector<Texture::Level> buildMipChain(const float* texels, int width, int height) {
  std::vector<Texture::Level> chain;
  const int n = mipLevelCount(width, height);
  if (n <= 1 || texels == nullptr) return chain;
  chain.reserve(size_t(n - 1));
  chain.push_back(downsample(texels, width, height));
  while (chain.back().width > 1 || chain.back().height > 1) {
    const Texture::Level& above = chain.back();
    chain.push_back(downsample(above.texels.data(), above.width, above.height));
  }
  return chain;
}

void buildMips(Texture& texture) {
  texture.mips.clear();
  if (texture.width < 1 || texture.height < 1 ||
      texture.texels.size() != size_t(texture.width) * size_t(texture.height) * 4)
    return;
  texture.mips = buildMipChain(texture.texels.data(), texture.width, texture.height);
}

}  // namespace cavern
