// Tests the off-axis projection against the independent long-double ground truth (tests/groundtruth).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "GroundTruth.h"
#include "cavern/display/Projection.h"
#include "cavern/display/Viewer.h"
#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

// Pixel pitch at which thresholds are taken: 1920 px across 3 m.
constexpr double PITCH = 3.0 / 1920.0;

gt::V3 toGt(const Vec3d& v) { return {v.x, v.y, v.z}; }

struct RandomWall {
  Screen screen;
  gt::Wall raw;
};

// A rectangle of random size, orientation and position, built from raw corners in double.
RandomWall randomWall(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), size(0.3, 4.0);
  Vec3d axis = glm::normalize(Vec3d(u(rng), u(rng), u(rng)));
  const Quatd q = quatFromAxisAngle(axis, 3.14159 * u(rng));
  const double w = size(rng), h = size(rng);
  const Vec3d centre(2 * u(rng), 2 * u(rng), 2 * u(rng));
  const Vec3d ex = q * Vec3d(w, 0, 0), ey = q * Vec3d(0, h, 0);
  const Vec3d ll = centre - 0.5 * ex - 0.5 * ey;
  RandomWall rw;
  rw.screen = *Screen::fromCorners(ll, ll + ex, ll + ey);
  rw.raw.lowerLeft = toGt(ll);
  rw.raw.lowerRight = toGt(ll + ex);
  rw.raw.upperLeft = toGt(ll + ey);
  rw.raw.pixelsX = static_cast<int>(std::lround(w / PITCH));
  rw.raw.pixelsY = static_cast<int>(std::lround(h / PITCH));
  return rw;
}

// Clip -> pixel at the given pixel grid (x right from the left edge, y down from the top).
Vec2d pixelFromClip(const Vec4d& c, double widthPx, double heightPx) {
  return {(c.x / c.w + 1.0) * 0.5 * widthPx, (1.0 - c.y / c.w) * 0.5 * heightPx};
}

