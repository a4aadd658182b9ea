// Check 1, corner identity: the wall's four corners land on the viewport's corners within 1e-3 px
// on the rasterizer's float path, for eyes 0.01 m to 3 m from the wall, both eyes, every suite wall.
#include <gtest/gtest.h>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

TEST(AccuracyCornerIdentity, SuiteWallsFaceTheWayTheirFacingRotationSays) {
  // The facing rotations (built separately in double and long double) must take head axes to
  // the wall basis from the raw corners, or the tests that face a wall squarely would not.
  for (const TestWall& w : suiteWalls(RoomFrame{})) {
    const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
    const gt::V3 vr = gt::scale(ex, 1 / gt::length(ex)), vu = gt::scale(ey, 1 / gt::length(ey));
    const gt::V3 vn = gt::cross(vr, vu);
    const gt::V3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const gt::V3 basis[3] = {vr, vu, vn};
    for (int a = 0; a < 3; ++a) {
      const gt::V3 g = gt::rotate(w.facingGt, axes[a]);
      const Vec3d e = w.facing * fromGt(axes[a]);
      EXPECT_LT(gt::length(gt::sub(g, basis[a])), 1e-15L) << w.name << " axis " << a;
      EXPECT_LT(static_cast<double>(gt::length(gt::sub(toGt(e), basis[a]))), 1e-15) << w.name << " axis " << a;
    }
    // The wall-frame corners (exact floats) are the raw corners.
    for (int c = 0; c < 4; ++c) {
      const Vec3d room = transformPoint(w.roomFromWall, Vec3d(w.cornersInWall[c]));
      EXPECT_LT(static_cast<double>(gt::length(gt::sub(toGt(room), w.cornersGt[c]))), 1e-7) << w.name << " corner " << c;
    }
  }
}

TEST(AccuracyCornerIdentity, FourCornersLandOnTheViewportCornersWithin1e3Px) {
  // 100,000 random head orientations per wall, each eye placed at a log-uniform distance in
  // [0.01, 3] m: 200,000 eye positions and 800,000 corners per wall.
  const Figures f = measureCornerIdentity(RoomFrame{}, 100000, 0.01, 3.0, 1001);
  report("check1 corner identity, 4 walls x 1e5 heads x 2 eyes, d 0.01-3 m (px)", f, "px");
  EXPECT_EQ(f.count, 4u * 100000u * 2u * 4u);
  EXPECT_LE(f.worst, 1e-3) << "worst corner error " << f.worst << " px, p99 " << f.p99 << " px";
}

TEST(AccuracyCornerIdentity, EyesBesideTheWall) {
  // The same check for eyes still 0.01-3 m from the wall's plane but beside it: the foot point
  // up to 3 wall extents outside an edge (a side wall seen from 5 m beyond a CAVE's open back,
  // or a far tile of a powerwall). The frustum's shear (r+l)/(r-l) reaches ~7 here.
  const Figures f = measureCornerIdentity(RoomFrame{}, 25000, 0.01, 3.0, 1003, PathKind::Engine, 3.0);
  report("check1 corner identity, eyes beside the wall (0-3 extents out), d 0.01-3 m (px)", f, "px");
  EXPECT_LE(f.worst, 1e-3) << "worst corner error " << f.worst << " px, p99 " << f.p99 << " px";
}

TEST(AccuracyCornerIdentity, ComposedWorldSpaceFloatControlFails) {
  // The same measurement on the path naive engines use (P*M*T composed, world-space float
  // vertices) with the room 1e4 m from the origin: it must miss 1e-3 px, or the check proves nothing.
  const Figures f = measureCornerIdentity(RoomFrame{1e4, 1}, 5000, 0.01, 3.0, 1002, PathKind::ComposedWorldControl);
  report("check1 control: composed world float, offset 1e4 m (px)", f, "px");
  EXPECT_GT(f.worst, 1e-3);
}

}  // namespace
}  // namespace cavern::accuracy
