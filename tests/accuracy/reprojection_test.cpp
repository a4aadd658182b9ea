// Check 2, reprojection: random points 0.3x to 20x the eye-to-wall distance land within 1e-3 px of
// the long-double ray-plane truth on the rasterizer's float path, at the origin and 1e4 m from it.
#include <gtest/gtest.h>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

TEST(AccuracyReprojection, PointsLandWithin1e3PxOfTheTruth) {
  // 4 walls x 25,000 views x 48 points = 4.8e6 points.
  const Figures f = measureReprojection(RoomFrame{}, 25000, 2001);
  report("check2 reprojection, room at the origin, d 0.3-3 m, 0.3x-20x (px)", f, "px");
  EXPECT_EQ(f.count, 4u * 25000u * 48u);
  EXPECT_LE(f.worst, 1e-3) << "worst " << f.worst << " px, p99 " << f.p99 << " px";
}

TEST(AccuracyReprojection, PointsLandWithin1e3PxWithTheRoom1e4mFromTheOrigin) {
  const Figures f = measureReprojection(RoomFrame{1e4, 1}, 25000, 2002);
  report("check2 reprojection, room 1e4 m from the origin (px)", f, "px");
  EXPECT_EQ(f.count, 4u * 25000u * 48u);
  EXPECT_LE(f.worst, 1e-3) << "worst " << f.worst << " px, p99 " << f.p99 << " px";
}

TEST(AccuracyReprojection, ComposedWorldSpaceFloatControlFailsAt1e4m) {
  // projection.md 2: composed float32 gave ~19 px at 1e4 m. The control must fail the check.
  const Figures f = measureReprojection(RoomFrame{1e4, 1}, 2000, 2003, PathKind::ComposedWorldControl);
  report("check2 control: composed world float, room 1e4 m from the origin (px)", f, "px");
  EXPECT_GT(f.worst, 1e-3);
  EXPECT_GT(f.p99, 1e-3);
}

}  // namespace
}  // namespace cavern::accuracy
