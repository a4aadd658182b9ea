// Linear-light to sRGB 8-bit encoding: the exact sRGB curve, rounded to the nearest code.
#include "Srgb.h"
#include "SrgbSimd.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>

namespace cavern::raster {

namespace {

// thresholds[k] = the linear value whose sRGB encoding is (k + 0.5) / 255, k = 0..254: the code
// of c is the number of thresholds <= c. A 256th entry of +inf ends the table.
std::array<float, 256> makeThresholds() {
  std::array<float, 256> t{};
  for (int k = 0; k < 255; ++k) {
    const double s = (k + 0.5) / 255.0;
    const double linear = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    t[size_t(k)] = float(linear);
  }
  t[255] = INFINITY;
  return t;
}

const std::array<float, 256> THRESHOLDS = makeThresholds();

// A first guess indexed by a float's exponent and top MANTISSA_BITS mantissa bits (SrgbSimd.h),
// for floats in [2^-13, 1) (below 2^-13 every code is 0: the first threshold is 1.5e-4).
// Within one bucket the code rises by at most one (steepest: 0.88 codes per bucket just below
// 1, 0.8 at the end of the linear segment), so one comparison with the next threshold
// completes it.
using srgb_detail::GUESS_COUNT;
using srgb_detail::LOWEST_BITS;
using srgb_detail::MANTISSA_BITS;

std::array<int32_t, GUESS_COUNT> makeGuesses() {
  std::array<int32_t, GUESS_COUNT> g{};
  for (size_t i = 0; i < GUESS_COUNT; ++i) {
    const float lower = std::bit_cast<float>(LOWEST_BITS + (uint32_t(i) << (23 - MANTISSA_BITS)));
    int code = 0;
    while (THRESHOLDS[size_t(code)] <= lower) ++code;
    g[i] = code;
  }
  return g;
}

const std::array<int32_t, GUESS_COUNT> GUESSES = makeGuesses();

// The eight-lane encoder's single table: per bucket, the guess plus one (low CODE_BITS bits: up
// to 256) and where in the bucket the next threshold lies, as the low 23 - MANTISSA_BITS bits of
// its float (the bits above; 1 << (23 - MANTISSA_BITS) when it lies beyond the bucket). For
// positive floats x >= t exactly when bits(x) >= bits(t), so comparing the low bits inside the
// bucket is the threshold test: one gather per channel instead of two.
using srgb_detail::IN_BUCKET_BITS;

std::array<int32_t, GUESS_COUNT> makeEncodeTable() {
  std::array<int32_t, GUESS_COUNT> e{};
  for (size_t i = 0; i < GUESS_COUNT; ++i) {
    const uint32_t lower = LOWEST_BITS + (uint32_t(i) << IN_BUCKET_BITS);
    const uint32_t next = std::bit_cast<uint32_t>(THRESHOLDS[size_t(GUESSES[i])]);  // > lower
    const uint32_t offset = next - lower < (1u << IN_BUCKET_BITS) ? next - lower : (1u << IN_BUCKET_BITS);
    e[i] = (GUESSES[i] + 1) | int32_t(offset << srgb_detail::CODE_BITS);
  }
  return e;
}

}  // namespace

const std::array<int32_t, GUESS_COUNT> srgb_detail::ENCODE = makeEncodeTable();

namespace {

std::array<float, 256> makeDecode() {
  std::array<float, 256> d{};
  for (int i = 0; i < 256; ++i) {
    const double c = i / 255.0;
    d[size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return d;
}

const std::array<float, 256> DECODE = makeDecode();

}  // namespace

float decodeSrgb8(uint8_t c) noexcept { return DECODE[c]; }

uint8_t encodeSrgb8(float linear) noexcept {
  if (!(linear >= std::bit_cast<float>(LOWEST_BITS))) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  const uint32_t bits = std::bit_cast<uint32_t>(linear);
  const int guess = GUESSES[(bits - LOWEST_BITS) >> (23 - MANTISSA_BITS)];
  return uint8_t(guess + (linear >= THRESHOLDS[size_t(guess)] ? 1 : 0));
}

uint32_t packSrgba8(const Vec4f& c) noexcept {
  float a = c.a;
  a = a > 0.0f ? (a < 1.0f ? a : 1.0f) : 0.0f;  // NaN -> 0
  const uint32_t alpha = uint32_t(a * 255.0f + 0.5f);
  return uint32_t(encodeSrgb8(c.r)) | uint32_t(encodeSrgb8(c.g)) << 8 |
         uint32_t(encodeSrgb8(c.b)) << 16 | alpha << 24;
}

void packSrgba8x8Arrays(const float rgba[4][8], uint32_t out[8]) noexcept {
  simd::vf8 v[4];
  for (int c = 0; c < 4; ++c) std::memcpy(&v[c], rgba[c], sizeof v[c]);
  const simd::vu8 packed = packSrgba8x8(v);
  std::memcpy(out, &packed, sizeof packed);
}

}  // namespace cavern::raster
