// Linear-light to sRGB 8-bit encoding: the exact sRGB curve, rounded to the nearest code.
#include "Srgb.h"
#include "SrgbSimd.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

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

// A first guess indexed by a float's exponent and top MANTISSA_BITS mantissa bits, for floats in
// [2^-13, 1) (below 2^-13 every code is 0: the first threshold is 1.5e-4). Within one bucket
// the code rises by at most one (steepest: 0.88 codes per bucket just below 1, 0.8 at the end
// of the linear segment), so one comparison with the next threshold completes it.
constexpr int MANTISSA_BITS = 7;
constexpr uint32_t LOWEST_BITS = 114u << 23;  // 2^-13
constexpr uint32_t ONE_BITS = 127u << 23;     // 1.0f
constexpr size_t GUESS_COUNT = (ONE_BITS - LOWEST_BITS) >> (23 - MANTISSA_BITS);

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

// The eight-lane encoder's single table: per bucket, the guess (low 8 bits) and where in the
// bucket the next threshold lies, as the low 23 - MANTISSA_BITS bits of its float (bits 8..24;
// 1 << (23 - MANTISSA_BITS) when it lies beyond the bucket). For positive floats x >= t exactly
// when bits(x) >= bits(t), so comparing the low bits inside the bucket is the threshold test:
// one gather per channel instead of two.
constexpr int IN_BUCKET_BITS = 23 - MANTISSA_BITS;

std::array<int32_t, GUESS_COUNT> makeEncodeTable() {
  std::array<int32_t, GUESS_COUNT> e{};
  for (size_t i = 0; i < GUESS_COUNT; ++i) {
    const uint32_t lower = LOWEST_BITS + (uint32_t(i) << IN_BUCKET_BITS);
    const uint32_t next = std::bit_cast<uint32_t>(THRESHOLDS[size_t(GUESSES[i])]);  // > lower
    const uint32_t offset = next - lower < (1u << IN_BUCKET_BITS) ? next - lower : (1u << IN_BUCKET_BITS);
    e[i] = GUESSES[i] | int32_t(offset << 8);
  }
  return e;
}

const std::array<int32_t, GUESS_COUNT> ENCODE = makeEncodeTable();

}  // namespace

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

namespace {

using simd::splat;
using simd::splati;
using simd::vf8;
using simd::vi8;
using simd::vu8;

vi8 encode8(vf8 x) noexcept {
  vi8 bitsX;
  std::memcpy(&bitsX, &x, sizeof bitsX);
  const vi8 inRange = (x >= splat(std::bit_cast<float>(LOWEST_BITS))) & (x < splat(1.0f));
  const vi8 raw = (bitsX - int32_t(LOWEST_BITS)) >> IN_BUCKET_BITS;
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

}  // namespace

vu8 packSrgba8x8(const vf8 rgba[4]) noexcept {
  const vf8 a = simd::vmin(simd::vmax(rgba[3], splat(0.0f)), splat(1.0f));
  // NaN alpha: vmax(NaN, 0) keeps 0 (the comparison fails), like the scalar clamp.
  const vi8 alpha = __builtin_convertvector(a * splat(255.0f) + splat(0.5f), vi8);
  return (vu8)(encode8(rgba[0]) | (encode8(rgba[1]) << 8) | (encode8(rgba[2]) << 16) | (alpha << 24));
}

void packSrgba8x8Arrays(const float rgba[4][8], uint32_t out[8]) noexcept {
  vf8 v[4];
  for (int c = 0; c < 4; ++c) std::memcpy(&v[c], rgba[c], sizeof v[c]);
  const vu8 packed = packSrgba8x8(v);
  std::memcpy(out, &packed, sizeof packed);
}

}  // namespace cavern::raster
