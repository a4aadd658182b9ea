// openHidTracker (what a hid: tracker spec opens): a LiveSource fed on its own thread, and its errors.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "HidExamples.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/hid/HidTrackerSource.h"

namespace cavern::hid {
namespace {

TEST(HidTrackerSource, ExampleReportsReachTheLiveSource) {
  auto backend = std::make_shared<ScriptedHidBackend>();
  std::deque<ScriptedEvent> ev;
  for (int i = 0; i < 5; ++i) ev.push_back(ScriptedEvent::report(test::androidExampleInput()));
  backend->plug(test::androidDevice(std::move(ev)));
  LiveSourceOptions live;
  live.filter.enabled = false;
  live.prediction.model = PredictionModel::None;
  live.staleAge = 1e9;  // the scripted device sends five reports, then nothing
  auto src = openHidTracker("05c6:9801", {{"interval", "20"}}, live, backend);
  EXPECT_NE(src->describe().find("android-head-tracker"), std::string::npos) << src->describe();
  // Wait for the driver thread (generous bound: not a timing test).
  // LiveSource takes queued measurements in at sample().
  for (int i = 0; i < 6000 && (src->sample(hostSeconds()), src->stats().samplesRead < 5); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(src->stats().samplesRead, 5u);
  const PoseSample s = src->sample(hostSeconds());
  ASSERT_TRUE(s.valid);
  const Vec3d nose = s.pose.orientation * Vec3d(0, 1, 0);
  EXPECT_NEAR(nose.x, -1.0, 1e-5);
  src.reset();  // stops the thread, switches reporting off
  EXPECT_EQ(backend->openHandles(0), 0);
  ASSERT_EQ(backend->sentFeatureReports(0).size(), 2u);
  EXPECT_EQ(backend->sentFeatureReports(0)[0], (std::vector<uint8_t>{0x01, 0x1F}));
}

TEST(HidTrackerSource, AnyOpensTheHeadTrackersHidrawShows) {
  // "any": the hotplug monitor (real libusb, which may find no USB here) plus hidraw enumeration;
  // the scripted tracker is on Bluetooth, so it is found through hidraw alone.
  auto backend = std::make_shared<ScriptedHidBackend>();
  std::deque<ScriptedEvent> ev;
  for (int i = 0; i < 3; ++i) ev.push_back(ScriptedEvent::report(test::androidExampleInput()));
  backend->plug(test::androidDevice(std::move(ev)));
  LiveSourceOptions live;
  live.staleAge = 1e9;
  auto src = openHidTracker("any", {}, live, backend);
  for (int i = 0; i < 6000 && (src->sample(hostSeconds()), src->stats().samplesRead < 3); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(src->stats().samplesRead, 3u);
  EXPECT_TRUE(src->sample(hostSeconds()).valid);
}

TEST(HidTrackerSource, BadSpecsAndMissingDevicesThrow) {
  auto backend = std::make_shared<ScriptedHidBackend>();
  backend->plug(test::androidDevice({}));
  EXPECT_THROW(openHidTracker("05c6:9801", {{"bogus", "1"}}, {}, backend), Error);
  EXPECT_THROW(openHidTracker("05c6:9801", {{"interval", "-3"}}, {}, backend), Error);
  EXPECT_THROW(openHidTracker("05c6:9801", {{"driver", "nope"}}, {}, backend), Error);
  EXPECT_THROW(openHidTracker("nonsense", {}, {}, backend), Error);
  EXPECT_THROW(openHidTracker("2833:0021", {}, {}, backend), Error);  // nothing attached
  EXPECT_THROW(openHidTracker("/dev/hidraw-none", {}, {}, backend), Error);
  EXPECT_NO_THROW(openHidTracker("/dev/hidraw-fake-android", {}, {}, backend));
}

}  // namespace
}  // namespace cavern::hid
