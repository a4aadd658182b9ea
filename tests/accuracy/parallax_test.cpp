// Check 3, parallax law: zero disparity for points on the wall plane, and with the eye axis parallel
// to the wall an on-wall disparity of IPD (1 - S/D) for a point at distance D, changing sign across
// the wall; both on the rasterizer's float path within 1e-3 px.
#include <gtest/gtest.h>

#include <cmath>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

struct StereoPair {
  Viewer viewer;
  gt::V3 eyeGt[2];  // left, right
  ViewSpec view[2];
};

// Both eyes of one head pose; the head is placed so that its mono eye (the eyes' midpoint) is
// `distance` in front of the wall point (u, v).
StereoPair stereoPair(const TestWall& w, const Quatd& q, const EyeModel& eyes, double u, double v, double distance) {
  StereoPair s;
  const PlacedEye mono = placeEye(w, Eye::Mono, q, eyes, u, v, distance);
  s.viewer = mono.viewer;
  const Eye which[2] = {Eye::Left, Eye::Right};
  for (int k = 0; k < 2; ++k) {
    s.eyeGt[k] = gt::eyeInRoom(toGt(s.viewer.roomFromHead.position), gtFromEngine(q), toGt(eyes.eyeInHead(which[k])));
    s.view[k] = computeViewSpec(w.screen, s.viewer.eyeInRoom(which[k]), which[k]);
  }
  return s;
}

TEST(AccuracyParallax, PointsOnTheWallPlaneHaveNoDisparity) {
  std::mt19937_64 rng(3001);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const RoomFrame frame;
  const EyeModel eyes = defaultEyes(frame);
  FloatPath path[2] = {FloatPath(1), FloatPath(1)};
  ErrorStats disparity;
  for (const TestWall& w : suiteWalls(frame)) {
    for (FloatPath& p : path) p.setRoomFromModel(0, w.roomFromWall);
    for (int i = 0; i < 10000; ++i) {
      // Any head orientation (roll, yaw, pitch): on the plane the two images coincide regardless.
      const Quatd q = randomRotation(rng);
      const double d = 0.05 * std::pow(60.0, u01(rng));  // 0.05 .. 3 m, mid-eye to wall
      const StereoPair s = stereoPair(w, q, eyes, 0.1 + 0.8 * u01(rng), 0.1 + 0.8 * u01(rng), d);
      ASSERT_TRUE(s.view[0].visible && s.view[1].visible);
      for (int k = 0; k < 2; ++k) path[k].build(s.view[k]);
      for (int j = 0; j < 16; ++j) {
        // A point on the plane (in the wall's own frame, z = 0 exactly), inside or beside the wall.
        const Vec3f p(static_cast<float>((1.5 * u01(rng) - 0.75) * w.screen.width),
                      static_cast<float>((1.5 * u01(rng) - 0.75) * w.screen.height), 0.0f);
        const Vec2d left = pixelFromClip(path[0].clip(0, p), w), right = pixelFromClip(path[1].clip(0, p), w);
        disparity.add(std::hypot(right.x - left.x, right.y - left.y));
      }
    }
  }
  const Figures f = disparity.figures();
  report("check3 disparity of points on the wall plane (px)", f, "px");
  EXPECT_EQ(f.count, 4u * 10000u * 16u);
  EXPECT_LE(f.worst, 1e-3);
}

