// The config-to-LiveSource conversion: every field carried over, defaults agreeing, calibration points fitted.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/LiveSourceFromConfig.h"

namespace cavern {
namespace {

TEST(LiveSourceFromConfig, TheConfigDefaultsAreTheSourceDefaults) {
  const LiveSourceOptions d;
  const LiveSourceOptions c = liveSourceOptionsFrom(TrackingConfig{}, TrackingCalibration{});
  EXPECT_EQ(c.filter.enabled, d.filter.enabled);
  for (auto [a, b] : {std::pair{c.filter.orientation, d.filter.orientation}, std::pair{c.filter.position, d.filter.position}}) {
    EXPECT_EQ(a.minCutoff, b.minCutoff);
    EXPECT_EQ(a.beta, b.beta);
    EXPECT_EQ(a.derivativeCutoff, b.derivativeCutoff);
  }
  EXPECT_EQ(c.prediction.model, d.prediction.model);
  EXPECT_EQ(c.prediction.extraHorizon, d.prediction.extraHorizon);
  EXPECT_EQ(c.prediction.maxHorizon, d.prediction.maxHorizon);
  EXPECT_EQ(c.prediction.angularVelocityCutoff, d.prediction.angularVelocityCutoff);
  EXPECT_EQ(c.prediction.linearVelocityCutoff, d.prediction.linearVelocityCutoff);
  EXPECT_EQ(c.prediction.accelerationCutoff, d.prediction.accelerationCutoff);
  EXPECT_EQ(c.prediction.compensateFilterLag, d.prediction.compensateFilterLag);
  EXPECT_EQ(c.prediction.maxLagCompensation, d.prediction.maxLagCompensation);
  EXPECT_EQ(c.staleAge, d.staleAge);
  EXPECT_EQ(c.jumpDistance, d.jumpDistance);
  EXPECT_EQ(c.roomHeadPositionIfAbsent, d.roomHeadPositionIfAbsent);
  EXPECT_EQ(c.clock, d.clock);
  EXPECT_EQ(c.clockMapping.wrapPeriod, d.clockMapping.wrapPeriod);
}

TEST(LiveSourceFromConfig, FieldsAndViewerCalibrationCarryOver) {
  TrackingConfig t;
  t.body = 4;
  t.unitScale = 0.01;
  t.axisFrom = {0, 2, 1};
  t.axisSign = {1, 1, -1};
  t.model = TrackingConfig::Model::ConstantAcceleration;
  t.clock = TrackingConfig::Clock::Device;
  t.deviceClockWrapS = 86400;
  TrackingCalibration v;
  v.roomFromTracker.position = Vec3d(0, -1, 0);
  v.sensorFromHead.position = Vec3d(0, -0.1, 0.05);
  const LiveSourceOptions o = liveSourceOptionsFrom(t, v);
  EXPECT_EQ(o.body, 4u);
  EXPECT_EQ(o.calibration.unitScale, 0.01);
  EXPECT_EQ(o.calibration.axes.name(), "x,z,-y");
  EXPECT_EQ(o.calibration.roomFromTracker.position, Vec3d(0, -1, 0));
  EXPECT_EQ(o.calibration.sensorFromHead.position, Vec3d(0, -0.1, 0.05));
  EXPECT_EQ(o.prediction.model, PredictionModel::ConstantAcceleration);
  EXPECT_EQ(o.clock, MeasurementClock::Device);
  EXPECT_EQ(o.clockMapping.wrapPeriod, 86400.0);
}

TEST(LiveSourceFromConfig, CalibrationPointsReplaceTrackerToRoom) {
  // Truth: the tracker frame turned 90 degrees about y and 2 m along x.
  const Pose truth{Vec3d(2, 0, 0), quatFromAxisAngle(Vec3d(0, 1, 0), M_PI / 2)};
  TrackingConfig t;
  for (const Vec3d& p : {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)}) {
    const Vec3d r = truth.transformPoint(p);
    t.calibrationPoints.push_back({{p.x, p.y, p.z}, {r.x, r.y, r.z}});
  }
  std::vector<std::string> notes;
  const LiveSourceOptions o = liveSourceOptionsFrom(t, TrackingCalibration{}, "site.json", &notes);
  EXPECT_LT(glm::length(o.calibration.roomFromTracker.position - truth.position), 1e-12);
  EXPECT_NEAR(std::fabs(glm::dot(o.calibration.roomFromTracker.orientation, truth.orientation)), 1.0, 1e-12);
  ASSERT_EQ(notes.size(), 1u);
  t.calibrationPoints = {{{0, 0, 0}, {0, 0, 0}}, {{1, 1, 1}, {1, 0, 0}}, {{2, 2, 2}, {0, 1, 0}}};
  t.calibrationPointsLine = 17;
  try {
    liveSourceOptionsFrom(t, TrackingCalibration{}, "site.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "site.json");
    EXPECT_EQ(e.line(), 17);
    EXPECT_EQ(e.path(), "/tracking/calibration_points");
  }
}

}  // namespace
}  // namespace cavern
