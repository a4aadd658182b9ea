// Check 6, depth order: reversed-Z float depth with an infinite far plane (n = 0.01 m) orders point
// pairs with dz/z >= 1e-6 correctly in >= 99.9 % of cases for z from 0.05 m to 10 km; a 24-bit
// integer depth with a conventional near/far mapping (far = 10 km) must fail the same test.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

constexpr int PAIRS = 200000;
constexpr double REQUIRED_RATE = 0.999;

void reportDepth(const std::string& what, const DepthFigures& f) {
  report(what + ": pairs", static_cast<double>(f.pairs));
  report(what + ": correct-order rate", f.correctRate);
  report(what + ": worst decade rate", f.worstDecadeRate);
  report(what + ": rate for dz/z in [1e-6, 1.1e-6]", f.tightRate);
  for (const auto& [z, rate] : f.decades) {
    char key[64];
    std::snprintf(key, sizeof key, ": rate, z from %g m (one decade)", z);
    report(what + key, rate);
  }
}

TEST(AccuracyDepthOrder, ReversedFloatInfiniteFarOrdersPairsAt1e6Relative) {
  const DepthFigures f = measureDepthOrder(RoomFrame{}, PAIRS, 6001, DepthKind::ReversedFloat);
  reportDepth("check6 reversed-Z float, n 0.01 m, z 0.05 m-10 km", f);
  EXPECT_GT(f.pairs, static_cast<std::size_t>(0.95 * PAIRS));
  EXPECT_GT(f.tightPairs, static_cast<std::size_t>(0.4 * PAIRS));
  EXPECT_GE(f.correctRate, REQUIRED_RATE);
  // Not only on average: in every decade of z from 5 cm to 10 km.
  ASSERT_EQ(f.decades.size(), 6u);
  EXPECT_GE(f.worstDecadeRate, REQUIRED_RATE);
}

TEST(AccuracyDepthOrder, Integer24ConventionalDepthControlFails) {
  // D24 with far = 10 km, n = 0.01 m: one step is about 6e-8 z^2 / n, i.e. 6e-6 z relative at
  // 1 m (projection.md 2): 1e-6 pairs tie beyond ~0.2 m. The same test must fail.
  const DepthFigures f = measureDepthOrder(RoomFrame{}, PAIRS, 6001, DepthKind::Integer24);
  reportDepth("check6 control: 24-bit integer conventional depth, far 10 km", f);
  EXPECT_GT(f.pairs, static_cast<std::size_t>(0.95 * PAIRS));
  EXPECT_LT(f.correctRate, REQUIRED_RATE);
  EXPECT_LT(f.worstDecadeRate, REQUIRED_RATE);
}

}  // namespace
}  // namespace cavern::accuracy
