// White-box tests of the texture sampler (engine/raster/TextureSampler.cpp): nearest, bilinear and
// trilinear filtering, level of detail and the three wrap modes, against a long-double reference
// written here from the formulas of OpenGL 4.6 section 8.14, plus analytic cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../../../engine/raster/TextureSampler.h"

namespace cavern::raster {
namespace {

using LD = long double;

// A texture with its own (random, independent) content in every level: level selection errors
// show, unlike with a real mip chain whose levels resemble each other.
struct Chain {
  std::vector<std::vector<float>> texels;  // per level
  std::vector<TextureLevel> levels;
  TextureView view;

  Chain(int width, int height, int levelCount, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int w = width, h = height;
    for (int k = 0; k < levelCount; ++k) {
      std::vector<float> t(size_t(w) * size_t(h) * 4);
      for (float& x : t) x = unit(rng);
      texels.push_back(std::move(t));
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
    }
    w = width;
    h = height;
    for (int k = 0; k < levelCount; ++k) {
      levels.push_back(TextureLevel{texels[size_t(k)].data(), w, h});
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
    }
    view.texels = texels[0].data();
    view.width = width;
    view.height = height;
    view.levels = levels.data();
    view.levelCount = levelCount;
  }
  Chain(const Chain&) = delete;
};

// --- The reference: GL 4.6 section 8.14, in long double --------------------------------------

// Table 8.20's wrap of an integer texel coordinate; fmod(a, b) = a - b floor(a / b).
long long glWrap(long long coord, int size, WrapMode mode) {
  auto fmodFloor = [](long long a, long long b) { return a - b * (long long)std::floor(LD(a) / LD(b)); };
  switch (mode) {
    case WrapMode::Repeat:
      return fmodFloor(coord, size);
    case WrapMode::ClampToEdge:
      return std::clamp<long long>(coord, 0, size - 1);
    case WrapMode::MirroredRepeat: {
      const long long a = fmodFloor(coord, 2LL * size) - size;
      const long long mirror = a >= 0 ? a : -(1 + a);
      return (size - 1) - mirror;
    }
  }
  return 0;
}

LD texelOf(const TextureLevel& l, long long i, long long j, int c) {
  return LD(l.texels[(size_t(j) * size_t(l.width) + size_t(i)) * 4 + size_t(c)]);
}

// NEAREST (equation 8.10 with the wrap of table 8.20).
LD glNearest(const TextureLevel& l, LD s, LD t, WrapMode ws, WrapMode wt, int c) {
  const long long i = glWrap((long long)std::floor(s * l.width), l.width, ws);
  const long long j = glWrap((long long)std::floor(t * l.height), l.height, wt);
  return texelOf(l, i, j, c);
}

// LINEAR (equations 8.11-8.12).
LD glLinear(const TextureLevel& l, LD s, LD t, WrapMode ws, WrapMode wt, int c) {
  const LD x = s * l.width - 0.5L, y = t * l.height - 0.5L;
  const long long fx = (long long)std::floor(x), fy = (long long)std::floor(y);
  const LD a = x - fx, b = y - fy;
  const long long i0 = glWrap(fx, l.width, ws), i1 = glWrap(fx + 1, l.width, ws);
  const long long j0 = glWrap(fy, l.height, wt), j1 = glWrap(fy + 1, l.height, wt);
  return (1 - a) * (1 - b) * texelOf(l, i0, j0, c) + a * (1 - b) * texelOf(l, i1, j0, c) +
         (1 - a) * b * texelOf(l, i0, j1, c) + a * b * texelOf(l, i1, j1, c);
}

// Equation 8.7 (rho as the larger derivative length) and lambda = log2 rho.
LD glLod(int width, int height, LD dudx, LD dvdx, LD dudy, LD dvdy) {
  const LD rx = std::sqrt(std::pow(dudx * width, 2) + std::pow(dvdx * height, 2));
  const LD ry = std::sqrt(std::pow(dudy * width, 2) + std::pow(dvdy * height, 2));
  return std::log2(std::max(rx, ry));
}

// The filters of TextureFilter: Nearest = NEAREST/NEAREST, Bilinear = LINEAR/LINEAR, Trilinear =
// mag LINEAR, min LINEAR_MIPMAP_LINEAR (section 8.14.3 with level_base 0, q = levels - 1).
LD glSample(const Chain& t, TextureFilter f, LD s, LD tc, LD lambda, WrapMode ws, WrapMode wt, int c) {
  const TextureLevel& base = t.levels[0];
  if (f == TextureFilter::Nearest) return glNearest(base, s, tc, ws, wt, c);
  if (f == TextureFilter::Bilinear || lambda <= 0) return glLinear(base, s, tc, ws, wt, c);
  const int q = int(t.levels.size()) - 1;
  if (lambda >= q) return glLinear(t.levels[size_t(q)], s, tc, ws, wt, c);
  const int d1 = int(std::floor(lambda)), d2 = d1 + 1;
  const LD frac = lambda - std::floor(lambda);
  return (1 - frac) * glLinear(t.levels[size_t(d1)], s, tc, ws, wt, c) +
         frac * glLinear(t.levels[size_t(d2)], s, tc, ws, wt, c);
}

// Distance (in texels of the finest level the sample reads) from (s, t) to a texel border,
// where NEAREST may round either way.
LD borderDistance(int width, int height, LD s, LD t) {
  const LD x = s * width, y = t * height;
  return std::min(std::abs(x - std::round(x)), std::abs(y - std::round(y)));
}

constexpr WrapMode MODES[3] = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat};
constexpr TextureFilter FILTERS[3] = {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear};

// --- Tests ------------------------------------------------------------------------------------

// Every filter and every pair of wraps on non-power-of-two chains (5x3 -> 2x1 -> 1x1, 7x12 ->
// ... -> 1x1, a 1-texel-wide strip) at random coordinates in [-3, 3] and lods in [-1, 4.5].
TEST(TextureSampler, MatchesGlReferenceForEveryFilterAndWrap) {
  struct Size {
    int w, h, levels;
  };
  const Size sizes[] = {{5, 3, 3}, {7, 12, 4}, {1, 6, 3}};
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coord(-3.0f, 3.0f), lodDist(-1.0f, 4.5f);
  int compared = 0;
  for (const Size& size : sizes) {
    const Chain t(size.w, size.h, size.levels, unsigned(size.w * 100 + size.h));
    for (WrapMode ws : MODES)
      for (WrapMode wt : MODES)
        for (TextureFilter f : FILTERS) {
          TextureView v = t.view;
          v.wrapS = ws;
          v.wrapT = wt;
          for (int n = 0; n < 600; ++n) {
            const float u = coord(rng), vv = coord(rng), lod = lodDist(rng);
            if (f == TextureFilter::Nearest && borderDistance(size.w, size.h, u, vv) < 1e-3L) continue;
            const Vec4f got = sampleTexture(v, f, u, vv, lod);
            for (int c = 0; c < 4; ++c) {
              const LD want = glSample(t, f, u, vv, lod, ws, wt, c);
              ASSERT_NEAR(double(got[c]), double(want), 2e-5)
                  << size.w << "x" << size.h << " wrap " << int(ws) << "," << int(wt) << " filter " << int(f)
                  << " at (" << u << ", " << vv << ") lod " << lod << " channel " << c;
            }
            ++compared;
          }
        }
  }
  EXPECT_GT(compared, 3 * 27 * 550);
}

TEST(TextureSampler, LodMatchesGlReference) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(-0.2f, 0.2f);
  for (int n = 0; n < 2000; ++n) {
    TextureView v;
    v.width = 1 + n % 300;
    v.height = 1 + (n * 7) % 200;
    const float a = d(rng), b = d(rng), c = d(rng), e = d(rng);
    const LD want = glLod(v.width, v.height, a, b, c, e);
    ASSERT_NEAR(textureLod(v, a, b, c, e), double(want), 1e-5) << n;
  }
}

