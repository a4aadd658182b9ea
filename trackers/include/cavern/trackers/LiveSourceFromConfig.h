// Turns a display config's "tracking" section and viewer calibration into LiveSource options (header-only: for the CLI).
#pragma once

// Header-only on purpose: cavern_trackers never depends on cavern_display, so nothing in the
// trackers library includes this; the CLI (which links both) does. It only reads plain structs.

#include <string>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/display/TrackingConfig.h"
#include "cavern/display/Viewer.h"
#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/calibration/PointRegistration.h"

namespace cavern {

// The options a LiveSource gets from the config: every "tracking" field, the viewer's
// sensor_to_head and tracker_to_room; with calibration_points, tracker_to_room is derived from
// them instead (Horn, least squares; the fit's rms and largest residual are appended to `notes`).
// Throws InputError(configFile, the points' line, "/tracking/calibration_points", ...) when the
// points do not fix a transform.
inline LiveSourceOptions liveSourceOptionsFrom(const TrackingConfig& t, const TrackingCalibration& viewer,
                                               const std::string& configFile = "",
                                               std::vector<std::string>* notes = nullptr) {
  LiveSourceOptions o;
  o.body = t.body;
  o.calibration.unitScale = t.unitScale;
  o.calibration.axes = AxisRemap{t.axisFrom, t.axisSign};
  o.calibration.roomFromTracker = viewer.roomFromTracker;
  o.calibration.sensorFromHead = viewer.sensorFromHead;
  if (!t.calibrationPoints.empty()) {
    std::vector<PointPair> pairs;
    for (const TrackingConfig::PointPair& p : t.calibrationPoints)
      pairs.push_back({Vec3d(p.tracker[0], p.tracker[1], p.tracker[2]), Vec3d(p.room[0], p.room[1], p.room[2])});
    const PointRegistration r = registerPoints(pairs);
    if (!r.ok)
      throw InputError(configFile, t.calibrationPointsLine, "/tracking/calibration_points",
                       r.problem + "; give three or more measured points that span a plane");
    o.calibration.roomFromTracker = r.roomFromTracker;
    if (notes)
      notes->push_back("tracking: tracker_to_room fitted to " + std::to_string(pairs.size()) +
                       " calibration points, rms residual " + std::to_string(r.rmsError * 1e3) + " mm, largest " +
                       std::to_string(r.maxError * 1e3) + " mm");
  }
  o.roomHeadPositionIfAbsent = Vec3d(t.headPositionIfAbsent[0], t.headPositionIfAbsent[1], t.headPositionIfAbsent[2]);
  o.filter.enabled = t.filterEnabled;
  o.filter.orientation = {t.orientationFilter.minCutoffHz, t.orientationFilter.beta, t.orientationFilter.derivativeCutoffHz};
  o.filter.position = {t.positionFilter.minCutoffHz, t.positionFilter.beta, t.positionFilter.derivativeCutoffHz};
  o.prediction.model = t.model == TrackingConfig::Model::None               ? PredictionModel::None
                       : t.model == TrackingConfig::Model::ConstantVelocity ? PredictionModel::ConstantVelocity
                                                                            : PredictionModel::ConstantAcceleration;
  o.prediction.extraHorizon = t.extraHorizonS;
  o.prediction.maxHorizon = t.maxHorizonS;
  o.prediction.angularVelocityCutoff = t.angularVelocityCutoffHz;
  o.prediction.linearVelocityCutoff = t.linearVelocityCutoffHz;
  o.prediction.accelerationCutoff = t.accelerationCutoffHz;
  o.prediction.useMeasuredAngularVelocity = t.useGyro;
  o.prediction.compensateFilterLag = t.compensateFilterLag;
  o.prediction.maxLagCompensation = t.maxLagCompensationS;
  o.staleAge = t.staleAfterS;
  o.jumpDistance = t.jumpDistance;
  o.clock = t.clock == TrackingConfig::Clock::Auto   ? MeasurementClock::Auto
            : t.clock == TrackingConfig::Clock::Host ? MeasurementClock::Host
                                                     : MeasurementClock::Device;
  o.clockMapping.wrapPeriod = t.deviceClockWrapS;
  return o;
}

}  // namespace cavern
