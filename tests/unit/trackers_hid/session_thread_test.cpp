// HidTrackerSession::run on its own thread: reports flow until a stop is requested, then the driver is stopped and the device closed.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "HidExamples.h"
#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/HidTrackerSession.h"

namespace cavern::hid {
namespace {

struct LockedSink final : MeasurementSink {
  std::mutex m;
  std::condition_variable cv;
  int pushed = 0, rejected = 0;
  void push(const TrackerMeasurement&) override {
    std::lock_guard l(m);
    ++pushed;
    cv.notify_all();
  }
  void reject(const char*) override {
    std::lock_guard l(m);
    ++rejected;
    cv.notify_all();
  }
};

TEST(HidTrackerSessionThread, RunsUntilStoppedThenSwitchesReportingOff) {
  auto ex = test::androidExampleInput();
  ScriptedHidBackend backend;
  const int dev = backend.plug(test::androidDevice(
      {ScriptedEvent::report(ex), ScriptedEvent::report(ex), ScriptedEvent::report({0x01}), ScriptedEvent::report(ex)}));
  LockedSink sink;
  HidSelector sel;
  sel.serial = "HT-0001";
  HidTrackerSession::Options opt;
  opt.readTimeoutMs = 1;
  HidTrackerSession session(backend, sel, std::make_unique<AndroidHeadTrackerDriver>(), sink, opt);
  {
    std::jthread worker([&](std::stop_token st) { session.run(st); });
    std::unique_lock l(sink.m);
    // Not a timing test: the generous bound only keeps a broken build from hanging.
    ASSERT_TRUE(sink.cv.wait_for(l, std::chrono::seconds(60), [&] { return sink.pushed == 3 && sink.rejected == 1; }));
  }  // jthread: request_stop + join
  EXPECT_EQ(session.state(), HidTrackerSession::State::Closed);
  EXPECT_EQ(backend.openHandles(dev), 0);
  ASSERT_EQ(backend.sentFeatureReports(dev).size(), 2u);
  EXPECT_EQ(backend.sentFeatureReports(dev)[1], (std::vector<uint8_t>{0x01, 0x1C}));  // reporting off
  EXPECT_EQ(session.stats().reports, 4u);
}

}  // namespace
}  // namespace cavern::hid