// Analytic: a 256 x 128 texture whose u moves 1/64 per pixel in x is minified 4:1, lod 2; the
// larger derivative wins; a (3, 4) texel step has length 5; no change at all is -inf.
TEST(TextureSampler, LodOfKnownDerivatives) {
  TextureView v;
  v.width = 256;
  v.height = 128;
  EXPECT_FLOAT_EQ(textureLod(v, 1.0f / 64, 0.0f, 0.0f, 0.0f), 2.0f);
  EXPECT_FLOAT_EQ(textureLod(v, 1.0f / 64, 0.0f, 0.0f, 1.0f / 16), 3.0f);  // 128 / 16 = 8 texels
  EXPECT_FLOAT_EQ(textureLod(v, 3.0f / 256, 4.0f / 128, 0.0f, 0.0f), float(std::log2(5.0)));
  EXPECT_FLOAT_EQ(textureLod(v, 1.0f / 512, 0.0f, 0.0f, 1.0f / 256), -1.0f);  // magnified 2:1
  EXPECT_EQ(textureLod(v, 0.0f, 0.0f, 0.0f, 0.0f), -std::numeric_limits<float>::infinity());
}

// Mirrored repeat folds at 1 and 0 with period 2: 1.25 reads like 0.75, -0.25 like 0.25, 2.25
// like 0.25 (exactly: all these coordinates are exact in float); repeat has period 1.
TEST(TextureSampler, MirroredRepeatFoldsAndRepeatRepeats) {
  const Chain t(5, 3, 1, 3);
  for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
    TextureView v = t.view;
    v.wrapS = v.wrapT = WrapMode::MirroredRepeat;
    for (float y : {0.1f, 0.5f, 0.8f}) {
      const Vec4f at075 = sampleTexture(v, f, 0.75f, y, 0.0f), at025 = sampleTexture(v, f, 0.25f, y, 0.0f);
      EXPECT_EQ(sampleTexture(v, f, 1.25f, y, 0.0f), at075);
      EXPECT_EQ(sampleTexture(v, f, -1.25f, y, 0.0f), at075);
      EXPECT_EQ(sampleTexture(v, f, -0.25f, y, 0.0f), at025);
      EXPECT_EQ(sampleTexture(v, f, 2.25f, y, 0.0f), at025);
      EXPECT_EQ(sampleTexture(v, f, y, 1.25f, 0.0f), sampleTexture(v, f, y, 0.75f, 0.0f));
      // Repeat instead: 1.25 reads like 0.25, not 0.75.
      TextureView r = t.view;
      EXPECT_EQ(sampleTexture(r, f, 1.25f, y, 0.0f), sampleTexture(r, f, 0.25f, y, 0.0f));
      EXPECT_EQ(sampleTexture(r, f, -0.75f, y, 0.0f), sampleTexture(r, f, 0.25f, y, 0.0f));
      EXPECT_NE(sampleTexture(r, f, 1.25f, y, 0.0f), at075);
    }
  }
}

