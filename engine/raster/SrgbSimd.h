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

// Per bucket: one more than the code at its lower end (low CODE_BITS bits) and where in the
// bucket the next threshold lies (the bits above), Srgb.cpp.
inline constexpr int CODE_BITS = 9;
extern const std::array<int32_t, GUESS_COUNT> ENCODE;

// Out-of-range inputs are clamped into the table's range first, where they encode as the
// scalar function does: below 2^-13 (negative, NaN: vmax keeps the bound) to 2^-13, code 0;
// 1 and above to the float below 1, code 255. No range masks or selects after the lookup.
inline simd::vi8 encode8(simd::vf8 x) noexcept {
  using simd::splat;
  using simd::vi8;
  const simd::vf8 clamped = simd::vmin(simd::vmax(x, splat(std::bit_cast<float>(LOWEST_BITS))),
                                       splat(std::bit_cast<float>(ONE_BITS - 1)));
  vi8 bitsX;
  std::memcpy(&bitsX, &clamped, sizeof bitsX);
  const vi8 index = (bitsX - int32_t(LOWEST_BITS)) >> IN_BUCKET_BITS;  // >= 0: no sign bits shifted in
  vi8 entry;
#if defined(__AVX2__)
  entry = (vi8)_mm256_i32gather_epi32(ENCODE.data(), (__m256i)index, 4);
#else
  for (int j = 0; j < simd::LANES; ++j) entry[j] = ENCODE[size_t(index[j])];
#endif
  const vi8 inBucket = bitsX & ((1 << IN_BUCKET_BITS) - 1);
  // (code + 1) - 1 while the next threshold is above x (the comparison is -1 or 0).
  return (entry & ((1 << CODE_BITS) - 1)) + ((entry >> CODE_BITS) > inBucket);
}

}  // namespace srgb_detail

// packSrgba8x8 (below) for eight pixels of one alpha, given as its packed bits: packSrgba8's
// (Srgb.h, bit-identical to packSrgba8x8) top byte.
inline simd::vu8 packSrgb8x8(const simd::vf8 rgb[3], uint32_t alphaBits) noexcept {
  return (simd::vu8)(srgb_detail::encode8(rgb[0]) | (srgb_detail::encode8(rgb[1]) << 8) |
                     (srgb_detail::encode8(rgb[2]) << 16)) | alphaBits;
}

// packSrgba8 (Srgb.h) for eight pixels (r, g, b, a vectors): bit-identical to the scalar
// function (one gather per channel with AVX2, a table walk otherwise). Inline: it runs once per
// eight shaded pixels, whose colour vectors stay in registers.
inline simd::vu8 packSrgba8x8(const simd::vf8 rgba[4]) noexcept {
  using simd::splat;
  const simd::vf8 a = simd::vmin(simd::vmax(rgba[3], splat(0.0f)), splat(1.0f));
  // NaN alpha: vmax(NaN, 0) keeps 0 (the comparison fails), like the scalar clamp.
  const simd::vi8 alpha = __builtin_convertvector(a * splat(255.0f) + splat(0.5f), simd::vi8);
  return packSrgb8x8(rgba, 0u) | (simd::vu8)(alpha << 24);
}

}  // namespace cavern::raster