TEST(Projection, RandomHeadsAndPointsMatchGroundTruthDouble) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1), depth(0.3, 20.0), dist(0.05, 3.0);
  double worst = 0;
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    RandomWall w = randomWall(rng);
    // Head in front of the wall at a random distance, random orientation.
    const Vec3d onWall = w.screen.lowerLeft + (0.5 + 0.6 * u(rng)) * w.screen.width * w.screen.right +
                         (0.5 + 0.6 * u(rng)) * w.screen.height * w.screen.up;
    const Vec3d headPos = onWall + dist(rng) * w.screen.normal;
    const Quatd headRot = *normalizedRotation(Quatd(u(rng), u(rng), u(rng), u(rng)));
    EyeModel eyes;
    eyes.leftEyeInHead = Vec3d(-0.032, 0.01 * u(rng), 0.01 * u(rng));
    eyes.rightEyeInHead = Vec3d(0.031, 0.01 * u(rng), 0.01 * u(rng));
    const Viewer viewer{Pose{headPos, headRot}, eyes};
    for (Eye e : {Eye::Left, Eye::Right}) {
      const Vec3d eyeRoom = viewer.eyeInRoom(e);
      const gt::V3 eyeGt = gt::eyeInRoom(toGt(headPos), gt::Q{headRot.w, headRot.x, headRot.y, headRot.z},
                                         toGt(eyes.eyeInHead(e)));
      ASSERT_NEAR(eyeRoom.x, static_cast<double>(eyeGt.x), 1e-12);
      const gt::Real dGt = gt::eyeDistance(w.raw, eyeGt);
      if (dGt < 0.01) continue;
      const ViewSpec v = computeViewSpec(w.screen, eyeRoom, e);
      ASSERT_TRUE(v.visible);
      EXPECT_NEAR(v.distance, static_cast<double>(dGt), 1e-12);
      for (int k = 0; k < 5; ++k) {
        // A point along a ray from the eye through a random spot on or near the wall, at 0.3x-20x.
        const Vec3d target = w.screen.lowerLeft + (0.5 + 0.7 * u(rng)) * w.screen.width * w.screen.right +
                             (0.5 + 0.7 * u(rng)) * w.screen.height * w.screen.up;
        const Vec3d p = eyeRoom + depth(rng) * (target - eyeRoom);
        const Vec4d clip = v.clipFromEye * (v.eyeFromRoom * Vec4d(p, 1.0));
        ASSERT_GT(clip.w, 0.0);
        const Vec2d px = pixelFromClip(clip, w.screen.width / PITCH, w.screen.height / PITCH);
        const gt::Hit hit = gt::hitWall(w.raw, eyeGt, toGt(p));
        ASSERT_TRUE(hit.inFront);
        const double gx = static_cast<double>(hit.u) * w.screen.width / PITCH;
        const double gy = static_cast<double>(1 - hit.v) * w.screen.height / PITCH;
        worst = std::max({worst, std::abs(px.x - gx), std::abs(px.y - gy)});
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_LE(worst, 1e-3) << "worst pixel error " << worst;
}

TEST(Projection, EyeRelativeFloatPathMatchesGroundTruth) {
  // The rasterizer's path: the point relative to the eye is formed in double (eyeFromRoom),
  // rounded to float, then projected by a float clipFromEye.
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-1, 1), depth(0.3, 20.0), dist(0.05, 3.0);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    RandomWall w = randomWall(rng);
    const Vec3d onWall = w.screen.lowerLeft + (0.5 + 0.5 * u(rng)) * w.screen.width * w.screen.right +
                         (0.5 + 0.5 * u(rng)) * w.screen.height * w.screen.up;
    const Vec3d eye = onWall + dist(rng) * w.screen.normal;
    const ViewSpec v = computeViewSpec(w.screen, eye, Eye::Mono);
    ASSERT_TRUE(v.visible);
    const Mat4f clipFromEye(v.clipFromEye);
    for (int k = 0; k < 5; ++k) {
      const Vec3d target = w.screen.lowerLeft + (0.5 + 0.5 * u(rng)) * w.screen.width * w.screen.right +
                           (0.5 + 0.5 * u(rng)) * w.screen.height * w.screen.up;
      const Vec3d p = eye + depth(rng) * (target - eye);
      const Vec3f pEye(transformPoint(v.eyeFromRoom, p));
      const Vec4f clip = clipFromEye * Vec4f(pEye, 1.0f);
      const Vec2d px = pixelFromClip(Vec4d(clip), w.screen.width / PITCH, w.screen.height / PITCH);
      const gt::Hit hit = gt::hitWall(w.raw, toGt(eye), toGt(p));
      const double gx = static_cast<double>(hit.u) * w.screen.width / PITCH;
      const double gy = static_cast<double>(1 - hit.v) * w.screen.height / PITCH;
      worst = std::max({worst, std::abs(px.x - gx), std::abs(px.y - gy)});
    }
  }
  EXPECT_LE(worst, 1e-3) << "worst pixel error " << worst;
}

TEST(Projection, ExtentsMatchGroundTruthCornersAndNearPolicy) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1), dist(1e-4, 3.0);
  for (int i = 0; i < 500; ++i) {
    RandomWall w = randomWall(rng);
    const Vec3d eye = w.screen.centre() + u(rng) * w.screen.right + u(rng) * w.screen.up + dist(rng) * w.screen.normal;
    const ViewSpec v = computeViewSpec(w.screen, eye, Eye::Mono, 0.05);
    ASSERT_TRUE(v.visible);
    const gt::Real d = gt::eyeDistance(w.raw, toGt(eye));
    const gt::Real n = std::min<gt::Real>(0.05L, d / 2);
    EXPECT_NEAR(v.nearPlane, static_cast<double>(n), 1e-15 + 1e-12 * static_cast<double>(n));
    // Extents: signed offsets of the edges from the eye's foot point, scaled to the near plane.
    const gt::V3 e = toGt(eye);
    const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
    const gt::V3 vr = gt::scale(ex, 1 / gt::length(ex)), vu = gt::scale(ey, 1 / gt::length(ey));
    const gt::Real l = gt::dot(vr, gt::sub(w.raw.lowerLeft, e)) * n / d;
    const gt::Real r = gt::dot(vr, gt::sub(w.raw.lowerRight, e)) * n / d;
    const gt::Real b = gt::dot(vu, gt::sub(w.raw.lowerLeft, e)) * n / d;
    const gt::Real t = gt::dot(vu, gt::sub(w.raw.upperLeft, e)) * n / d;
    const double tol = 1e-12 * std::max(1.0, static_cast<double>(std::abs(r - l)));
    EXPECT_NEAR(v.left, static_cast<double>(l), tol);
    EXPECT_NEAR(v.right, static_cast<double>(r), tol);
    EXPECT_NEAR(v.bottom, static_cast<double>(b), tol);
    EXPECT_NEAR(v.top, static_cast<double>(t), tol);
    // The screen surface is never clipped: a point on the screen has depth n/d <= 1/2.
    const Vec4d c = v.clipFromEye * (v.eyeFromRoom * Vec4d(w.screen.centre(), 1.0));
    EXPECT_LE(c.z / c.w, 0.5 + 1e-12);
    EXPECT_GT(c.z / c.w, 0.0);
  }
}

