// Eight-lane float and int vectors for the per-pixel loops, portable through GCC vector extensions.
//
// One code path per build: with -mavx2 (CAVERN_SIMD=AVX2) the compiler maps an 8-lane vector to
// one ymm register, else to two xmm registers (SSE2). Every operation is an elementwise IEEE
// operation (no fused multiply-add: -ffp-contract=off; exact sqrt and division; no approximate
// reciprocals), so both builds give bit-identical images.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace cavern::raster::simd {

inline constexpr int LANES = 8;

typedef float vf8 __attribute__((vector_size(32)));
typedef int32_t vi8 __attribute__((vector_size(32)));
typedef uint32_t vu8 __attribute__((vector_size(32)));

inline vf8 splat(float a) noexcept { return vf8{a, a, a, a, a, a, a, a}; }
inline vi8 splati(int32_t a) noexcept { return vi8{a, a, a, a, a, a, a, a}; }
inline vf8 laneIndex() noexcept { return vf8{0, 1, 2, 3, 4, 5, 6, 7}; }
inline vi8 laneIndexi() noexcept { return vi8{0, 1, 2, 3, 4, 5, 6, 7}; }

// Four 64-bit lanes (the edge values of a triangle's three edges, plus one idle lane).
typedef int64_t vl4 __attribute__((vector_size(32)));

// Whether any lane of a 64-bit mask (all-ones or zero per lane) is set.
inline bool any(vl4 mask) noexcept {
#if defined(__AVX__)
  return !__builtin_ia32_ptestz256((__attribute__((vector_size(32))) long long)mask,
                                   (__attribute__((vector_size(32))) long long)mask);
#else
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
#endif
}

inline vf8 load(const float* p) noexcept {
  vf8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline vu8 loadu(const uint32_t* p) noexcept {
  vu8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, vf8 v) noexcept { std::memcpy(p, &v, sizeof v); }
inline void storeu(uint32_t* p, vu8 v) noexcept { std::memcpy(p, &v, sizeof v); }

// Lanes 0-3 from lo[0..3] and 4-7 from hi[0..3], and back: one insert / extract (assembling the
// vector in memory from two 16-byte stores and reading it back whole would stall on store
// forwarding).
inline vf8 joinHalves(const float* lo, const float* hi) noexcept {
#if defined(__AVX__)
  return (vf8)_mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
#else
  vf8 v;
  std::memcpy(&v, lo, 16);
  std::memcpy(reinterpret_cast<char*>(&v) + 16, hi, 16);
  return v;
#endif
}
inline vu8 joinHalves(const uint32_t* lo, const uint32_t* hi) noexcept {
#if defined(__AVX__)
  return (vu8)_mm256_insertf128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lo))),
                                      _mm_loadu_si128(reinterpret_cast<const __m128i*>(hi)), 1);
#else
  vu8 v;
  std::memcpy(&v, lo, 16);
  std::memcpy(reinterpret_cast<char*>(&v) + 16, hi, 16);
  return v;
#endif
}
// Stores lanes 0-3 at lo and, when hi is not null, lanes 4-7 at hi.
inline void splitHalves(vf8 v, float* lo, float* hi) noexcept {
#if defined(__AVX__)
  _mm_storeu_ps(lo, _mm256_castps256_ps128((__m256)v));
  if (hi) _mm_storeu_ps(hi, _mm256_extractf128_ps((__m256)v, 1));
#else
  std::memcpy(lo, &v, 16);
  if (hi) std::memcpy(hi, reinterpret_cast<const char*>(&v) + 16, 16);
#endif
}
inline void splitHalves(vu8 v, uint32_t* lo, uint32_t* hi) noexcept {
#if defined(__AVX__)
  _mm_storeu_si128(reinterpret_cast<__m128i*>(lo), _mm256_castsi256_si128((__m256i)v));
  if (hi) _mm_storeu_si128(reinterpret_cast<__m128i*>(hi), _mm256_extractf128_si256((__m256i)v, 1));
#else
  std::memcpy(lo, &v, 16);
  if (hi) std::memcpy(hi, reinterpret_cast<const char*>(&v) + 16, 16);
#endif
}

// Masks are all-ones (-1) or zero per lane.
inline vf8 select(vi8 mask, vf8 a, vf8 b) noexcept { return mask ? a : b; }
inline vu8 selectu(vi8 mask, vu8 a, vu8 b) noexcept { return mask ? a : b; }
inline vf8 vmin(vf8 a, vf8 b) noexcept { return a < b ? a : b; }
inline vf8 vmax(vf8 a, vf8 b) noexcept { return a > b ? a : b; }

// Bit i set when lane i of the mask is set (masks are all-ones or zero: the sign bit decides).
inline uint32_t bits(vi8 mask) noexcept {
#if defined(__AVX__)
  return uint32_t(__builtin_ia32_movmskps256((vf8)mask));
#elif defined(__SSE__)
  typedef float vf4 __attribute__((vector_size(16)));
  const vf4 lo = {((vf8)mask)[0], ((vf8)mask)[1], ((vf8)mask)[2], ((vf8)mask)[3]};
  const vf4 hi = {((vf8)mask)[4], ((vf8)mask)[5], ((vf8)mask)[6], ((vf8)mask)[7]};
  return uint32_t(__builtin_ia32_movmskps(lo)) | uint32_t(__builtin_ia32_movmskps(hi)) << 4;
#else
  uint32_t m = 0;
  for (int i = 0; i < LANES; ++i) m |= uint32_t(mask[i] != 0) << i;
  return m;
#endif
}
// Lane i set when bit i is set.
inline vi8 maskFromBits(uint32_t b) noexcept {
  const vi8 bit = vi8{1, 2, 4, 8, 16, 32, 64, 128};
  return (splati(int32_t(b)) & bit) != 0;
}

