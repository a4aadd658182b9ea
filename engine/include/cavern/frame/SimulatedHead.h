// A head moved by keyboard and mouse when no tracker is attached: walk, turn, look up and down, crouch.
#pragma once

#include "cavern/math/Pose.h"
#include "cavern/math/UpAxis.h"

namespace cavern {

// What the user asks for this frame; axes in [-1, 1] (the CLI maps keys: W/S forward, A/D
// strafe, arrows or Q/E turn, arrows up/down look, C crouch, Shift run).
struct SimulatedHeadInput {
  double forward = 0.0;  // +1: walk where the head faces (horizontally)
  double strafe = 0.0;   // +1: step to the head's right
  double turn = 0.0;     // +1: turn right (clockwise seen from above)
  double look = 0.0;     // +1: look up
  double mouseDx = 0.0;  // pixels, +: turn right
  double mouseDy = 0.0;  // pixels, +: look down (window y grows downwards)
  bool crouch = false;   // held: the eyes sink by crouchDepth
  bool run = false;      // held: runFactor times faster
  bool reset = false;    // back to the start pose
};

struct SimulatedHeadOptions {
  double walkSpeed = 1.2;       // metres per second
  double runFactor = 2.5;
  double turnRate = 90.0;       // degrees per second
  double lookRate = 60.0;       // degrees per second
  double mouseDegPerPixel = 0.15;
  double maxPitchDeg = 80.0;
  double crouchDepth = 0.5;     // metres the eyes sink when crouched
  double crouchSpeed = 2.0;     // metres per second going down or up
};

// Head frame as everywhere (x right, y up, looking along -z). The head stays level (no roll):
// roomFromHead = roomFromLevel * yaw about y * pitch about x, where roomFromLevel turns +y to the
// room's up axis. The start pose's heading and pitch are kept, its roll is dropped.
class SimulatedHead {
public:
  SimulatedHead(const Pose& start, UpAxis up, SimulatedHeadOptions options = {});

  // Advances by dt seconds (negative or non-finite dt: nothing happens).
  void update(const SimulatedHeadInput& input, double dt);

  Pose roomFromHead() const noexcept;
  double yawDeg() const noexcept { return mYaw * 57.29577951308232; }
  double pitchDeg() const noexcept { return mPitch * 57.29577951308232; }
  double crouch() const noexcept { return mCrouch; }  // metres currently sunk

private:
  SimulatedHeadOptions mOptions;
  Quatd mRoomFromLevel;   // +y -> the room's up axis
  Vec3d mUp;              // room frame, unit
  Pose mStart;
  Vec3d mStanding;        // head position when standing, room frame, metres
  double mYaw = 0.0;      // radians about the level frame's y, + turns left
  double mPitch = 0.0;    // radians about x, + looks up
  double mCrouch = 0.0;   // metres
  double mStartYaw = 0.0, mStartPitch = 0.0;
};

}  // namespace cavern