TEST(Projection, ReversedZInfiniteFarDepth) {
  const Screen s = *Screen::fromCorners({-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5});
  const Vec3d eye(0.1, 0.2, 0.3);
  const ViewSpec v = computeViewSpec(s, eye, Eye::Left, 0.05);
  ASSERT_TRUE(v.visible);
  EXPECT_DOUBLE_EQ(v.nearPlane, 0.05);
  auto depthAt = [&](double zEye) {
    const Vec4d c = v.clipFromEye * Vec4d(0.0, 0.0, zEye, 1.0);
    return c.z / c.w;
  };
  EXPECT_NEAR(depthAt(-0.05), 1.0, 1e-15);  // near plane -> 1
  EXPECT_NEAR(depthAt(-1e12), 0.0, 1e-12);  // towards infinity -> 0
  EXPECT_GT(depthAt(-1.0), depthAt(-1.0001));  // nearer is larger
  // The frustum extents reproduce glFrustum's asymmetric x/y rows with reversed infinite depth.
  const Mat4d ref = offAxisReversedInfinite(v.left, v.right, v.bottom, v.top, v.nearPlane);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(v.clipFromEye[c][r], ref[c][r], 1e-12);
}

TEST(Projection, WallOnOrBehindTheEyeIsNotVisibleNeverMirrored) {
  const Screen s = *Screen::fromCorners({-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5});
  for (double z : {-1.5, -1.6, -10.0, -1.5 - 1e-12}) {
    const ViewSpec v = computeViewSpec(s, Vec3d(0.2, 0.1, z), Eye::Right);
    EXPECT_FALSE(v.visible) << "eye z = " << z;
    EXPECT_LE(v.distance, 1e-9);
    EXPECT_EQ(v.clipFromEye, Mat4d(1.0));  // nothing that could draw a mirrored image
    EXPECT_DOUBLE_EQ(v.left, 0.0);
  }
  const ViewSpec close = computeViewSpec(s, Vec3d(0, 0, -1.5 + 1e-6), Eye::Right);
  EXPECT_TRUE(close.visible);
  EXPECT_NEAR(close.nearPlane, 0.5e-6, 1e-12);
  EXPECT_TRUE(isFinite(close.clipFromEye));
  EXPECT_TRUE(isFinite(close.eyeFromRoom));
  const ViewSpec nan = computeViewSpec(s, Vec3d(std::nan(""), 0, 0), Eye::Right);
  EXPECT_FALSE(nan.visible);
}

TEST(Projection, CullingPlanesContainTheScreenCornersAndEye) {
  const Screen s = *Screen::fromCorners({-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5});  // a left wall
  const Vec3d eye(0.3, 0.6, 0.2);
  const ViewSpec v = computeViewSpec(s, eye, Eye::Left);
  ASSERT_TRUE(v.visible);
  const Vec3d corners[4] = {s.lowerLeft, s.lowerRight, s.upperLeft, s.upperRight()};
  // Each side plane passes through the eye and two corners; all corners are on the inside.
  for (int p = 0; p < 4; ++p) {
    EXPECT_NEAR(v.roomPlanes[p].signedDistance(eye), 0.0, 1e-12);
    int onPlane = 0;
    for (const Vec3d& c : corners) {
      const double sd = v.roomPlanes[p].signedDistance(c);
      EXPECT_GT(sd, -1e-12);
      if (std::abs(sd) < 1e-12) ++onPlane;
    }
    EXPECT_EQ(onPlane, 2);
  }
  // Inside point: behind the wall along a ray through the screen centre.
  const Vec3d behind = eye + 3.0 * (s.centre() - eye);
  for (const Plane& p : v.roomPlanes) EXPECT_GT(p.signedDistance(behind), 0.0);
  // A point beside the eye (outside the left plane) is rejected by one plane.
  const Vec3d outside = eye + 2.0 * s.normal + 0.0 * s.right;
  EXPECT_LT(v.roomPlanes[4].signedDistance(outside), 0.0);
}

