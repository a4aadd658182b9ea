// Scene motion from a 6-DoF navigation device: axes in [-1, 1] integrated into the scene's pose in the room.
#pragma once

#include "cavern/math/Pose.h"
#include "cavern/trackers/Measurement.h"

namespace cavern::hid {

// Rate control, as 3Dconnexion devices are meant to be used: a deflection moves the scene at a
// speed proportional to it. The device's HID axes are mapped to room axes by roomFromDeviceAxes
// (default: HID x right -> room +X, y towards the user -> room +Z, z down -> room -Y, for a Y-up room
// whose -Z faces the front wall; a site with other conventions passes its own).
class SixDofNavigation {
public:
  struct Options {
    double metresPerSecond = 1.0;   // at full deflection
    double radiansPerSecond = 1.0;  // at full deflection
    double deadZone = 0.02;         // deflections below this (per axis) are ignored
    Mat3d roomFromDeviceAxes = Mat3d(Vec3d(1, 0, 0), Vec3d(0, 0, 1), Vec3d(0, -1, 0));  // columns
  };
  SixDofNavigation() : SixDofNavigation(Options{}) {}
  explicit SixDofNavigation(Options o) : mOptions(o) {}

  // Moves the scene by the device deflection held for dt seconds: the user pushes the cap towards
  // where they want to go, so the scene moves the other way; rotations turn the scene about the
  // room origin by the opposite rotation. Measurements with fewer than 6 axes are ignored.
  void apply(const TrackerMeasurement& m, double dt) noexcept;
  const Pose& roomFromScene() const noexcept { return mRoomFromScene; }
  void setRoomFromScene(const Pose& p) noexcept { mRoomFromScene = p; }

private:
  Options mOptions;
  Pose mRoomFromScene;
};

}  // namespace cavern::hid