TEST(AccuracyParallax, DisparityFollowsIpdTimesOneMinusSOverDAndFlipsAcrossTheWall) {
  std::mt19937_64 rng(3002);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const RoomFrame frame;
  FloatPath path[2] = {FloatPath(1), FloatPath(1)};
  ErrorStats lawError, verticalError, gtLawError;
  int inFront = 0, behind = 0, wrongSign = 0;
  for (const TestWall& w : suiteWalls(frame)) {
    const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
    const gt::V3 nrm = gt::cross(ex, ey);
    const gt::V3 vn = gt::scale(nrm, 1 / gt::length(nrm));
    for (int i = 0; i < 20000; ++i) {
      // Head facing the wall squarely: the eye axis is the wall's right axis, parallel to the wall.
      const double ipd = 0.05 + 0.025 * u01(rng);
      EyeModel eyes;
      eyes.leftEyeInHead = Vec3d(-0.5 * ipd, 0, 0);
      eyes.rightEyeInHead = Vec3d(0.5 * ipd, 0, 0);
      const double s = 0.3 * std::pow(10.0, u01(rng));  // 0.3 .. 3 m
      const StereoPair sp = stereoPair(w, w.facing, eyes, 0.1 + 0.8 * u01(rng), 0.1 + 0.8 * u01(rng), s);
      ASSERT_TRUE(sp.view[0].visible && sp.view[1].visible);
      // The point: along a ray from the mid-eye through the wall, at D/S from 0.3 to 20 (1 in
      // one case out of eight: on the wall itself), with a small model around it.
      const Vec3d mid = sp.viewer.eyeInRoom(Eye::Mono);
      const double f = i % 8 == 0 ? 1.0 : 0.3 * std::pow(20.0 / 0.3, u01(rng));
      const Vec3d centre = mid + f * (wallPoint(w, 0.05 + 0.9 * u01(rng), 0.05 + 0.9 * u01(rng)) - mid);
      Mat4d roomFromModel(1.0);
      roomFromModel[3] = Vec4d(centre, 1.0);
      const Vec3f local = i % 8 == 0 ? Vec3f(0.0f) : Vec3f(0.01 * f * s * Vec3d(u01(rng), u01(rng), u01(rng)));
      for (int k = 0; k < 2; ++k) {
        path[k].setRoomFromModel(0, roomFromModel);
        path[k].build(sp.view[k]);
      }
      const Vec2d left = pixelFromClip(path[0].clip(0, local), w), right = pixelFromClip(path[1].clip(0, local), w);
      // The law, from the ground truth's eyes and point: S and D are distances from the eye plane.
      const gt::V3 point = gt::add(toGt(centre), gt::V3{local.x, local.y, local.z});
      const gt::V3 axis = gt::sub(sp.eyeGt[1], sp.eyeGt[0]);
      ASSERT_LT(std::abs(static_cast<double>(gt::dot(axis, vn))), 1e-15);  // eye axis parallel to the wall
      const gt::Real sGt = gt::eyeDistance(w.raw, sp.eyeGt[0]);
      const gt::Real dGt = gt::dot(vn, gt::sub(sp.eyeGt[0], point));
      const gt::Real ipdGt = gt::length(axis);
      const double expectedPx = static_cast<double>(ipdGt * (1 - sGt / dGt) / static_cast<gt::Real>(frame.pitch()));
      const double measuredPx = right.x - left.x;  // along the wall's right axis (pixel x)
      lawError.add(std::abs(measuredPx - expectedPx));
      verticalError.add(std::abs(right.y - left.y));
      // The truth's own disparity obeys the law too (the law is geometry, not the engine).
      const GtPixel gl = gtPixel(w, sp.eyeGt[0], point), gr = gtPixel(w, sp.eyeGt[1], point);
      gtLawError.add(std::abs(static_cast<double>(gr.x - gl.x) - expectedPx));
      if (std::abs(expectedPx) > 2e-3) {
        const bool front = dGt < sGt;
        front ? ++inFront : ++behind;
        // In front of the wall: crossed (negative); behind: uncrossed (positive).
        if ((measuredPx < 0) != front) ++wrongSign;
      }
    }
  }
  const Figures law = lawError.figures(), vertical = verticalError.figures(), gtLaw = gtLawError.figures();
  report("check3 |disparity - IPD(1-S/D)/pitch|, eye axis parallel (px)", law, "px");
  report("check3 vertical disparity, eye axis parallel (px)", vertical, "px");
  report("check3 ground truth's own |disparity - law| (px)", gtLaw, "px");
  report("check3 points in front of the wall (crossed)", inFront);
  report("check3 points behind the wall (uncrossed)", behind);
  EXPECT_LE(law.worst, 1e-3);
  EXPECT_LE(vertical.worst, 1e-3);
  EXPECT_LE(gtLaw.worst, 1e-9);
  EXPECT_GT(inFront, 10000);
  EXPECT_GT(behind, 10000);
  EXPECT_EQ(wrongSign, 0);
}

}  // namespace
}  // namespace cavern::accuracy
