// Tracker-to-room calibration: unit scale, axis remap (incl. left-handed sources), room and head offsets.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "cavern/math/Pose.h"

namespace cavern {

// A signed permutation of the three axes: target axis i = sign[i] * source axis from[i].
// Applied as a change of basis M to both the tracker frame and the sensor frames it reports
// (a left-handed source reports left-handed bodies): p' = M p, R' = M R M^T. With det M = -1
// (a mirror: left-handed sources such as Unity's y-up or Unreal's z-up) the result is a proper
// right-handed rotation again. Identity: from = {0, 1, 2}, sign = {+1, +1, +1}.
struct AxisRemap {
  std::array<int, 3> from{0, 1, 2};   // source axis index (0 x, 1 y, 2 z) feeding target axis i
  std::array<int, 3> sign{1, 1, 1};   // +1 or -1

  // Right-handed z-up (x right, y forward, z up; DTrack's and OptiTrack's z-up setting) to
  // cavern's y-up convention (x right, y up, z backwards): x' = x, y' = z, z' = -y.
  static AxisRemap zUpToYUp() noexcept { return AxisRemap{{0, 2, 1}, {1, 1, -1}}; }
  // Left-handed y-up (Unity: x right, y up, z forward) to right-handed y-up: z' = -z.
  static AxisRemap leftHandedYUp() noexcept { return AxisRemap{{0, 1, 2}, {1, 1, -1}}; }
  // Left-handed z-up (Unreal: x forward, y right, z up) to y-up right-handed: x' = y, y' = z, z' = -x.
  static AxisRemap leftHandedZUp() noexcept { return AxisRemap{{1, 2, 0}, {1, 1, -1}}; }

  bool valid() const noexcept;       // a permutation of {0,1,2}, signs +-1
  bool mirrors() const noexcept;     // det M = -1
  Mat3d matrix() const noexcept;     // M (column-major glm)
  Vec3d apply(const Vec3d& v) const noexcept;   // M v
  Quatd apply(const Quatd& q) const noexcept;   // the rotation M R(q) M^T as a unit quaternion
  // Parses "x,y,z"-style specs: three signed axis names, e.g. "x,z,-y" (= zUpToYUp), or the
  // names "identity", "z-up", "left-y-up", "left-z-up". Empty on anything else.
  static std::optional<AxisRemap> parse(std::string_view spec) noexcept;
  std::string name() const;          // "x,z,-y"
};

// Everything that turns a driver's trackerFromSensor into the viewer's roomFromHead:
//   roomFromHead = roomFromTracker * remap(scale(trackerFromSensor)) * sensorFromHead
// unitScale multiplies the reported position first (drivers already convert to metres; this is
// for sources in an unexpected unit), then the axis remap, then the tracker frame's pose in the
// room. sensorFromHead places the head frame (x right ear, y up, z backwards, origin between the
// eyes) in the (remapped) sensor frame: the marker target's offset from the eyes.
struct TrackerCalibration {
  double unitScale = 1.0;
  AxisRemap axes;
  Pose roomFromTracker;
  Pose sensorFromHead;

  Pose roomFromSensor(const Pose& trackerFromSensor) const noexcept;
  Pose roomFromHead(const Pose& trackerFromSensor) const noexcept;
  // A sensor-frame angular velocity (rad/s) expressed in the remapped sensor frame, then in the
  // head frame (what the prediction integrates).
  Vec3d headAngularVelocity(const Vec3d& sensorAngularVelocity) const noexcept;
};

}  // namespace cavern
