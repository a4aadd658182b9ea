// Tests the navigation transform and the fly/walk/orbit modes against hand-worked motions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cavern/math/Quaternion.h"
#include "cavern/nav/Navigator.h"

namespace cavern {
namespace {

constexpr double PI = 3.14159265358979323846;

void expectNear(const Vec3d& a, const Vec3d& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Pose headAt(const Vec3d& p, double yawLeftRad = 0.0) { return Pose{p, quatFromAxisAngle(Vec3d(0, 1, 0), yawLeftRad)}; }

TEST(NavigationTransform, KnownPointsMatrixAndInverse) {
  NavigationTransform t;
  t.translation = Vec3d(1, 2, 3);
  t.yaw = PI / 2;  // scene +x turns to room -z (counter-clockwise seen from +y)
  t.scale = 2.0;
  expectNear(t.roomFromScenePoint(Vec3d(1, 0, 0)), Vec3d(1, 2, 1));
  expectNear(t.roomFromScenePoint(Vec3d(0, 1, 0)), Vec3d(1, 4, 3));
  for (const Vec3d p : {Vec3d(0.3, -7, 2), Vec3d(1e4, 3, -1e4)}) {
    expectNear(t.sceneFromRoomPoint(t.roomFromScenePoint(p)), p, 1e-9);
    const Vec4d m = t.roomFromScene() * Vec4d(p, 1.0);
    expectNear(Vec3d(m), t.roomFromScenePoint(p), 1e-9);
  }
  // A room pose in scene coordinates: position through the inverse, orientation turned back.
  const Pose s = t.sceneFromRoomPose(Pose{Vec3d(1, 2, 1), Quatd(1, 0, 0, 0)});
  expectNear(s.position, Vec3d(1, 0, 0));
  expectNear(s.orientation * Vec3d(1, 0, 0), Vec3d(0, 0, 1));
}

TEST(NavigationTransform, PivotsStayFixed) {
  NavigationTransform t;
  t.translation = Vec3d(0.5, 0, -1);
  t.yaw = 0.3;
  const Vec3d pivot(2, 1.7, -3);
  const Vec3d scenePoint = t.sceneFromRoomPoint(pivot);
  t.turnAbout(1.1, pivot);
  expectNear(t.roomFromScenePoint(scenePoint), pivot, 1e-12);
  t.scaleAbout(0.25, pivot);
  expectNear(t.roomFromScenePoint(scenePoint), pivot, 1e-12);
  EXPECT_DOUBLE_EQ(t.scale, 0.25);
  t.scaleAbout(-1.0, pivot);  // refused
  t.scaleAbout(std::numeric_limits<double>::quiet_NaN(), pivot);
  EXPECT_DOUBLE_EQ(t.scale, 0.25);
}

TEST(Navigator, FlyForwardAndTurn) {
  Navigator nav;
  NavigationInput forward;
  forward.travel = Vec3d(0, 0, -1);  // forward at full rate: 1.5 m/s
  for (int i = 0; i < 90; ++i) nav.update(1.0 / 90.0, forward, headAt(Vec3d(0, 1.7, 0)));
  // After 1 s the scene point 3 m ahead is 1.5 m ahead.
  expectNear(nav.transform().roomFromScenePoint(Vec3d(0, 1.7, -3)), Vec3d(0, 1.7, -1.5), 1e-12);

  // Turning left 30 degrees (0.5 s at 60 deg/s): a point straight ahead moves 30 degrees right.
  Navigator turn;
  NavigationInput left;
  left.turn = 1.0;
  turn.update(0.5, left, headAt(Vec3d(0, 0, 0)));
  expectNear(turn.transform().roomFromScenePoint(Vec3d(0, 0, -2)), Vec3d(2 * std::sin(PI / 6), 0, -2 * std::cos(PI / 6)));

  // Steering by the head: a head turned 90 degrees left flies along room -x.
  Navigator side;
  side.update(1.0, forward, headAt(Vec3d(0, 0, 0), PI / 2));
  expectNear(side.transform().translation, Vec3d(1.5, 0, 0), 1e-12);
  // Steering by the wand instead.
  Navigator wand;
  NavigationInput byWand = forward;
  byWand.steerByWand = true;
  byWand.roomFromWand = Pose{Vec3d(0.3, 1.2, -0.4), quatFromAxisAngle(Vec3d(1, 0, 0), PI / 2)};  // pointing up
  wand.update(1.0, byWand, headAt(Vec3d(0, 0, 0)));
  expectNear(wand.transform().translation, Vec3d(0, -1.5, 0), 1e-12);
}

TEST(Navigator, ZoomDoublesAboutTheHead) {
  Navigator nav;
  NavigationInput grow;
  grow.zoom = 1.0;
  const Vec3d head(0.2, 1.6, 0.1);
  const Vec3d headInScene = nav.transform().sceneFromRoomPoint(head);
  for (int i = 0; i < 100; ++i) nav.update(0.01, grow, headAt(head));
  EXPECT_NEAR(nav.transform().scale, 2.0, 1e-12);
  expectNear(nav.transform().roomFromScenePoint(headInScene), head, 1e-12);
}

// Ground planes at a fixed scene height y = h: the distance along a downward ray.
GroundQuery planeAt(double h) {
  return [h](const Vec3d& from, const Vec3d& dir) -> std::optional<double> {
    if (dir.y >= 0 || from.y < h) return std::nullopt;
    return (from.y - h) / -dir.y;
  };
}

TEST(Navigator, WalkStepsUpAndFallsUnderGravity) {
  NavigatorOptions o;  // floor at room y = 0, step 0.4 m, g = 9.81
  Navigator nav({}, o);
  nav.setMode(NavigationMode::Walk);
  const Pose head = headAt(Vec3d(0, 1.7, 0));
  // A platform 0.3 m above the floor is stepped onto at once: its top comes to the room floor.
  nav.update(1.0 / 90, {}, head, planeAt(0.3));
  EXPECT_NEAR(nav.transform().roomFromScenePoint(Vec3d(0, 0.3, 0)).y, 0.0, 1e-12);

  // A pit 2 m below the floor is fallen into with semi-implicit Euler steps: after n steps of dt
  // the fall is g dt^2 n (n + 1) / 2, and it stops exactly at the ground.
  Navigator fall({}, o);
  fall.setMode(NavigationMode::Walk);
  const double dt = 1.0 / 90;
  for (int n = 1; n <= 30; ++n) {
    fall.update(dt, {}, head, planeAt(-2.0));
    const double expected = std::min(o.gravity * dt * dt * n * (n + 1) / 2.0, 2.0);
    ASSERT_NEAR(fall.transform().translation.y, expected, 1e-12) << "step " << n;
  }
  for (int n = 0; n < 200; ++n) fall.update(dt, {}, head, planeAt(-2.0));
  EXPECT_NEAR(fall.transform().roomFromScenePoint(Vec3d(0, -2.0, 0)).y, 0.0, 1e-12);
  EXPECT_EQ(fall.fallSpeed(), 0.0);

  // Walking is level even when looking down: forward motion keeps the height.
  Navigator level({}, o);
  level.setMode(NavigationMode::Walk);
  NavigationInput forward;
  forward.travel = Vec3d(0, 0, -1);
  const Pose lookingDown{Vec3d(0, 1.7, 0), quatFromAxisAngle(Vec3d(1, 0, 0), -PI / 4)};
  level.update(1.0, forward, lookingDown, planeAt(0.0));
  expectNear(level.transform().translation, Vec3d(0, 0, 1.5), 1e-12);
}

TEST(Navigator, OrbitTurnsAboutTheCentre) {
  NavigatorOptions o;
  o.orbitCentreScene = Vec3d(0, 1, -2);
  Navigator nav({}, o);
  nav.setMode(NavigationMode::Orbit);
  NavigationInput in;
  in.turn = 1.0;
  const Pose head = headAt(Vec3d(0, 1.7, 0));
  nav.update(1.5, in, head);  // 90 degrees
  expectNear(nav.transform().roomFromScenePoint(o.orbitCentreScene), o.orbitCentreScene, 1e-12);
  // The scene point 1 m right of the centre is now 1 m towards the viewer... turned +90 degrees
  // about the vertical through the centre: (1, 0, 0) offset -> (0, 0, -1).
  expectNear(nav.transform().roomFromScenePoint(o.orbitCentreScene + Vec3d(1, 0, 0)), o.orbitCentreScene + Vec3d(0, 0, -1),
             1e-12);
}

TEST(Navigator, BadInputNeverMakesNaN) {
  Navigator nav;
  NavigationInput in;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  in.travel = Vec3d(nan, 1e300, -1);
  in.turn = nan;
  in.zoom = 1e300;
  nav.update(0.1, in, headAt(Vec3d(0, 1.7, 0)));
  EXPECT_TRUE(nav.transform().valid());
  // Travel z = -1 at 1.5 m/s for 0.1 s moves the scene 0.15 m; the zoom then scales that offset
  // about the head (z = 0) by the zoom factor.
  EXPECT_NEAR(nav.transform().translation.z, 0.15 * std::exp(0.1 * 0.6931471805599453), 1e-12);
  EXPECT_EQ(nav.transform().translation.x, 0.0);           // the NaN component is dropped
  nav.update(nan, in, headAt(Vec3d(0, 1.7, 0)));
  nav.update(0.1, in, headAt(Vec3d(nan, 0, 0)));
  EXPECT_TRUE(nav.transform().valid());
  // Non-finite rates are ignored; huge finite ones clamp to full rate (zoom 1e300 = full zoom).
  EXPECT_NEAR(nav.transform().scale, std::exp(0.1 * 0.6931471805599453), 1e-12);
}

}  // namespace
}  // namespace cavern
