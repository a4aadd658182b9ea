// Tracking options of a display: filtering, prediction, staleness and tracker calibration beyond the viewer's poses.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cavern/display/ConfigSection.h"

namespace cavern {

// The root "tracking" section of a display config (absent: the defaults below). Every field is
// optional. Lengths are in the file's "units" (converted to metres at load); times in the names'
// units; speeds in beta are per metre or radian per second whatever "units" says. The viewer's
// "sensor_to_head" and "tracker_to_room" poses stay in "viewer"; this section adds:
//
//   "tracking": {
//     "body": 0,                     whole number >= 0: the body / sensor id to follow
//     "unit_scale": 1,               number > 0: multiplies tracker positions (already in metres
//                                    from the driver) for sources in an unexpected unit
//     "axes": "z-up",                the tracker's axes: "identity" (y up, right-handed), "z-up"
//                                    (right-handed z up: x right, y forward), "left-y-up" (Unity),
//                                    "left-z-up" (Unreal), or three signed axis names "x,z,-y"
//                                    (target x, y, z from these source axes)
//     "calibration_points": [        optional, >= 3 non-collinear pairs: derive "tracker_to_room"
//       {"tracker": [x,y,z], "room": [x,y,z]}, ...]     from measured points (least squares);
//                                    lengths. Replaces the viewer's "tracker_to_room".
//     "filter": {                    One Euro (Casiez et al. 2012)
//       "enabled": true,
//       "orientation": {"min_cutoff_hz": 1, "beta": 20, "derivative_cutoff_hz": 4},   beta: Hz per rad/s
//       "position": {"min_cutoff_hz": 1, "beta": 200, "derivative_cutoff_hz": 4}      beta: Hz per m/s
//     },                             cutoffs > 0, beta >= 0
//     "prediction": {
//       "model": "constant_velocity",    "none", "constant_velocity" or "constant_acceleration"
//       "extra_horizon_ms": 0,           >= 0: display latency beyond the frame time, added to every horizon
//       "max_horizon_ms": 100,           > 0: longer horizons are clamped
//       "angular_velocity_cutoff_hz": 25, "linear_velocity_cutoff_hz": 25, "acceleration_cutoff_hz": 5,   > 0
//       "use_gyro": true,                trust a device's measured angular velocity
//       "compensate_filter_lag": true,   also predict over the filter's own lag ...
//       "max_lag_compensation_ms": 30    ... up to this much (>= 0)
//     },
//     "stale_after_ms": 100,         > 0: a newest measurement older than this is stale (the last
//                                    good pose is held and the gap reported)
//     "jump_distance": 0.5,          length > 0: a position step this large re-anchors the filter
//     "head_position_if_absent": [0, 1.7, 0],   length: orientation-only trackers' head position (room)
//     "clock": "auto",               "auto" (device time stamps when sent), "host" or "device"
//     "device_clock_wrap_s": 0       >= 0: the device clock's wrap period (0: none; a 32-bit us
//                                    counter: 4294.967296)
//   }
//
// The defaults are the ones tuned in docs/bench/prediction (they equal LiveSourceOptions' own).
struct TrackingConfig {
  bool given = false;  // the config had a "tracking" section

  struct OneEuro {
    double minCutoffHz = 1.0;
    double beta = 0.0;
    double derivativeCutoffHz = 4.0;
  };
  enum class Model { None, ConstantVelocity, ConstantAcceleration };
  enum class Clock { Auto, Host, Device };
  struct PointPair {
    std::array<double, 3> tracker{0, 0, 0};  // metres
    std::array<double, 3> room{0, 0, 0};     // metres
  };

  uint32_t body = 0;
  double unitScale = 1.0;
  std::array<int, 3> axisFrom{0, 1, 2};  // target axis i = axisSign[i] * source axis axisFrom[i]
  std::array<int, 3> axisSign{1, 1, 1};
  std::string axesName = "identity";     // as written (for messages and logs)
  std::vector<PointPair> calibrationPoints;
  int calibrationPointsLine = 0;         // where they were given (for errors found when solving)

  bool filterEnabled = true;
  OneEuro orientationFilter{1.0, 20.0, 4.0};
  OneEuro positionFilter{1.0, 200.0, 4.0};

  Model model = Model::ConstantVelocity;
  double extraHorizonS = 0.0;
  double maxHorizonS = 0.1;
  double angularVelocityCutoffHz = 25.0;
  double linearVelocityCutoffHz = 25.0;
  double accelerationCutoffHz = 5.0;
  bool useGyro = true;
  bool compensateFilterLag = true;
  double maxLagCompensationS = 0.03;

  double staleAfterS = 0.1;
  double jumpDistance = 0.5;  // metres
  std::array<double, 3> headPositionIfAbsent{0.0, 1.7, 0.0};  // metres, room
  Clock clock = Clock::Auto;
  double deviceClockWrapS = 0.0;
};

// Reads the "tracking" section; throws InputError naming file, line and field on any error.
TrackingConfig readTrackingSection(const JsonValue& section, const ConfigSectionContext& where);

}  // namespace cavern
