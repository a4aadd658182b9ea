// White-box test of the sRGB encoder (engine/raster/Srgb.cpp) against the sRGB formula in double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../../../engine/raster/Srgb.h"

namespace {

double srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

// Every float in [0, 1] sampled densely: the code is round(255 srgb(c)), except within a float
// step or so of a rounding boundary (where either neighbour is right).
TEST(Srgb, MatchesFormulaRoundedToNearest) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int exact = 0;
  for (int i = 0; i < 2000000; ++i) {
    const float c = i < 1000000 ? unit(rng) : unit(rng) * 0.01f;  // dense in the dark end too
    const double scaled = 255.0 * srgb(c);
    const int expected = int(std::lround(scaled));
    const int got = cavern::raster::encodeSrgb8(c);
    if (std::fabs(scaled - std::floor(scaled) - 0.5) < 1e-4) {
      ASSERT_LE(std::abs(got - expected), 1) << c;
    } else {
      ASSERT_EQ(got, expected) << c;
      ++exact;
    }
  }
  EXPECT_GT(exact, 1990000);
}

TEST(Srgb, ClampsAndHandlesNonFinite) {
  using cavern::raster::encodeSrgb8;
  EXPECT_EQ(encodeSrgb8(0.0f), 0);
  EXPECT_EQ(encodeSrgb8(-3.0f), 0);
  EXPECT_EQ(encodeSrgb8(1.0f), 255);
  EXPECT_EQ(encodeSrgb8(7.5f), 255);
  EXPECT_EQ(encodeSrgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(encodeSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  // Alpha is linear, R in the low byte.
  EXPECT_EQ(cavern::raster::packSrgba8(cavern::Vec4f(1.0f, 0.0f, 0.0f, 0.5f)), 0x800000FFu);
}

}  // namespace
