// One decoded tracker measurement, timed on the host clock: what every driver hands on to a live pose source.
#pragma once

#include <cstdint>
#include <limits>

#include "cavern/math/Pose.h"

namespace cavern {

// Drivers (HID, USB, network) decode reports into measurements; the live source (clock mapping,
// calibration, filtering, prediction, staleness) turns them into head poses. Lengths in metres,
// converted from the protocol's documented unit by the driver; frames as the device defines them
// (the calibration maps tracker frame -> room frame, including axis remaps and handedness).
struct TrackerMeasurement {
  static constexpr double NONE = std::numeric_limits<double>::quiet_NaN();

  double hostTime = 0.0;     // seconds on the host monotonic clock (hostSeconds()) the measurement refers to
  double arrivalTime = 0.0;  // seconds on the host monotonic clock when the report arrived
  double deviceTime = NONE;  // the device's own time stamp (seconds on its clock), NaN if it sends none
  double latency = NONE;     // device-reported delay from measurement to sending (seconds), NaN if none
  uint32_t body = 0;         // body / sensor id within the source (DTrack body id, VRPN sensor, ...)
  bool hasPosition = false;
  bool hasOrientation = false;
  Pose trackerFromSensor;    // the sensor's pose in the tracker frame (unit quaternion, finite)
  bool hasAngularVelocity = false;
  Vec3d angularVelocity{0.0};  // rad/s, in the sensor frame
  uint32_t discontinuity = 0;  // changes whenever the device's reference frame jumped (re-anchor filters)
  uint32_t buttons = 0;        // bit i = button i pressed (flystick, SpaceMouse)
  float axes[6] = {0, 0, 0, 0, 0, 0};  // joystick / 6-DoF axes in [-1, 1] (flystick: 2, SpaceMouse: 6)
  int axisCount = 0;
};

// Where a driver puts its measurements (called on the driver's thread; implementations lock).
class MeasurementSink {
public:
  virtual ~MeasurementSink() = default;
  virtual void push(const TrackerMeasurement& m) = 0;
  // A report that could not be used: counted, never turned into a pose. `why` is short and fixed.
  virtual void reject(const char* why) = 0;
};

// Seconds on the host's monotonic clock (std::chrono::steady_clock), the clock every pose is timed on.
double hostSeconds() noexcept;

}  // namespace cavern
