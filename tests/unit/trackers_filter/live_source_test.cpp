// LiveSource: prediction to the asked host time, staleness and gaps, re-anchoring, rejects, clock mapping, threads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/LiveSource.h"
#include "unit/trackers/LongQuat.h"

namespace cavern {
namespace {

using cavern_test::LD;

// Constant linear velocity and constant body rate about one axis (exactly what CV predicts).
Pose motionAt(LD t) {
  const cavern_test::LQuat q = cavern_test::mul(cavern_test::normalized({0.95L, 0.05L, 0.3L, 0.0L}),
                                                cavern_test::axisAngle({0.1L, 1.0L, 0.2L}, 1.7L * t));
  return Pose{Vec3d(double(0.1L + 0.3L * t), double(1.6L - 0.05L * t), double(-0.2L + 0.2L * t)),
              Quatd(double(q.w), double(q.x), double(q.y), double(q.z))};
}

TrackerMeasurement measurementAt(double t, uint32_t body = 0) {
  TrackerMeasurement m;
  m.hostTime = t;
  m.arrivalTime = t + 0.002;
  m.body = body;
  m.hasPosition = m.hasOrientation = true;
  m.trackerFromSensor = motionAt(t);
  return m;
}

double angleBetween(const Quatd& a, const Quatd& b) {
  const Quatd d = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(Vec3d(d.x, d.y, d.z)), std::fabs(d.w));
}

LiveSourceOptions unfiltered() {
  LiveSourceOptions o;
  o.filter.enabled = false;
  o.clock = MeasurementClock::Host;
  return o;
}

TEST(LiveSource, NothingYetIsInvalid) {
  LiveSource s(unfiltered());
  const LivePoseSample p = s.sampleLive(1.0);
  EXPECT_FALSE(p.sample.valid);
  EXPECT_EQ(s.stats().samplesRead, 0u);
}

TEST(LiveSource, PredictsToTheAskedHostTime) {
  LiveSource s(unfiltered());
  for (int k = 0; k <= 100; ++k) s.push(measurementAt(10.0 + k * 0.01));
  const double at = 11.0 + 0.018;  // the display time: 18 ms after the newest measurement
  const LivePoseSample p = s.sampleLive(at);
  ASSERT_TRUE(p.sample.valid);
  EXPECT_FALSE(p.stale);
  EXPECT_NEAR(p.sample.age, 0.018, 1e-12);
  EXPECT_NEAR(p.horizon, 0.018, 1e-12);
  const Pose want = motionAt(at);
  EXPECT_LT(glm::length(p.sample.pose.position - want.position), 1e-12);
  EXPECT_LT(angleBetween(p.sample.pose.orientation, want.orientation), 1e-11);
  EXPECT_EQ(s.stats().samplesRead, 101u);
}

TEST(LiveSource, ExtraHorizonIsAdded) {
  LiveSourceOptions o = unfiltered();
  o.prediction.extraHorizon = 0.01;
  LiveSource s(o);
  for (int k = 0; k <= 50; ++k) s.push(measurementAt(k * 0.01));
  const LivePoseSample p = s.sampleLive(0.505);
  EXPECT_NEAR(p.horizon, 0.015, 1e-12);
  EXPECT_LT(glm::length(p.sample.pose.position - motionAt(0.515L).position), 1e-12);
}

TEST(LiveSource, StaleHoldsTheLastGoodPoseAndCountsTheGapOnce) {
  LiveSourceOptions o = unfiltered();
  o.staleAge = 0.1;
  LiveSource s(o);
  for (int k = 0; k <= 100; ++k) s.push(measurementAt(k * 0.01));
  EXPECT_FALSE(s.sampleLive(1.05).stale);
  const LivePoseSample a = s.sampleLive(1.2);
  EXPECT_TRUE(a.stale);
  EXPECT_TRUE(a.sample.valid);
  EXPECT_NEAR(a.sample.age, 0.2, 1e-12);
  EXPECT_EQ(a.horizon, 0.0);
  EXPECT_LT(glm::length(a.sample.pose.position - motionAt(1.0L).position), 1e-15);  // held, not extrapolated
  s.sampleLive(1.3);
  EXPECT_EQ(s.liveStats().staleGaps, 1u);
  EXPECT_NEAR(s.liveStats().currentGap, 0.3, 1e-12);
  // Measurements resume: the filter re-anchors, the gap is remembered.
  const uint64_t before = s.liveStats().reanchors;
  for (int k = 0; k < 10; ++k) s.push(measurementAt(1.4 + k * 0.01));
  const LivePoseSample b = s.sampleLive(1.49 + 0.01);
  EXPECT_FALSE(b.stale);
  EXPECT_EQ(s.liveStats().reanchors, before + 1);
  EXPECT_NEAR(s.liveStats().longestGap, 0.4, 1e-12);
  EXPECT_EQ(s.liveStats().staleGaps, 1u);
  EXPECT_LT(glm::length(b.sample.pose.position - motionAt(1.5L).position), 1e-12);
}

TEST(LiveSource, AGapWithoutSamplingIsCountedToo) {
  LiveSource s(unfiltered());
  s.push(measurementAt(0.0));
  s.push(measurementAt(0.5));
  s.sampleLive(0.5);
  EXPECT_EQ(s.liveStats().staleGaps, 1u);
  EXPECT_EQ(s.liveStats().reanchors, 1u);
}

TEST(LiveSource, DiscontinuityAndJumpReanchorTheFilter) {
  LiveSourceOptions o;
  o.clock = MeasurementClock::Host;
  LiveSource s(o);
  for (int k = 0; k < 50; ++k) s.push(measurementAt(k * 0.01));
  s.sampleLive(0.5);
  EXPECT_EQ(s.liveStats().reanchors, 0u);
  TrackerMeasurement m = measurementAt(0.5);
  m.discontinuity = 1;  // the device's reference frame jumped
  m.trackerFromSensor.orientation = quatFromAxisAngle(Vec3d(0, 1, 0), 2.0);
  s.push(m);
  const LivePoseSample p = s.sampleLive(0.5);
  EXPECT_EQ(s.liveStats().reanchors, 1u);
  // Re-anchored: the output is the new measurement, not a blend with the old orientation.
  EXPECT_LT(angleBetween(p.sample.pose.orientation, m.trackerFromSensor.orientation), 1e-12);
  TrackerMeasurement j = measurementAt(0.51);
  j.discontinuity = 1;
  j.trackerFromSensor.position += Vec3d(2.0, 0, 0);  // 2 m in 10 ms: a jump
  s.push(j);
  s.sampleLive(0.51);
  EXPECT_EQ(s.liveStats().reanchors, 2u);
}

TEST(LiveSource, RejectsAndIgnoresWhatItCannotUse) {
  LiveSource s(unfiltered());
  s.push(measurementAt(0.00));
  s.push(measurementAt(0.01, 3));  // another body
  TrackerMeasurement nanPos = measurementAt(0.02);
  nanPos.trackerFromSensor.position.y = std::nan("");
  s.push(nanPos);
  TrackerMeasurement zeroQ = measurementAt(0.03);
  zeroQ.trackerFromSensor.orientation = Quatd(0, 0, 0, 0);
  s.push(zeroQ);
  s.push(measurementAt(0.04));
  s.push(measurementAt(0.035));  // older than the newest
  TrackerMeasurement nothing = measurementAt(0.05);
  nothing.hasPosition = nothing.hasOrientation = false;
  s.push(nothing);
  s.reject("short packet");
  const LivePoseSample p = s.sampleLive(0.045);
  const LiveSourceStats st = s.liveStats();
  EXPECT_EQ(st.samplesRead, 2u);
  EXPECT_EQ(st.otherBodies, 1u);
  EXPECT_EQ(st.samplesRejected, 5u);
  EXPECT_EQ(s.stats().samplesRejected, 5u);
  EXPECT_TRUE(std::isfinite(p.sample.pose.position.y));
  EXPECT_LT(glm::length(p.sample.pose.position - motionAt(0.045L).position), 1e-12);
}

TEST(LiveSource, OrientationOnlySourcesSitAtTheConfiguredPosition) {
  LiveSourceOptions o = unfiltered();
  o.roomHeadPositionIfAbsent = Vec3d(0.0, 1.65, 0.3);
  LiveSource s(o);
  TrackerMeasurement m = measurementAt(0.0);
  m.hasPosition = false;
  s.push(m);
  const LivePoseSample p = s.sampleLive(0.0);
  EXPECT_EQ(p.sample.pose.position, Vec3d(0.0, 1.65, 0.3));
  EXPECT_LT(angleBetween(p.sample.pose.orientation, m.trackerFromSensor.orientation), 1e-15);
}

TEST(LiveSource, CalibrationTurnsAZUpMillimetreTrackerIntoTheRoom) {
  LiveSourceOptions o = unfiltered();
  o.calibration.unitScale = 0.001;
  o.calibration.axes = AxisRemap::zUpToYUp();
  o.calibration.roomFromTracker.position = Vec3d(0.0, -1.0, 0.0);  // tracker origin on the floor, 1 m below the room's
  LiveSource s(o);
  TrackerMeasurement m = measurementAt(0.0);
  m.trackerFromSensor = Pose{Vec3d(250.0, 1500.0, 1700.0), quatFromAxisAngle(Vec3d(0, 0, 1), 0.5)};  // yaw about z-up
  s.push(m);
  const LivePoseSample p = s.sampleLive(0.0);
  EXPECT_LT(glm::length(p.sample.pose.position - Vec3d(0.25, 0.7, -1.5)), 1e-15);
  EXPECT_LT(angleBetween(p.sample.pose.orientation, quatFromAxisAngle(Vec3d(0, 1, 0), 0.5)), 1e-15);
}

TEST(LiveSource, DeviceClockIsMappedAndItsLatencyCountsInTheHorizon) {
  LiveSourceOptions o = unfiltered();  // clock Host would ignore the device: use Auto
  o.clock = MeasurementClock::Auto;
  LiveSource s(o);
  // Device clock = host - 1000 s. Each report says it left 10 ms after its measurement and
  // arrives 3 ms (minimum) to 5 ms later.
  double last = 0.0;
  for (int k = 0; k <= 600; ++k) {
    const double host = 2000.0 + k / 60.0;
    TrackerMeasurement m = measurementAt(host);
    m.hostTime = host + 0.5;  // wrong on purpose: the device clock must win
    m.deviceTime = host - 1000.0;
    m.latency = 0.010;
    m.arrivalTime = host + 0.010 + 0.003 + 0.002 * (k % 3) / 2.0;
    s.push(m);
    last = host;
  }
  const double display = last + 0.030;
  const LivePoseSample p = s.sampleLive(display);
  // Mapped to the measurement time plus the 3 ms minimum transport delay (one-way clocks cannot
  // see it): age 27 ms.
  EXPECT_NEAR(p.sample.age, 0.027, 1e-6);
  EXPECT_NEAR(s.liveStats().clockOffset, 1000.003, 1e-6);
  EXPECT_NEAR(s.liveStats().latency, 0.010 + 0.002 / 2.0, 0.0015);
  EXPECT_LT(glm::length(p.sample.pose.position - motionAt(display - 0.003).position), 1e-6);
}

TEST(LiveSource, AMappingThatMovesBackDoesNotDropMeasurements) {
  // A 1 kHz device clock whose first reports are delayed 8 ms and later ones 1 ms: each better
  // minimum lowers the fitted offset and maps new device times before older ones.
  LiveSourceOptions o = unfiltered();
  o.clock = MeasurementClock::Device;
  LiveSource s(o);
  for (int k = 0; k < 3000; ++k) {
    const double host = 10.0 + k * 0.001;
    TrackerMeasurement m = measurementAt(host);
    m.deviceTime = host - 7.0;
    m.arrivalTime = host + (k < 1000 ? 0.008 : k < 2000 ? 0.004 : 0.001);
    s.push(m);
    if (k % 7 == 0) s.sampleLive(host);
  }
  TrackerMeasurement dup = measurementAt(12.999);
  dup.deviceTime = 12.999 - 7.0;  // the last device time again
  dup.arrivalTime = 13.0;
  s.push(dup);
  const LivePoseSample p = s.sampleLive(13.0);
  EXPECT_EQ(s.liveStats().samplesRead, 3000u);
  EXPECT_EQ(s.liveStats().samplesRejected, 1u);
  EXPECT_NEAR(s.liveStats().clockOffset, 7.001, 1e-9);
  EXPECT_NEAR(p.sample.age, 0.001 - 0.001, 1e-6);  // mapped onto measurement + 1 ms minimum delay
}

TEST(LiveSource, FilterQuietensJitterAtRest) {
  LiveSourceOptions o;
  o.clock = MeasurementClock::Host;
  o.prediction.model = PredictionModel::None;
  LiveSource s(o);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.0005);  // 0.5 mm per axis
  double sumIn = 0.0, sumOut = 0.0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    TrackerMeasurement m = measurementAt(k * 0.01);
    const Vec3d e(noise(rng), noise(rng), noise(rng));
    m.trackerFromSensor = Pose{Vec3d(0.0, 1.6, 0.0) + e, Quatd(1, 0, 0, 0)};
    s.push(m);
    const LivePoseSample p = s.sampleLive(k * 0.01);
    if (k > 200) {
      sumIn += glm::dot(e, e);
      const Vec3d d = p.sample.pose.position - Vec3d(0.0, 1.6, 0.0);
      sumOut += glm::dot(d, d);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sumOut / n), 0.6 * std::sqrt(sumIn / n));
}

TEST(LiveSource, DriverThreadPushesWhileTheRenderThreadSamples) {
  LiveSource s(unfiltered());
  constexpr int N = 20000;
  std::thread driver([&] {
    for (int k = 0; k < N; ++k) s.push(measurementAt(k * 0.001));
  });
  for (int i = 0; i < 2000; ++i) {
    const LivePoseSample p = s.sampleLive(20.0);
    if (p.sample.valid) {
      ASSERT_TRUE(std::isfinite(p.sample.pose.position.x));
    }
  }
  driver.join();
  s.sampleLive(20.0);
  const LiveSourceStats st = s.liveStats();
  EXPECT_EQ(st.samplesRead + st.dropped, uint64_t(N));
  EXPECT_EQ(st.samplesRejected, 0u);
}

}  // namespace
}  // namespace cavern