// Clamp to edge: anything left of the first texel centre is the first column, exactly.
TEST(TextureSampler, ClampToEdgeHoldsTheEdgeTexels) {
  const Chain t(5, 3, 1, 4);
  TextureView v = t.view;
  v.wrapS = v.wrapT = WrapMode::ClampToEdge;
  for (float u : {-7.0f, -0.3f, 0.0f, 0.05f})
    for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
      const Vec4f got = sampleTexture(v, f, u, -2.0f, 0.0f);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(got[c], t.texels[0][size_t(c)]) << u;
    }
  const Vec4f corner = sampleTexture(v, TextureFilter::Bilinear, 9.0f, 1.0f, 0.0f);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(corner[c], t.texels[0][(2 * 5 + 4) * 4 + size_t(c)]);
}

// Texel centres are at (i + 0.5) / w: bilinear there returns the texel itself.
TEST(TextureSampler, BilinearAtTexelCentresIsTheTexel) {
  const Chain t(5, 3, 1, 5);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) {
      const Vec4f got = sampleBilinear(t.view, (i + 0.5f) / 5.0f, (j + 0.5f) / 3.0f);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], t.texels[0][size_t((j * 5 + i) * 4 + c)], 1e-6f);
    }
}

// Trilinear at lod 0.5 is the mean of the bilinear samples of levels 0 and 1; at lod 1 exactly
// level 1; past the last level the last level; at lod <= 0 (and NaN) level 0.
TEST(TextureSampler, TrilinearBlendsTheTwoLevelsAroundTheLod) {
  const Chain t(8, 8, 4, 6);
  auto levelView = [&](int k) {
    TextureView v;
    v.texels = t.levels[size_t(k)].texels;
    v.width = t.levels[size_t(k)].width;
    v.height = t.levels[size_t(k)].height;
    return v;
  };
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> coord(-1.0f, 2.0f);
  for (int n = 0; n < 200; ++n) {
    const float u = coord(rng), v = coord(rng);
    const Vec4f l0 = sampleBilinear(levelView(0), u, v), l1 = sampleBilinear(levelView(1), u, v);
    const Vec4f l3 = sampleBilinear(levelView(3), u, v);
    const Vec4f half = sampleTexture(t.view, TextureFilter::Trilinear, u, v, 0.5f);
    const Vec4f one = sampleTexture(t.view, TextureFilter::Trilinear, u, v, 1.0f);
    const Vec4f far = sampleTexture(t.view, TextureFilter::Trilinear, u, v, 9.0f);
    const Vec4f mag = sampleTexture(t.view, TextureFilter::Trilinear, u, v, -2.0f);
    const Vec4f nan = sampleTexture(t.view, TextureFilter::Trilinear, u, v, std::nanf(""));
    const Vec4f bil = sampleTexture(t.view, TextureFilter::Bilinear, u, v, 3.0f);  // ignores lod
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(half[c], 0.5f * (l0[c] + l1[c]), 1e-6f);
      EXPECT_NEAR(one[c], l1[c], 1e-6f);
      EXPECT_NEAR(far[c], l3[c], 1e-6f);
      EXPECT_EQ(mag[c], l0[c]);
      EXPECT_EQ(nan[c], l0[c]);
      EXPECT_EQ(bil[c], l0[c]);
    }
  }
}

