// White-box test of the eight-lane sRGB encoder (engine/raster/Srgb.cpp, packSrgba8x8 through
// packSrgba8x8Arrays): it must give exactly the scalar encoder's codes (which srgb_test checks
// against the formula), at every rounding threshold and its float neighbours, and on dense
// random values.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "../../../engine/raster/Srgb.h"

namespace {

double srgbInverse(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

// Packs values eight at a time as red (green, blue and alpha get fixed, distinct values) and
// compares every lane with the scalar packSrgba8.
void expectSameAsScalar(const std::vector<float>& values) {
  for (size_t i = 0; i < values.size(); i += 8) {
    float rgba[4][8];
    for (int j = 0; j < 8; ++j) {
      const float v = values[(i + size_t(j)) % values.size()];
      rgba[0][j] = v;
      rgba[1][j] = v * 0.5f;
      rgba[2][j] = 1.0f - v;
      rgba[3][j] = v;
    }
    uint32_t got[8];
    cavern::raster::packSrgba8x8Arrays(rgba, got);
    for (int j = 0; j < 8; ++j) {
      const uint32_t want =
          cavern::raster::packSrgba8(cavern::Vec4f(rgba[0][j], rgba[1][j], rgba[2][j], rgba[3][j]));
      ASSERT_EQ(got[j], want) << "value " << rgba[0][j] << " (bits 0x" << std::hex << std::bit_cast<uint32_t>(rgba[0][j])
                              << ")";
    }
  }
}

TEST(SrgbSimd, ThresholdsAndNeighboursMatchScalar) {
  std::vector<float> values;
  for (int k = 0; k < 255; ++k) {
    const float t = float(srgbInverse((k + 0.5) / 255.0));
    const uint32_t b = std::bit_cast<uint32_t>(t);
    for (int d = -3; d <= 3; ++d) values.push_back(std::bit_cast<float>(b + uint32_t(d)));
  }
  // Every table bucket's first float and the float below it (2^-13 .. 1, 7 mantissa bits).
  for (uint32_t b = 114u << 23; b <= 127u << 23; b += 1u << 16) {
    values.push_back(std::bit_cast<float>(b));
    values.push_back(std::bit_cast<float>(b - 1));
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (float v : {0.0f, -0.0f, -1.0f, 1.0f, 1.5f, inf, -inf, std::numeric_limits<float>::quiet_NaN(),
                  std::numeric_limits<float>::denorm_min(), 1e-30f})
    values.push_back(v);
  expectSameAsScalar(values);
}

TEST(SrgbSimd, DenseRandomValuesMatchScalar) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> wide(-0.1f, 1.2f);
  std::uniform_real_distribution<float> dark(0.0f, 0.01f);
  std::vector<float> values;
  for (int i = 0; i < 400000; ++i) values.push_back(i % 2 ? wide(rng) : dark(rng));
  expectSameAsScalar(values);
}

}  // namespace
