// Check 4, eye axis under head rotation: with roll 0-30 deg and yaw +-60 deg the eyes are the head
// pose applied to their head-frame offsets (1e-6 m) and the vertical disparity the viewer sees is
// within 0.5 arcmin of the truth; eyes placed along the wall's right axis (a control) must fail.
//
// Vertical disparity, as measured here: for a point P and each eye, the elevation angle of the
// direction from the viewer's TRUE eye (ground truth) to what that eye is shown, in the head frame
// (elevation = atan2(y, sqrt(x^2 + z^2)), head axes x right, y up, z back). What the eye is shown
// is the spot on the physical wall where the engine drew P for that eye (float path pixel ->
// wall (u, v) -> room point). Shown vertical disparity = elevation(left) - elevation(right); true
// vertical disparity is the same with P itself in place of the drawn spot. Error = |shown - true|.
// With the right rendering eyes the drawn spot lies on the true eye's ray to P and the error is
// only the float path's; rendering eyes displaced by e move it by about e |1/S - 1/D|.
#include <gtest/gtest.h>

#include <cmath>

#include "accuracy_support.h"
#include "cavern/math/Quaternion.h"

namespace cavern::accuracy {
namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;

gt::Real elevationInHead(gt::Q roomFromHead, gt::V3 eye, gt::V3 target) {
  const gt::V3 d = gt::rotate(gtConj(roomFromHead), gt::sub(target, eye));
  return std::atan2(d.y, std::sqrt(d.x * d.x + d.z * d.z));
}

// The room point on the physical wall at a pixel of its PITCH_M grid.
gt::V3 wallSpotAtPixel(const TestWall& w, const Vec2d& px) {
  const gt::Real u = static_cast<gt::Real>(px.x) / static_cast<gt::Real>(w.widthPx);
  const gt::Real v = 1 - static_cast<gt::Real>(px.y) / static_cast<gt::Real>(w.heightPx);
  const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
  return gt::add(w.raw.lowerLeft, gt::add(gt::scale(ex, u), gt::scale(ey, v)));
}

struct HeadSample {
  Quatd q;        // engine orientation
  gt::Q qGt;      // the same, composed in long double
  EyeModel eyes;  // head frame
  Viewer viewer;
  gt::V3 eyeGt[2];
};

// A head facing `w` squarely, then turned by yaw (about head y) and rolled (about head z), its
// mono eye `s` in front of the wall point (u, v).
HeadSample headSample(const TestWall& w, double yawDeg, double rollDeg, const EyeModel& eyes, double u, double v,
                      double s) {
  HeadSample h;
  h.q = w.facing * quatFromAxisAngle(Vec3d(0, 1, 0), yawDeg * DEG) * quatFromAxisAngle(Vec3d(0, 0, 1), rollDeg * DEG);
  h.qGt = gtMul(gtMul(w.facingGt, gtAxisAngleDeg({0, 1, 0}, yawDeg)), gtAxisAngleDeg({0, 0, 1}, rollDeg));
  h.eyes = eyes;
  h.viewer = placeEye(w, Eye::Mono, h.q, eyes, u, v, s).viewer;
  h.eyeGt[0] = gt::eyeInRoom(toGt(h.viewer.roomFromHead.position), h.qGt, toGt(eyes.leftEyeInHead));
  h.eyeGt[1] = gt::eyeInRoom(toGt(h.viewer.roomFromHead.position), h.qGt, toGt(eyes.rightEyeInHead));
  return h;
}

enum class EyePlacement { HeadFrame, WallRightAxisControl };

// Rendering eyes: the engine's (head pose * head-frame offsets), or the naive control (the mono
// eye +- IPD/2 along the wall's right axis).
Vec3d renderingEye(const HeadSample& h, const TestWall& w, int k, EyePlacement how) {
  const Eye e = k == 0 ? Eye::Left : Eye::Right;
  if (how == EyePlacement::HeadFrame) return h.viewer.eyeInRoom(e);
  const double half = 0.5 * h.eyes.ipd();
  return h.viewer.eyeInRoom(Eye::Mono) + (k == 0 ? -half : half) * w.screen.right;
}

// |shown - true| vertical disparity of the point centre + local (arcmin), drawn for `how`'s eyes.
double verticalDisparityErrorArcmin(const HeadSample& h, const TestWall& w, const Vec3d& centre, const Vec3f& local,
                                    EyePlacement how, FloatPath (&path)[2]) {
  const gt::V3 point = gt::add(toGt(centre), gt::V3{local.x, local.y, local.z});
  Mat4d roomFromModel(1.0);
  roomFromModel[3] = Vec4d(centre, 1.0);
  gt::Real shown[2], truth[2];
  for (int k = 0; k < 2; ++k) {
    const Eye e = k == 0 ? Eye::Left : Eye::Right;
    const ViewSpec view = computeViewSpec(w.screen, renderingEye(h, w, k, how), e);
    if (!view.visible) return INFINITY;
    path[k].setRoomFromModel(0, roomFromModel);
    path[k].build(view);
    const Vec4f clip = path[k].clip(0, local);
    if (!(clip.w > 0)) return INFINITY;
    const gt::V3 spot = wallSpotAtPixel(w, pixelFromClip(clip, w));
    shown[k] = elevationInHead(h.qGt, h.eyeGt[k], spot);
    truth[k] = elevationInHead(h.qGt, h.eyeGt[k], point);
  }
  const gt::Real err = std::abs((shown[0] - shown[1]) - (truth[0] - truth[1]));
  return static_cast<double>(err) / ARCMIN_RAD;
}

TEST(AccuracyEyeAxis, EyesFollowTheHeadAndVerticalDisparityIsWithinHalfAnArcminute) {
  std::mt19937_64 rng(4001);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  FloatPath path[2] = {FloatPath(1), FloatPath(1)};
  ErrorStats eyeError, vdError, controlEyeError, controlVdError;
  for (const TestWall& w : suiteWalls(RoomFrame{})) {
    for (int i = 0; i < 12000; ++i) {
      const double roll = 30.0 * u01(rng), yaw = -60.0 + 120.0 * u01(rng);
      // Eyes in the head (sensor) frame: IPD 50-75 mm, both offset down and forward of the origin.
      const double ipd = 0.05 + 0.025 * u01(rng), oy = -0.1 * u01(rng), oz = -0.1 * u01(rng);
      EyeModel eyes;
      eyes.leftEyeInHead = Vec3d(-0.5 * ipd, oy, oz);
      eyes.rightEyeInHead = Vec3d(0.5 * ipd, oy, oz);
      const double s = 0.5 + 2.5 * u01(rng);
      const HeadSample h = headSample(w, yaw, roll, eyes, 0.2 + 0.6 * u01(rng), 0.2 + 0.6 * u01(rng), s);
      for (int k = 0; k < 2; ++k) {
        const gt::V3 engine = toGt(renderingEye(h, w, k, EyePlacement::HeadFrame));
        const gt::V3 naive = toGt(renderingEye(h, w, k, EyePlacement::WallRightAxisControl));
        eyeError.add(static_cast<double>(gt::length(gt::sub(engine, h.eyeGt[k]))));
        controlEyeError.add(static_cast<double>(gt::length(gt::sub(naive, h.eyeGt[k]))));
      }
      // A point 0.3x to 20x as far as the wall, along a ray from the mono eye through the wall.
      const Vec3d mid = h.viewer.eyeInRoom(Eye::Mono);
      const double f = 0.3 * std::pow(20.0 / 0.3, u01(rng));
      const Vec3d centre = mid + f * (wallPoint(w, 0.05 + 0.9 * u01(rng), 0.05 + 0.9 * u01(rng)) - mid);
      const Vec3f local(0.005f * static_cast<float>(f) * Vec3f(u01(rng), u01(rng), u01(rng)));
      vdError.add(verticalDisparityErrorArcmin(h, w, centre, local, EyePlacement::HeadFrame, path));
      controlVdError.add(verticalDisparityErrorArcmin(h, w, centre, local, EyePlacement::WallRightAxisControl, path));
    }
  }
  const Figures eye = eyeError.figures(), vd = vdError.figures();
  const Figures controlEye = controlEyeError.figures(), controlVd = controlVdError.figures();
  report("check4 eye position vs head_pose * offset, roll 0-30 yaw +-60 (m)", eye, "m");
  report("check4 vertical disparity error, head-frame eyes (arcmin)", vd, "arcmin");
  report("check4 control: eye position error, eyes on the wall's right axis (m)", controlEye, "m");
  report("check4 control: vertical disparity error, eyes on the wall's right axis (arcmin)", controlVd, "arcmin");
  EXPECT_EQ(vd.count, 4u * 12000u);
  EXPECT_LE(eye.worst, 1e-6);
  EXPECT_LE(vd.worst, 0.5);
  // The control must fail the same test (and by far: about IPD sin(roll) |1/S - 1/D|).
  EXPECT_GT(controlEye.worst, 1e-6);
  EXPECT_GT(controlVd.worst, 0.5);
}

TEST(AccuracyEyeAxis, ControlAtFiveDegreesRollShowsTheDerivedTwelveArcminutes) {
  // projection.md 1.5: screen-right eyes under roll phi give about IPD sin(phi) |1/S - 1/D| of
  // vertical disparity: 12.6 arcmin at 5 deg, S = 1.5 m, IPD 63 mm, far points. Head-frame eyes: ~0.
  FloatPath path[2] = {FloatPath(1), FloatPath(1)};
  const EyeModel eyes;  // +-31.5 mm on head x
  ASSERT_DOUBLE_EQ(eyes.ipd(), IPD_M);
  for (const TestWall& w : suiteWalls(RoomFrame{})) {
    const double s = 1.5, d = 1000.0, roll = 5.0;
    const HeadSample h = headSample(w, 0.0, roll, eyes, 0.5, 0.5, s);
    // Straight ahead of the head, D = 1000 m from the eyes (behind the wall).
    const Vec3d mid = h.viewer.eyeInRoom(Eye::Mono);
    const Vec3d centre = mid + d * (h.q * Vec3d(0, 0, -1));
    const double expected = IPD_M * std::sin(roll * DEG) * (1 / s - 1 / d) / ARCMIN_RAD;
    const double control = verticalDisparityErrorArcmin(h, w, centre, Vec3f(0.0f), EyePlacement::WallRightAxisControl, path);
    const double engine = verticalDisparityErrorArcmin(h, w, centre, Vec3f(0.0f), EyePlacement::HeadFrame, path);
    report("check4 control at roll 5 deg, S 1.5 m, D 1 km, wall " + w.name + " (arcmin)", control);
    report("check4 head-frame eyes at roll 5 deg, wall " + w.name + " (arcmin)", engine);
    EXPECT_NEAR(control, expected, 0.05 * expected) << w.name << ": derived " << expected << " arcmin";
    EXPECT_GT(control, 0.5);
    EXPECT_LE(engine, 0.5);
  }
}

}  // namespace
}  // namespace cavern::accuracy