// Without a chain (levels unset, as old callers build views) trilinear is bilinear in level 0.
TEST(TextureSampler, TrilinearWithoutLevelsIsBilinear) {
  const Chain t(5, 3, 1, 9);
  TextureView v = t.view;
  v.levels = nullptr;
  v.levelCount = 0;
  for (float lod : {-1.0f, 0.7f, 5.0f})
    EXPECT_EQ(sampleTexture(v, TextureFilter::Trilinear, 0.3f, 0.7f, lod), sampleBilinear(v, 0.3f, 0.7f));
}

// Legacy views: wrap left at Repeat with repeatS / repeatT false clamps, exactly as an explicit
// ClampToEdge; an explicit MirroredRepeat ignores the flag.
TEST(TextureSampler, LegacyRepeatFlagsStillClamp) {
  const Chain t(5, 3, 1, 10);
  TextureView legacy = t.view, clamp = t.view, mirrored = t.view, mirroredFlag = t.view;
  legacy.repeatS = false;
  clamp.wrapS = WrapMode::ClampToEdge;
  mirrored.wrapS = mirroredFlag.wrapS = WrapMode::MirroredRepeat;
  mirroredFlag.repeatS = false;
  for (float u : {-1.3f, 0.2f, 1.6f, 2.9f}) {
    EXPECT_EQ(sampleBilinear(legacy, u, 1.4f), sampleBilinear(clamp, u, 1.4f)) << u;
    EXPECT_EQ(sampleBilinear(mirroredFlag, u, 1.4f), sampleBilinear(mirrored, u, 1.4f)) << u;
  }
  EXPECT_NE(sampleBilinear(legacy, 1.6f, 0.5f), sampleBilinear(t.view, 1.6f, 0.5f));  // not repeat
}

// NaN coordinates sample as 0 (every wrap); infinities and huge values are whole numbers, read
// as 0 by repeat and mirrored repeat and as the nearer edge by clamp; nothing reads out of bounds.
TEST(TextureSampler, NonFiniteCoordinatesSampleAtZero) {
  const Chain t(5, 3, 3, 11);
  const float bad[] = {std::nanf(""), std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                       3e38f, -3e38f};
  for (WrapMode w : MODES)
    for (TextureFilter f : FILTERS) {
      TextureView v = t.view;
      v.wrapS = v.wrapT = w;
      for (float b : bad) {
        const Vec4f got = sampleTexture(v, f, b, b, 0.0f);
        const Vec4f zero = sampleTexture(v, f, 0.0f, 0.0f, 0.0f);
        if (w == WrapMode::ClampToEdge && b > 0.0f) {
          EXPECT_EQ(got, sampleTexture(v, f, 1.0f, 1.0f, 0.0f));
          continue;
        }
        EXPECT_EQ(got, zero) << int(w) << " " << int(f) << " " << b;
      }
    }
}

}  // namespace
}  // namespace cavern::raster
