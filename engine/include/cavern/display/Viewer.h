// A Viewer: the tracked head pose plus the eye positions in head coordinates.
#pragma once

#include <vector>

#include "cavern/display/Eye.h"
#include "cavern/math/Pose.h"

namespace cavern {

// Head frame: x to the right ear, y up, z backwards (the viewer looks along -z), origin between
// the eyes. The head pose is roomFromHead.
struct EyeModel {
  Vec3d leftEyeInHead{-0.0315, 0, 0};   // metres, head frame
  Vec3d rightEyeInHead{0.0315, 0, 0};   // metres, head frame
  bool stereo = true;                   // false: one mono eye at the midpoint

  // Eye positions rescaled about their midpoint along their own axis to the given IPD (metres).
  EyeModel withIpd(double ipd) const noexcept;
  double ipd() const noexcept;
  Vec3d monoEyeInHead() const noexcept { return 0.5 * (leftEyeInHead + rightEyeInHead); }
  Vec3d eyeInHead(Eye e) const noexcept {
    return e == Eye::Left ? leftEyeInHead : e == Eye::Right ? rightEyeInHead : monoEyeInHead();
  }
  // The eyes rendered: {Left, Right} in stereo, {Mono} otherwise.
  std::vector<Eye> eyes() const { return stereo ? std::vector<Eye>{Eye::Left, Eye::Right} : std::vector<Eye>{Eye::Mono}; }
};

// How a tracker's sensor pose becomes the head pose:
//   roomFromHead = roomFromTracker * trackerFromSensor * sensorFromHead.
struct TrackingCalibration {
  Pose roomFromTracker;  // tracker frame in the room frame
  Pose sensorFromHead;   // head frame in the sensor frame (the sensor-to-head offset)

  Pose headPoseFromSensor(const Pose& trackerFromSensor) const noexcept {
    return roomFromTracker * trackerFromSensor * sensorFromHead;
  }
};

struct Viewer {
  Pose roomFromHead;  // head pose in the room frame
  EyeModel eyes;

  Vec3d eyeInRoom(Eye e) const noexcept { return roomFromHead.transformPoint(eyes.eyeInHead(e)); }
};

}  // namespace cavern
