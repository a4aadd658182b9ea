// Linear-light to sRGB 8-bit encoding for eight pixels at once (the per-pixel loop's variant).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "Simd.h"

namespace cavern::raster {

namespace srgb_detail {

// The encoder's tables are indexed by a float's exponent and top MANTISSA_BITS mantissa bits,
// for floats in [2^-13, 1) (Srgb.cpp says why that suffices).
inline constexpr int MANTISSA_BITS = 7;
inline constexpr int IN_BUCKET_BITS = 23 - MANTISSA_BITS;
inline constexpr uint32_t LOWEST_BITS = 114u << 23;  // 2^-13
inline constexpr uint32_t ONE_BITS = 127u << 23;     // 1.0f
inline constexpr size_t GUESS_COUNT = (ONE_BITS - LOWEST_BITS) >> IN_BUCKET_BITS;

// Per bucket: the code at its lower end (low 8 bits) and where in the bucket the next
// threshold lies (bits 8..24), Srgb.cpp.
extern const std::array<int32_t, GUESS_COUNT> ENCODE;

inline simd::vi8 encode8(simd::vf8 x) noexcept {
  using simd::splat;
  using simd::splati;
  using simd::vi8;
  vi8 bitsX;
  std::memcpy(&bitsX, &x, sizeof bitsX);
  const vi8 inRange = (x >= splat(std::bit_cast<float>(LOWEST_BITS))) & (x < splat(1.0f));
  // Unsigned: lanes out of range (negative floats among them) would overflow; they are replaced.
  const vi8 raw = (vi8)(((simd::vu8)bitsX - LOWEST_BITS) >> IN_BUCKET_BITS);
  const vi8 index = inRange ? raw : splati(0);
  vi8 entry;
#if defined(__AVX2__)
  entry = (vi8)_mm256_i32gather_epi32(ENCODE.data(), (__m256i)index, 4);
#else
  for (int j = 0; j < simd::LANES; ++j) entry[j] = ENCODE[size_t(index[j])];
#endif
  const vi8 inBucket = bitsX & ((1 << IN_BUCKET_BITS) - 1);
  const vi8 code = (entry & 255) + ((inBucket >= (entry >> 8)) & 1);
  return inRange ? code : ((x >= splat(1.0f)) & 255);
}

}  // namespace srgb_detail

// packSrgba8 (Srgb.h) for eight pixels (r, g, b, a vectors): bit-identical to the scalar
// function (one gather per channel with AVX2, a table walk otherwise). Inline: it runs once per
// eight shaded pixels, whose colour vectors stay in registers.
inline simd::vu8 packSrgba8x8(const simd::vf8 rgba[4]) noexcept {
  using simd::splat;
  const simd::vf8 a = simd::vmin(simd::vmax(rgba[3], splat(0.0f)), splat(1.0f));
  // NaN alpha: vmax(NaN, 0) keeps 0 (the comparison fails), like the scalar clamp.
  const simd::vi8 alpha = __builtin_convertvector(a * splat(255.0f) + splat(0.5f), simd::vi8);
  return (simd::vu8)(srgb_detail::encode8(rgba[0]) | (srgb_detail::encode8(rgba[1]) << 8) |
                     (srgb_detail::encode8(rgba[2]) << 16) | (alpha << 24));
}

}  // namespace cavern::raster
