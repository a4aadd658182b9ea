// Tests the keyboard-and-mouse head without a window: walking, turning, looking, crouching, in y-up and z-up rooms.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/frame/SimulatedHead.h"
#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

constexpr double TOL = 1e-9;

Vec3d viewDirection(const Pose& p) { return p.orientation * Vec3d(0.0, 0.0, -1.0); }

TEST(SimulatedHead, StandsStillWithoutInput) {
  const Pose start{Vec3d(0.0, 0.65, 0.3), Quatd(1, 0, 0, 0)};
  SimulatedHead h(start, UpAxis::PosY);
  h.update({}, 1.0);
  EXPECT_NEAR(glm::length(h.roomFromHead().position - start.position), 0.0, TOL);
  EXPECT_NEAR(glm::length(viewDirection(h.roomFromHead()) - Vec3d(0, 0, -1)), 0.0, TOL);
}

TEST(SimulatedHead, WalksWhereItFacesAndStrafesToItsRight) {
  SimulatedHead h(Pose{Vec3d(0.0, 0.65, 0.3), Quatd(1, 0, 0, 0)}, UpAxis::PosY);
  SimulatedHeadInput in;
  in.forward = 1.0;
  h.update(in, 0.5);  // 1.2 m/s for 0.5 s: 0.6 m along -z
  EXPECT_NEAR(h.roomFromHead().position.z, 0.3 - 0.6, TOL);
  EXPECT_NEAR(h.roomFromHead().position.y, 0.65, TOL);
  in = {};
  in.strafe = 1.0;
  in.run = true;
  h.update(in, 0.1);  // 3 m/s to the right (+x)
  EXPECT_NEAR(h.roomFromHead().position.x, 0.3, TOL);
  // Diagonal: no faster than straight.
  SimulatedHead d(Pose{}, UpAxis::PosY);
  in = {};
  in.forward = 1.0;
  in.strafe = 1.0;
  d.update(in, 1.0);
  EXPECT_NEAR(glm::length(d.roomFromHead().position), 1.2, TOL);
}

TEST(SimulatedHead, TurnsRightAndWalksTheNewWay) {
  SimulatedHead h(Pose{}, UpAxis::PosY);
  SimulatedHeadInput in;
  in.turn = 1.0;
  h.update(in, 1.0);  // 90 degrees right: now facing +x
  EXPECT_NEAR(glm::length(viewDirection(h.roomFromHead()) - Vec3d(1, 0, 0)), 0.0, 1e-12);
  in = {};
  in.forward = 1.0;
  h.update(in, 1.0);
  EXPECT_NEAR(h.roomFromHead().position.x, 1.2, TOL);
  EXPECT_NEAR(h.roomFromHead().position.z, 0.0, TOL);
  // The mouse turns too: 600 px at 0.15 deg/px = 90 degrees, back to -z.
  in = {};
  in.mouseDx = -600;
  h.update(in, 0.0);
  EXPECT_NEAR(glm::length(viewDirection(h.roomFromHead()) - Vec3d(0, 0, -1)), 0.0, 1e-12);
}

TEST(SimulatedHead, LooksUpWithoutTiltingTheWalkAndClampsThePitch) {
  SimulatedHead h(Pose{}, UpAxis::PosY);
  SimulatedHeadInput in;
  in.look = 1.0;
  h.update(in, 0.5);  // 30 degrees up
  const Vec3d f = viewDirection(h.roomFromHead());
  EXPECT_NEAR(f.y, std::sin(30.0 * M_PI / 180), 1e-12);
  in = {};
  in.forward = 1.0;
  h.update(in, 1.0);
  EXPECT_NEAR(h.roomFromHead().position.y, 0.0, TOL) << "walking stays horizontal";
  in = {};
  in.mouseDy = -10000;  // far up
  h.update(in, 0.0);
  EXPECT_NEAR(h.pitchDeg(), 80.0, 1e-9);
  // The head's x axis stays horizontal: no roll.
  EXPECT_NEAR((h.roomFromHead().orientation * Vec3d(1, 0, 0)).y, 0.0, 1e-12);
}

TEST(SimulatedHead, CrouchesSmoothlyAndStandsBackUp) {
  SimulatedHead h(Pose{Vec3d(0, 0.65, 0), Quatd(1, 0, 0, 0)}, UpAxis::PosY);
  SimulatedHeadInput in;
  in.crouch = true;
  h.update(in, 0.1);  // 2 m/s: 0.2 m down
  EXPECT_NEAR(h.roomFromHead().position.y, 0.45, TOL);
  h.update(in, 1.0);  // bottoms out at 0.5 m
  EXPECT_NEAR(h.roomFromHead().position.y, 0.15, TOL);
  h.update({}, 0.1);
  EXPECT_NEAR(h.roomFromHead().position.y, 0.35, TOL);
  SimulatedHeadInput reset;
  reset.reset = true;
  h.update(reset, 0.0);
  EXPECT_NEAR(h.roomFromHead().position.y, 0.65, TOL);
}

TEST(SimulatedHead, AZUpRoomWalksInItsHorizontalPlaneAndCrouchesAlongZ) {
  // Level head in a z-up room: head y = room +z; facing room +y.
  const Quatd level = rotationBetweenUpAxes(UpAxis::PosY, UpAxis::PosZ);
  SimulatedHead h(Pose{Vec3d(0, 0, 1.7), level}, UpAxis::PosZ);
  EXPECT_NEAR(h.pitchDeg(), 0.0, 1e-9);
  SimulatedHeadInput in;
  in.forward = 1.0;
  in.crouch = true;
  h.update(in, 0.25);
  const Pose p = h.roomFromHead();
  EXPECT_NEAR(p.position.z, 1.7 - 0.5, TOL);
  EXPECT_NEAR(std::hypot(p.position.x, p.position.y), 0.3, TOL);
  EXPECT_NEAR(glm::dot(viewDirection(p), Vec3d(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(viewDirection(p) - viewDirection(Pose{Vec3d(0), level})), 0.0, 1e-12);
}

TEST(SimulatedHead, KeepsTheStartHeadingAndIgnoresBadTimeSteps) {
  const Pose start{Vec3d(0.0), quatFromAxisAngle(Vec3d(0, 1, 0), 0.5)};
  SimulatedHead h(start, UpAxis::PosY);
  EXPECT_NEAR(h.yawDeg(), 0.5 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(glm::length(viewDirection(h.roomFromHead()) - viewDirection(start)), 0.0, 1e-12);
  SimulatedHeadInput in;
  in.forward = 1.0;
  h.update(in, -1.0);
  h.update(in, std::nan(""));
  EXPECT_EQ(h.roomFromHead().position, Vec3d(0.0));
}

}  // namespace
}  // namespace cavern