// Stores the lanes of v whose bit is set in `mask` (8 bits) contiguously at out, in lane order;
// returns how many. Writes all eight slots of out (those past the count are unspecified).
inline int compressStore(uint32_t* out, vu8 v, uint32_t mask) noexcept {
#if defined(__AVX2__)
  // Per mask, the source lane of each output slot, four bits each.
  struct Table {
    uint32_t perm[256];
    constexpr Table() : perm() {
      for (uint32_t m = 0; m < 256; ++m) {
        uint32_t p = 0;
        int k = 0;
        for (uint32_t j = 0; j < 8; ++j)
          if (m >> j & 1u) p |= j << (4 * k++);
        perm[m] = p;
      }
    }
  };
  static constexpr Table TABLE;
  const vu8 shift = {0, 4, 8, 12, 16, 20, 24, 28};
  const vu8 perm = ((vu8{0, 0, 0, 0, 0, 0, 0, 0} + TABLE.perm[mask]) >> shift) & 7u;
  const vu8 packed = (vu8)__builtin_ia32_permvarsi256((vi8)v, (vi8)perm);
  std::memcpy(out, &packed, sizeof packed);
  return __builtin_popcount(mask);
#else
  int k = 0;
  for (int j = 0; j < LANES; ++j)
    if (mask >> j & 1u) out[k++] = v[j];
  return k;
#endif
}

inline vf8 sqrt(vf8 a) noexcept {
#if defined(__AVX__)
  return __builtin_ia32_sqrtps256(a);
#else
  vf8 r;
  for (int i = 0; i < LANES; ++i) r[i] = std::sqrt(a[i]);
  return r;
#endif
}

// floor for |a| < 2^23 (the callers' range); larger values are returned unchanged.
inline vf8 floor(vf8 a) noexcept {
  const vf8 big = splat(8388608.0f);
  const vi8 small = (a < big) & (a > -big);
  const vf8 t = __builtin_convertvector(__builtin_convertvector(a, vi8), vf8);
  const vf8 f = t - select(t > a, splat(1.0f), splat(0.0f));
  return select(small, f, a);
}

// 2^a for a in [-126, 127]: 2^round(a) times a degree-5 least-squares polynomial of 2^f on
// f in [-0.5, 0.5] (max relative error 7.8e-8, measured on 20001 points); below -126 returns 0,
// above 127 +inf.
inline vf8 exp2(vf8 a) noexcept {
  const vf8 x = vmin(vmax(a, splat(-126.0f)), splat(127.0f));
  const vf8 i = floor(x + splat(0.5f));
  const vf8 f = x - i;  // [-0.5, 0.5]
  vf8 p = splat(0.00134004322f);
  p = p * f + splat(0.0096760371f);
  p = p * f + splat(0.0555032721f);
  p = p * f + splat(0.240221074f);
  p = p * f + splat(0.693147207f);
  p = p * f + splat(1.00000008f);
  const vi8 e = (__builtin_convertvector(i, vi8) + 127) << 23;
  vf8 scale;
  std::memcpy(&scale, &e, sizeof scale);
  const vf8 r = p * scale;
  return select(a < splat(-126.0f), splat(0.0f), select(a > splat(127.0f), splat(INFINITY), r));
}

// log2(a) for normal a > 0: exponent plus a degree-7 least-squares polynomial of log2(1 + t) on
// the mantissa t in [0, 1) (max absolute error 3.2e-7, measured on 20001 points; no division).
// a <= 0 gives -inf (the callers clamp first).
inline vf8 log2(vf8 a) noexcept {
  vi8 bitsA;
  std::memcpy(&bitsA, &a, sizeof bitsA);
  const vi8 exponent = ((bitsA >> 23) & 0xFF) - 127;
  const vi8 mantissaBits = (bitsA & 0x007FFFFF) | (127 << 23);
  vf8 m;  // [1, 2)
  std::memcpy(&m, &mantissaBits, sizeof m);
  const vf8 t = m - splat(1.0f);
  vf8 p = splat(0.014778318f);
  p = p * t + splat(-0.0768473042f);
  p = p * t + splat(0.190418857f);
  p = p * t + splat(-0.323114572f);
  p = p * t + splat(0.472499041f);
  p = p * t + splat(-0.72038653f);
  p = p * t + splat(1.44265211f);
  p = p * t + splat(3.19753514e-07f);
  const vf8 r = p + __builtin_convertvector(exponent, vf8);
  return select(a > splat(0.0f), r, splat(-INFINITY));
}

// x^y for x in [0, 1], y > 0 (the specular term): 0 where x <= 0.
inline vf8 powUnit(vf8 x, float y) noexcept {
  const vi8 positive = x > splat(0.0f);
  const vf8 r = exp2(splat(y) * log2(select(positive, x, splat(1.0f))));
  return select(positive, r, splat(0.0f));
}

}  // namespace cavern::raster::simd