TEST(Projection, HeadAttachedScreenMovesWithTheHead) {
  // An HMD-style screen fixed in head coordinates, 4 cm in front of the left eye.
  const Screen inHead = *Screen::fromCorners({-0.062, -0.035, -0.04}, {-0.002, -0.035, -0.04}, {-0.062, 0.035, -0.04});
  EyeModel eyes;  // +-0.0315 on x
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const ViewSpec ref = computeViewSpec(inHead, eyes.leftEyeInHead, Eye::Left);
  ASSERT_TRUE(ref.visible);
  const Vec3d pointInHead(-0.05, 0.02, -0.9);  // a head-fixed point
  for (int i = 0; i < 200; ++i) {
    const Pose roomFromHead{Vec3d(5 * u(rng), 5 * u(rng), 5 * u(rng)),
                            *normalizedRotation(Quatd(u(rng), u(rng), u(rng), u(rng)))};
    const Viewer viewer{roomFromHead, eyes};
    const Screen inRoom = inHead.transformed(roomFromHead);
    const ViewSpec v = computeViewSpec(inRoom, viewer.eyeInRoom(Eye::Left), Eye::Left);
    ASSERT_TRUE(v.visible);
    // The frustum is a property of eye and screen, both head-fixed: unchanged by the head pose.
    EXPECT_NEAR(v.left, ref.left, 1e-12);
    EXPECT_NEAR(v.right, ref.right, 1e-12);
    EXPECT_NEAR(v.bottom, ref.bottom, 1e-12);
    EXPECT_NEAR(v.top, ref.top, 1e-12);
    // A head-fixed point lands on the same spot of the screen, checked against the ground truth.
    const Vec3d p = roomFromHead.transformPoint(pointInHead);
    const Vec4d clip = v.clipFromEye * (v.eyeFromRoom * Vec4d(p, 1.0));
    gt::Wall raw{toGt(inRoom.lowerLeft), toGt(inRoom.lowerRight), toGt(inRoom.upperLeft), 1920, 2240};
    const gt::V3 eyeGt = gt::eyeInRoom(toGt(roomFromHead.position),
                                       gt::Q{roomFromHead.orientation.w, roomFromHead.orientation.x,
                                             roomFromHead.orientation.y, roomFromHead.orientation.z},
                                       toGt(eyes.leftEyeInHead));
    const gt::Hit hit = gt::hitWall(raw, eyeGt, toGt(p));
    EXPECT_NEAR((clip.x / clip.w + 1) / 2, static_cast<double>(hit.u), 1e-9);
    EXPECT_NEAR((clip.y / clip.w + 1) / 2, static_cast<double>(hit.v), 1e-9);
  }
}

TEST(Projection, EyeModelIpdRescalesAlongTheEyeAxis) {
  EyeModel e;
  e.leftEyeInHead = Vec3d(-0.03, 0.01, -0.02);
  e.rightEyeInHead = Vec3d(0.034, 0.012, -0.019);
  const EyeModel s = e.withIpd(0.07);
  EXPECT_NEAR(s.ipd(), 0.07, 1e-15);
  const Vec3d mid = 0.5 * (e.leftEyeInHead + e.rightEyeInHead);
  EXPECT_NEAR(glm::length(s.monoEyeInHead() - mid), 0.0, 1e-15);
  const Vec3d a0 = glm::normalize(e.rightEyeInHead - e.leftEyeInHead);
  const Vec3d a1 = glm::normalize(s.rightEyeInHead - s.leftEyeInHead);
  EXPECT_NEAR(glm::dot(a0, a1), 1.0, 1e-15);
}

}  // namespace
}  // namespace cavern
