// End to end: scripted HID device -> driver -> LiveSource (the lead's live pose source) -> head pose at host time.
#include <gtest/gtest.h>

#include <cmath>

#include "HidExamples.h"
#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/RiftDriver.h"

namespace cavern::hid {
namespace {

// The head's yaw about room +Z from where its nose (+Y) points, rad.
double noseAngle(const Quatd& q) {
  const Vec3d nose = q * Vec3d(0, 1, 0);
  return std::atan2(-nose.x, nose.y);
}

LiveSourceOptions plainOptions(double& clock) {
  LiveSourceOptions o;
  o.name = "hid test";
  o.clock = MeasurementClock::Host;
  o.filter.enabled = false;
  o.now = [&clock] { return clock; };
  return o;
}

TEST(HidLiveSource, AndroidReportsBecomeHeadPosesAndReconnectReanchors) {
  const auto ex = test::androidExampleInput();
  auto bad = ex;
  bad[1] = 0x00;
  bad[2] = 0x80;  // "no data"
  ScriptedDevice d = test::androidDevice({ScriptedEvent::report(ex), ScriptedEvent::report(ex),
                                          ScriptedEvent::report(bad), ScriptedEvent::gone()});
  d.replugAfterEnumerations = 0;
  d.eventsAfterReplug = {ScriptedEvent::report(ex)};
  ScriptedHidBackend backend;
  backend.plug(d);

  double clock = 100.0;
  LiveSourceOptions o = plainOptions(clock);
  o.prediction.model = PredictionModel::None;
  LiveSource live(o);
  HidSelector sel;
  sel.serial = "HT-0001";
  HidTrackerSession session(backend, sel, std::make_unique<AndroidHeadTrackerDriver>(), live, {});
  for (int i = 0; i < 6; ++i) {
    session.poll(clock);
    clock += 0.02;
  }
  clock -= 0.02;
  EXPECT_EQ(session.stats().opens, 2u);
  const LivePoseSample s = live.sampleLive(clock);
  ASSERT_TRUE(s.sample.valid);
  EXPECT_FALSE(s.stale);
  EXPECT_NEAR(noseAngle(s.sample.pose.orientation), 1.570844, 1e-5);  // documented: 90.003 deg left
  const LiveSourceStats st = live.liveStats();
  EXPECT_EQ(st.samplesRead, 3u);
  EXPECT_EQ(st.samplesRejected, 1u);
  EXPECT_GE(st.reanchors, 1u);  // the reconnect changed the discontinuity epoch
}

TEST(HidLiveSource, MeasuredAngularVelocityPredictsAhead) {
  // 50 Hz reports of a head turning at 1.000031 rad/s about +Z, the angle following the rate.
  std::deque<ScriptedEvent> ev;
  for (int i = 0; i < 50; ++i) {
    auto r = test::androidExampleInput();
    const double angle = 0.5 + 1.000031 * 0.02 * i;  // rad
    const int16_t counts = int16_t(std::lround(angle * 32767 / 3.141592653589793));
    r[5] = uint8_t(counts & 0xFF);
    r[6] = uint8_t(uint16_t(counts) >> 8);
    ev.push_back(ScriptedEvent::report(r));
  }
  ScriptedHidBackend backend;
  backend.plug(test::androidDevice(std::move(ev)));
  double clock = 5.0;
  LiveSourceOptions o = plainOptions(clock);
  o.prediction.model = PredictionModel::ConstantVelocity;
  o.prediction.compensateFilterLag = false;
  LiveSource live(o);
  HidSelector sel;
  sel.vendorId = 0x05c6;
  HidTrackerSession session(backend, sel, std::make_unique<AndroidHeadTrackerDriver>(), live, {});
  double last = clock;
  for (int i = 0; i < 50; ++i) {
    last = clock;
    session.poll(clock);
    clock += 0.02;
  }
  const double newest = 0.5 + 1.000031 * 0.02 * 49;
  const LivePoseSample now = live.sampleLive(last);
  const LivePoseSample ahead = live.sampleLive(last + 0.02);
  ASSERT_TRUE(ahead.sample.valid);
  EXPECT_NEAR(noseAngle(now.sample.pose.orientation), newest, 2e-4);
  EXPECT_NEAR(ahead.horizon, 0.02, 1e-9);
  // 20 ms ahead at the measured 1 rad/s (head frame Z = room Z here): 0.02 rad further.
  EXPECT_NEAR(noseAngle(ahead.sample.pose.orientation), newest + 1.000031 * 0.02, 2e-3);
}

TEST(HidLiveSource, RiftIsOrientationOnlyAtTheConfiguredHeadPosition) {
  const int32_t a[3] = {0, 98066, 0}, g[3] = {0, 0, 0};
  std::deque<ScriptedEvent> ev;
  for (int i = 0; i < 100; ++i) ev.push_back(ScriptedEvent::report(test::riftReport(1000u + 2000u * uint32_t(i), 2, a, g)));
  ScriptedDevice d;
  d.info.path = "/dev/hidraw-fake-rift";
  d.info.vendorId = 0x2833;
  d.info.productId = 0x0031;
  d.info.interfaceNumber = 0;
  d.events = std::move(ev);
  ScriptedHidBackend backend;
  backend.plug(d);
  double clock = 1.0;
  LiveSourceOptions o = plainOptions(clock);
  o.prediction.model = PredictionModel::None;
  o.roomHeadPositionIfAbsent = Vec3d(0.2, 1.65, -0.1);
  LiveSource live(o);
  HidSelector sel;
  sel.productId = 0x0031;
  HidTrackerSession session(backend, sel, std::make_unique<RiftDriver>(), live, {});
  for (int i = 0; i < 100; ++i) {
    session.poll(clock);
    clock += 0.002;
  }
  const LivePoseSample s = live.sampleLive(clock - 0.002);
  ASSERT_TRUE(s.sample.valid);
  EXPECT_NEAR(glm::length(s.sample.pose.position - Vec3d(0.2, 1.65, -0.1)), 0.0, 1e-12);
  // Level and still: gravity on +Y, the orientation stays at identity.
  EXPECT_NEAR(std::abs(s.sample.pose.orientation.w), 1.0, 1e-9);
  EXPECT_EQ(live.liveStats().samplesRejected, 0u);
}

}  // namespace
}  // namespace cavern::hid
