// Nearest, bilinear and trilinear sampling with GL wrap modes; float only, no allocation.
#include "TextureSampler.h"

#include <cmath>
#include <cstring>

namespace cavern::raster {

bool isUsable(const TextureView& texture) noexcept {
  return texture.texels != nullptr && texture.width > 0 && texture.height > 0;
}

namespace {

// One RGBA texel in a 4-lane GCC/Clang vector (SSE2 on x86-64, NEON on ARM): elementwise IEEE
// operations, no fused multiply-add (-ffp-contract=off), so results equal the scalar formula.
typedef float F4 __attribute__((vector_size(16)));

inline F4 load4(const float* p) noexcept {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline Vec4f toVec4(F4 v) noexcept { return Vec4f(v[0], v[1], v[2], v[3]); }

// One level as the sampler reads it.
struct Level {
  const float* texels;
  int width;
  int height;
};

// The wrap a view's axis uses (see the header: legacy repeat flags).
inline WrapMode wrapOf(WrapMode mode, bool legacyRepeat) noexcept {
  return mode == WrapMode::Repeat && !legacyRepeat ? WrapMode::ClampToEdge : mode;
}

// s - floor(s) in [0, 1] (1 only by rounding, for tiny negative s); 0 for non-finite s. Every
// float of magnitude >= 2^23 is an integer, so only smaller ones need the integer split, which is
// exact (no floor call: this is per pixel and x86-64 without SSE4.1 has no floor instruction).
inline float fraction(float s) noexcept {
  if (!(std::fabs(s) < 8388608.0f)) return 0.0f;
  const float f = s - float(int(s));
  return f < 0.0f ? f + 1.0f : f;
}

// The coordinate after wrapping, in [0, 1]: repeat takes the fraction, mirrored repeat folds
// s mod 2 back at 1 (the bilinear kernel is symmetric, so folding the coordinate and clamping
// gives exactly GL's mirrored texel indices), clamp clamps. NaN gives 0.
inline float wrapped(float s, WrapMode mode) noexcept {
  switch (mode) {
    case WrapMode::Repeat:
      return fraction(s);
    case WrapMode::MirroredRepeat: {
      const float m = 2.0f * fraction(0.5f * s);  // s mod 2, exact
      return m > 1.0f ? 2.0f - m : m;
    }
    case WrapMode::ClampToEdge:
      break;
  }
  return s > 0.0f ? (s < 1.0f ? s : 1.0f) : 0.0f;  // NaN -> 0
}

// floor(x) for x in [-1, 2^31): truncation, corrected below zero.
inline int floorInt(float x) noexcept {
  const int i = int(x);
  return x < float(i) ? i - 1 : i;
}

// The two texels either side of wrapped coordinate s in [0, 1] and the weight of the second:
// position x = s * size - 0.5 in texel-centre units, texels floor(x) and floor(x) + 1 wrapped by
// index (repeat: modulo; clamp and mirrored, whose s is folded into [0, 1]: clamped).
inline void linearTaps(float s, int size, WrapMode mode, int& i0, int& i1, float& w1) noexcept {
  const float x = s * float(size) - 0.5f;  // [-0.5, size - 0.5]
  const int a = floorInt(x);               // [-1, size - 1]
  w1 = x - float(a);
  if (mode == WrapMode::Repeat) {
    i0 = a < 0 ? a + size : a;
    i1 = a + 1 >= size ? a + 1 - size : a + 1;
  } else {
    i0 = a < 0 ? 0 : a;
    i1 = a + 1 >= size ? size - 1 : a + 1;
  }
}

// The texel containing s along one axis: floor(u s) wrapped by index (GL's NEAREST). Mirrored
// repeat reads s mod 2 and folds the index (size..2 size-1 -> size-1..0), so texel borders fall
// exactly as GL's.
inline int nearestTap(float s, int size, WrapMode mode) noexcept {
  int i;
  switch (mode) {
    case WrapMode::Repeat:
      i = int(fraction(s) * float(size));
      return i >= size ? size - 1 : i;  // fraction 1 (by rounding): the last texel
    case WrapMode::MirroredRepeat:
      i = int(2.0f * fraction(0.5f * s) * float(size));  // [0, 2 size]
      if (i >= 2 * size) i = 2 * size - 1;
      return i >= size ? 2 * size - 1 - i : i;
    case WrapMode::ClampToEdge:
      break;
  }
  i = int(wrapped(s, WrapMode::ClampToEdge) * float(size));
  return i >= size ? size - 1 : i;
}

inline const float* texelAt(const Level& l, int i, int j) noexcept {
  return l.texels + (size_t(j) * size_t(l.width) + size_t(i)) * 4;
}

// Bilinear in one level at wrapped coordinates (s, t) in [0, 1] (wrapped() is the same for every
// level, so trilinear wraps once).
inline F4 bilinear(const Level& l, float s, float t, WrapMode ws, WrapMode wt) noexcept {
  int i0, i1, j0, j1;
  float fx, fy;
  linearTaps(s, l.width, ws, i0, i1, fx);
  linearTaps(t, l.height, wt, j0, j1, fy);
  const float* row0 = l.texels + size_t(j0) * size_t(l.width) * 4;
  const float* row1 = l.texels + size_t(j1) * size_t(l.width) * 4;
  const size_t x0 = size_t(i0) * 4, x1 = size_t(i1) * 4;
  const float gx = 1.0f - fx, gy = 1.0f - fy;
  return (load4(row0 + x0) * gx + load4(row0 + x1) * fx) * gy + (load4(row1 + x0) * gx + load4(row1 + x1) * fx) * fy;
}

inline Vec4f nearest(const Level& l, float u, float v, WrapMode ws, WrapMode wt) noexcept {
  const float* p = texelAt(l, nearestTap(u, l.width, ws), nearestTap(v, l.height, wt));
  return Vec4f(p[0], p[1], p[2], p[3]);
}

inline Level level0(const TextureView& t) noexcept { return Level{t.texels, t.width, t.height}; }

// Level k >= 1 of the chain, or level 0 where that level is unusable (never for TextureViews).
inline Level levelAt(const TextureView& t, int k) noexcept {
  const TextureLevel& l = t.levels[k];
  if (l.texels == nullptr || l.width < 1 || l.height < 1) return level0(t);
  return Level{l.texels, l.width, l.height};
}

}  // namespace

Vec4f sampleBilinear(const TextureView& t, float u, float v) noexcept {
  const WrapMode ws = wrapOf(t.wrapS, t.repeatS), wt = wrapOf(t.wrapT, t.repeatT);
  return toVec4(bilinear(level0(t), wrapped(u, ws), wrapped(v, wt), ws, wt));
}

float textureLod(const TextureView& t, float dudx, float dvdx, float dudy, float dvdy) noexcept {
  const float ax = dudx * float(t.width), ay = dvdx * float(t.height);
  const float bx = dudy * float(t.width), by = dvdy * float(t.height);
  const float rho2 = std::fmax(ax * ax + ay * ay, bx * bx + by * by);
  return 0.5f * std::log2(rho2);  // log2(sqrt(rho2)); rho2 = 0 gives -inf (magnified)
}

Vec4f sampleTexture(const TextureView& t, TextureFilter filter, float u, float v, float lod) noexcept {
  const WrapMode ws = wrapOf(t.wrapS, t.repeatS), wt = wrapOf(t.wrapT, t.repeatT);
  if (filter == TextureFilter::Nearest) return nearest(level0(t), u, v, ws, wt);
  const float s = wrapped(u, ws), tc = wrapped(v, wt);
  if (filter == TextureFilter::Trilinear) {
    const int last = t.levels != nullptr && t.levelCount > 1 ? t.levelCount - 1 : 0;
    if (lod > 0.0f && last > 0) {  // else magnified, NaN or no chain: level 0
      if (lod >= float(last)) return toVec4(bilinear(levelAt(t, last), s, tc, ws, wt));
      const int d1 = int(lod);  // floor: lod in (0, last)
      const float f = lod - float(d1);
      const F4 a = bilinear(d1 == 0 ? level0(t) : levelAt(t, d1), s, tc, ws, wt);
      if (f == 0.0f) return toVec4(a);
      const F4 b = bilinear(levelAt(t, d1 + 1), s, tc, ws, wt);
      return toVec4(a * (1.0f - f) + b * f);
    }
  }
  return toVec4(bilinear(level0(t), s, tc, ws, wt));
}

}  // namespace cavern::raster
