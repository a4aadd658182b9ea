// Keyboard-and-mouse head motion in the room's horizontal plane, with turning, looking and crouching.
#include "cavern/frame/SimulatedHead.h"

#include <algorithm>
#include <cmath>

#include "cavern/math/Quaternion.h"

namespace cavern {

namespace {
constexpr double DEG = 0.017453292519943295;
}

SimulatedHead::SimulatedHead(const Pose& start, UpAxis up, SimulatedHeadOptions options)
    : mOptions(options), mRoomFromLevel(rotationBetweenUpAxes(UpAxis::PosY, up)), mUp(upVector(up)), mStart(start),
      mStanding(start.position) {
  // Heading and pitch of the start pose's view direction in the level frame.
  const Vec3d f = glm::conjugate(mRoomFromLevel) * (start.orientation * Vec3d(0.0, 0.0, -1.0));
  const double horizontal = std::sqrt(f.x * f.x + f.z * f.z);
  mYaw = horizontal > 1e-12 ? std::atan2(-f.x, -f.z) : 0.0;
  mPitch = std::atan2(f.y, horizontal);
  const double maxPitch = mOptions.maxPitchDeg * DEG;
  mPitch = std::clamp(mPitch, -maxPitch, maxPitch);
  mStartYaw = mYaw;
  mStartPitch = mPitch;
}

void SimulatedHead::update(const SimulatedHeadInput& in, double dt) {
  if (in.reset) {
    mStanding = mStart.position;
    mYaw = mStartYaw;
    mPitch = mStartPitch;
    mCrouch = 0.0;
    return;
  }
  if (!(dt >= 0.0) || !std::isfinite(dt)) return;
  const auto axis = [](double v) { return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0; };
  const auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
  mYaw -= (axis(in.turn) * mOptions.turnRate * dt + finite(in.mouseDx) * mOptions.mouseDegPerPixel) * DEG;
  mYaw = std::remainder(mYaw, 2.0 * 3.141592653589793);
  const double maxPitch = mOptions.maxPitchDeg * DEG;
  mPitch += (axis(in.look) * mOptions.lookRate * dt - finite(in.mouseDy) * mOptions.mouseDegPerPixel) * DEG;
  mPitch = std::clamp(mPitch, -maxPitch, maxPitch);

  // Walk in the horizontal plane, along the heading (not the pitch).
  const double speed = mOptions.walkSpeed * (in.run ? mOptions.runFactor : 1.0);
  const Vec3d forwardLevel(-std::sin(mYaw), 0.0, -std::cos(mYaw));
  const Vec3d rightLevel(std::cos(mYaw), 0.0, -std::sin(mYaw));
  Vec3d move = axis(in.forward) * forwardLevel + axis(in.strafe) * rightLevel;
  const double len = glm::length(move);
  if (len > 1.0) move /= len;  // diagonal walking is no faster
  mStanding += mRoomFromLevel * (move * (speed * dt));

  const double target = in.crouch ? mOptions.crouchDepth : 0.0;
  const double step = mOptions.crouchSpeed * dt;
  mCrouch = mCrouch < target ? std::min(target, mCrouch + step) : std::max(target, mCrouch - step);
}

Pose SimulatedHead::roomFromHead() const noexcept {
  const Quatd yaw = quatFromAxisAngle(Vec3d(0.0, 1.0, 0.0), mYaw);
  const Quatd pitch = quatFromAxisAngle(Vec3d(1.0, 0.0, 0.0), mPitch);
  Pose p;
  p.orientation = glm::normalize(mRoomFromLevel * yaw * pitch);
  p.position = mStanding - mCrouch * mUp;
  return p;
}

}  // namespace cavern
