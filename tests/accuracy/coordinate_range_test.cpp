// Stress test, coordinate range: the whole room frame (walls, eyes, points) moved 10^k m from the
// origin, k = 0..7, in metres and in millimetres: checks 1, 2 and 6 hold with unchanged thresholds
// (pixel errors at the pitch, which scales with the units).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

class AccuracyCoordinateRange : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(AccuracyCoordinateRange, CornerIdentityReprojectionAndDepthOrderHold) {
  const int k = std::get<0>(GetParam());
  const double units = std::get<1>(GetParam());
  const RoomFrame frame{std::pow(10.0, k), units};
  const uint64_t seed = 8000 + static_cast<uint64_t>(k) * 10 + (units == 1 ? 0 : 1);
  char tag[64];
  std::snprintf(tag, sizeof tag, "range 1e%d m %s: ", k, units == 1 ? "m " : "mm");

  const Figures corners = measureCornerIdentity(frame, 5000, 0.01, 3.0, seed);
  report(std::string(tag) + "check1 corner identity (px)", corners, "px");
  EXPECT_LE(corners.worst, 1e-3) << frame.describe();

  const Figures points = measureReprojection(frame, 1500, seed + 1);
  report(std::string(tag) + "check2 reprojection (px)", points, "px");
  EXPECT_LE(points.worst, 1e-3) << frame.describe();

  const DepthFigures depth = measureDepthOrder(frame, 40000, seed + 2, DepthKind::ReversedFloat);
  report(std::string(tag) + "check6 reversed-Z order rate", depth.correctRate);
  report(std::string(tag) + "check6 worst decade rate", depth.worstDecadeRate);
  EXPECT_GT(depth.pairs, 38000u);
  EXPECT_GE(depth.correctRate, 0.999) << frame.describe();
  EXPECT_GE(depth.worstDecadeRate, 0.999) << frame.describe();
}

INSTANTIATE_TEST_SUITE_P(OffsetsAndUnits, AccuracyCoordinateRange,
                         ::testing::Combine(::testing::Range(0, 8), ::testing::Values(1.0, 1000.0)),
                         [](const ::testing::TestParamInfo<std::tuple<int, double>>& info) {
                           return "Offset1e" + std::to_string(std::get<0>(info.param)) +
                                  (std::get<1>(info.param) == 1.0 ? "Metres" : "Millimetres");
                         });

}  // namespace
}  // namespace cavern::accuracy
