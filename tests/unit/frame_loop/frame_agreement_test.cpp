// Tests the scheduler's agreement hook (what a cluster rank uses to take rank 0's frame): the agreed
// display time, pose and quality level are what the frame is rendered and recorded with, and a
// level the scheduler does not have is refused.
#include <gtest/gtest.h>

#include "LoopFixture.h"
#include "cavern/base/Error.h"
#include "cavern/frame/FrameScheduler.h"

namespace cavern {
namespace {

using loopfixture::smallCave;

struct Loop {
  DisplayConfig display = smallCave(32, 24);
  Scene scene = makeDefaultScene();
  FrameRenderer renderer{display, scene, [] {
                           FrameRendererOptions r;
                           r.samples = 4;
                           return r;
                         }()};
  ManualFrameClock clock{100.0};
  LinearCost cost;
};

HeadSample ownHead(double) {
  HeadSample s;
  s.roomFromHead.position = Vec3d(0.1, 1.6, 0.2);
  s.valid = true;
  return s;
}

FrameSchedulerOptions options() {
  FrameSchedulerOptions o;
  o.rateHz = 90.0;
  o.mode = FrameClockMode::FrameClock;
  o.degradation.enabled = true;  // levels: 4 samples; 1 sample; scale 0.75; scale 0.5
  return o;
}

TEST(FrameAgreement, TheAgreedTimePoseAndLevelAreWhatTheFrameIsRenderedWith) {
  Loop l;
  FrameSchedulerOptions o = options();
  Pose rank0Head;
  rank0Head.position = Vec3d(-0.3, 1.2, 0.4);
  std::vector<uint64_t> seen;
  o.agree = [&](FrameAgreement& a) {
    seen.push_back(a.index);
    EXPECT_EQ(a.level, 0) << "this process would render at full quality (nothing has been slow)";
    EXPECT_EQ(a.roomFromHead.position, Vec3d(0.1, 1.6, 0.2)) << "the hook is offered this process's own pose";
    a.displayTime = 42.0 + static_cast<double>(a.index);
    a.roomFromHead = rank0Head;
    a.pose = PoseStatus::Stale;
    a.poseAgeMs = 300.0;
    a.level = 3;  // scale 0.5, 1 sample
  };
  FrameScheduler s(l.renderer, ownHead, nullptr, o, &l.clock, &l.cost);
  for (int k = 0; k < 2; ++k) s.runFrame();
  ASSERT_EQ(seen, (std::vector<uint64_t>{0, 1}));
  const FrameRecord& r = s.records().back();
  EXPECT_EQ(r.displayTime, 43.0);
  EXPECT_EQ(r.intervalMs, 1000.0) << "intervals are between agreed display times";
  EXPECT_EQ(r.pose, PoseStatus::Stale);
  EXPECT_EQ(r.poseAgeMs, 300.0);
  EXPECT_EQ(r.level, 3);
  EXPECT_EQ(r.samples, 1);
  EXPECT_EQ(r.scale, 0.5);
  EXPECT_EQ(s.renderedFrame().roomFromHead.position, rank0Head.position);
  // The rendered images are at the agreed scale (half the walls' pixels).
  for (const WallEyeView& v : s.renderedFrame().views) {
    const WallConfig& w = l.display.walls[static_cast<std::size_t>(v.wall)];
    EXPECT_EQ(v.target.width, w.pixelWidth / 2);
    EXPECT_EQ(v.target.height, w.pixelHeight / 2);
  }
}

TEST(FrameAgreement, WithoutAHookTheProcessKeepsItsOwnChoice) {
  Loop l;
  FrameScheduler s(l.renderer, ownHead, nullptr, options(), &l.clock, &l.cost);
  s.runFrame();
  const FrameRecord& r = s.records().back();
  EXPECT_EQ(r.level, 0);
  EXPECT_EQ(r.samples, 4);
  EXPECT_EQ(r.displayTime, 0.0);
  EXPECT_EQ(s.renderedFrame().roomFromHead.position, Vec3d(0.1, 1.6, 0.2));
}

TEST(FrameAgreement, ALevelThisSchedulerDoesNotHaveIsRefused) {
  Loop l;
  FrameSchedulerOptions o = options();
  o.agree = [](FrameAgreement& a) { a.level = 9; };
  FrameScheduler s(l.renderer, ownHead, nullptr, o, &l.clock, &l.cost);
  try {
    s.runFrame();
    FAIL() << "an unknown level was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("quality level 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
