// Tests the frame scheduler on a manual clock with modelled costs (nothing depends on this
// machine's speed): display times on the vsync grid, late pose sampling predicted to the display
// time, one pose per frame, held poses, deadline misses, re-presenting unchanged frames, overlay.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "LoopFixture.h"
#include "cavern/frame/FrameScheduler.h"
#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

using loopfixture::smallCave;

constexpr double RATE = 90.0;
constexpr double T = 1.0 / RATE;

// A head that moves 1 mm per millisecond along x, asked for at any time; logs the times asked.
struct MovingHead {
  std::vector<double> asked;
  HeadSample operator()(double t) {
    asked.push_back(t);
    HeadSample s;
    s.roomFromHead.position = Vec3d(t, 0.65, 0.3);
    s.valid = true;
    s.age = 0.002;
    return s;
  }
};

struct Loop {
  DisplayConfig display = smallCave(32, 24);
  Scene scene = makeDefaultScene();
  FrameRenderer renderer{display, scene};
  ManualFrameClock clock{100.0};
  LinearCost cost;
  std::vector<uint64_t> presented;
};

FrameSchedulerOptions options() {
  FrameSchedulerOptions o;
  o.rateHz = RATE;
  return o;
}

TEST(FrameScheduler, FramesLandOnTheVsyncGridAndThePoseIsSampledLateForTheDisplayTime) {
  Loop l;
  l.cost.fixedS = 0.004;  // 4 ms render
  l.cost.presentS = 0.001;
  MovingHead head;
  auto* headPtr = &head;
  FrameScheduler s(
      l.renderer, [headPtr](double t) { return (*headPtr)(t); },
      [&](const Frame&, uint64_t n) { l.presented.push_back(n); }, options(), &l.clock, &l.cost);
  for (int k = 0; k < 10; ++k) s.runFrame();
  ASSERT_EQ(head.asked.size(), 10u);  // one pose per frame, whatever the walls
  const double t0 = 100.0;
  for (size_t k = 0; k < 10; ++k) {
    const FrameRecord& r = s.records()[k];
    // Frame 0 knows no cost yet and allows a whole period (plus the margin): vsync 2.
    EXPECT_NEAR(r.displayTime, t0 + double(k + 2) * T, 1e-9) << k;
    EXPECT_EQ(head.asked[k], r.displayTime) << "the pose is asked for the display time";
    EXPECT_FALSE(r.missed);
    EXPECT_EQ(r.vsyncsDropped, 0);
    EXPECT_NEAR(r.renderMs, 4.0, 1e-9);
    EXPECT_NEAR(r.presentMs, 1.0, 1e-9);
    EXPECT_EQ(r.viewMs.size(), 8u);
    if (k > 0) {
      // Started as late as the 5 ms estimate and the 1 ms margin allow: 6 ms before the vsync.
      EXPECT_NEAR(r.predictionMs, 6.0, 1e-6) << k;
      EXPECT_NEAR(r.poseAgeMs, 2.0 - 6.0, 1e-6) << "age at render start = age at display - prediction";
      EXPECT_NEAR(r.intervalMs, 1000.0 * T, 1e-6);
    }
  }
  EXPECT_EQ(l.presented.size(), 10u);
  EXPECT_EQ(s.stats().missed, 0u);
  // Every wall of a frame used the same pose: the one for its display time.
  EXPECT_EQ(s.renderedFrame().roomFromHead.position.x, s.records().back().displayTime);
}

TEST(FrameScheduler, AFrameThatTakesTooLongMissesAndDropsVsyncs) {
  Loop l;
  l.cost.fixedS = 0.015;  // 15 ms > 11.1 ms
  MovingHead head;
  FrameScheduler s(l.renderer, std::ref(head), nullptr, options(), &l.clock, &l.cost);
  for (int k = 0; k < 6; ++k) s.runFrame();
  EXPECT_TRUE(s.records()[0].missed);  // no estimate yet: aimed at the next vsync, 15 ms late
  for (size_t k = 1; k < 6; ++k) {
    const FrameRecord& r = s.records()[k];
    // With the estimate known, the frame aims two vsyncs ahead and makes it (one vsync dropped).
    EXPECT_FALSE(r.missed) << k;
    EXPECT_GE(r.vsyncsDropped, 1) << k;
    EXPECT_NEAR(r.intervalMs, 2000.0 * T, 1e-6) << k;
  }
  EXPECT_EQ(s.stats().missed, 1u);
  EXPECT_GE(s.stats().vsyncsDropped, 5u);
}

TEST(FrameScheduler, TheFrameClockPutsFrameKAtKOverRateAndNeverWaits) {
  Loop l;
  l.cost.fixedS = 0.020;  // over budget: missed, but nothing is dropped
  MovingHead head;
  FrameSchedulerOptions o = options();
  o.mode = FrameClockMode::FrameClock;
  FrameScheduler s(l.renderer, std::ref(head), nullptr, o, &l.clock, &l.cost);
  for (int k = 0; k < 5; ++k) s.runFrame();
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(head.asked[k], static_cast<double>(k) / RATE);
    EXPECT_TRUE(s.records()[k].missed);
    EXPECT_EQ(s.records()[k].predictionMs, 0.0);
  }
  EXPECT_EQ(l.clock.now(), 100.0) << "the frame clock does not move the scheduler's clock";
  l.cost.fixedS = 0.005;
  s.runFrame();
  EXPECT_FALSE(s.records().back().missed);
}

TEST(FrameScheduler, AMissingInvalidOrStalePoseHoldsTheLastGoodOneAndIsReported) {
  Loop l;
  l.cost.fixedS = 0.002;
  int frame = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto source = [&](double t) {
    HeadSample s;
    s.roomFromHead.position = Vec3d(0.01 * frame, 0.65, 0.3);
    s.valid = true;
    s.age = 0.001;
    switch (frame++) {
      case 3: s.valid = false; break;                           // missing
      case 4: s.roomFromHead.position.x = nan; break;           // invalid
      case 5: s.roomFromHead.orientation = Quatd(2, 0, 0, 0); break;  // not a unit quaternion
      case 6: s.age = 0.5; break;                               // stale
      default: break;
    }
    (void)t;
    return s;
  };
  FrameScheduler s(l.renderer, source, nullptr, options(), &l.clock, &l.cost);
  for (int k = 0; k < 8; ++k) s.runFrame();
  const auto& r = s.records();
  const PoseStatus expect[8] = {PoseStatus::Fresh,   PoseStatus::Fresh,   PoseStatus::Fresh, PoseStatus::Missing,
                                PoseStatus::Invalid, PoseStatus::Invalid, PoseStatus::Stale, PoseStatus::Fresh};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(r[size_t(k)].pose, expect[k]) << k;
  // Frames 3-6 re-used frame 2's pose: nothing changed, so the frame was re-presented, and the
  // held pose ages with the clock.
  for (int k = 3; k <= 6; ++k) {
    EXPECT_TRUE(r[size_t(k)].reused) << k;
    EXPECT_GT(r[size_t(k)].poseAgeMs, r[size_t(k - 1)].poseAgeMs) << k;
  }
  EXPECT_FALSE(r[7].reused);
  EXPECT_DOUBLE_EQ(s.renderedFrame().roomFromHead.position.x, 0.07);
  EXPECT_EQ(s.stats().posesHeld[int(PoseStatus::Missing)], 1u);
  EXPECT_EQ(s.stats().posesHeld[int(PoseStatus::Invalid)], 2u);
  EXPECT_EQ(s.stats().posesHeld[int(PoseStatus::Stale)], 1u);
}

TEST(FrameScheduler, WithoutAnyGoodPoseTheFallbackPoseIsUsed) {
  Loop l;
  FrameSchedulerOptions o = options();
  o.fallbackPose.position = Vec3d(0.1, 0.6, 0.2);
  FrameScheduler s(l.renderer, [](double) { return HeadSample{}; }, nullptr, o, &l.clock, &l.cost);
  s.runFrame();
  EXPECT_EQ(s.records()[0].pose, PoseStatus::Missing);
  EXPECT_EQ(s.renderedFrame().roomFromHead.position, o.fallbackPose.position);
  FrameScheduler none(l.renderer, nullptr, nullptr, o, &l.clock, &l.cost);  // no source at all
  none.runFrame();
  EXPECT_EQ(none.renderedFrame().roomFromHead.position, o.fallbackPose.position);
}

TEST(FrameScheduler, AnUnchangedPoseAndSceneRePresentTheLastFrame) {
  Loop l;
  l.cost.fixedS = 0.006;
  l.cost.presentS = 0.0005;
  Pose pose{Vec3d(0.0, 0.65, 0.3), Quatd(1, 0, 0, 0)};
  auto source = [&](double) { return HeadSample{pose, true, 0.0}; };
  std::vector<const Frame*> shown;
  FrameScheduler s(
      l.renderer, source, [&](const Frame& f, uint64_t) { shown.push_back(&f); }, options(), &l.clock, &l.cost);
  s.runFrame();
  EXPECT_FALSE(s.records()[0].reused);
  EXPECT_EQ(s.records()[0].viewsRasterized, 8);
  s.runFrame();
  const FrameRecord& again = s.records()[1];
  EXPECT_TRUE(again.reused);
  EXPECT_EQ(again.renderMs, 0.0);
  EXPECT_EQ(again.viewsRasterized, 0);
  EXPECT_NEAR(again.presentMs, 0.5, 1e-9) << "still presented";
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0], shown[1]) << "the same frame is shown again";
  // A changed scene renders again even with the same pose.
  s.sceneChanged();
  s.runFrame();
  EXPECT_FALSE(s.records()[2].reused);
  // A changed pose (by one ulp) renders again.
  pose.position.x = std::nextafter(0.0, 1.0);
  s.runFrame();
  EXPECT_FALSE(s.records()[3].reused);
  // Not asked for: every frame renders.
  FrameSchedulerOptions o = options();
  o.reuseUnchanged = false;
  FrameScheduler always(l.renderer, source, nullptr, o, &l.clock, &l.cost);
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(always.runFrame().reused);
  EXPECT_EQ(s.stats().reused, 1u);
}

TEST(FrameScheduler, TheOverlayIsDrawnIntoThePresentedImagesOnlyWhenOn) {
  Loop l;
  l.display = smallCave(200, 150);
  FrameRenderer renderer(l.display, l.scene);
  MovingHead head;
  FrameScheduler s(renderer, std::ref(head), nullptr, options(), &l.clock, &l.cost);
  s.runFrame();
  EXPECT_EQ(&s.presentedFrame(), &s.renderedFrame()) << "no overlay, no scaling: presented as rendered";
  s.setOverlay(true);
  s.runFrame();
  const Frame& shown = s.presentedFrame();
  const Frame& rendered = s.renderedFrame();
  ASSERT_NE(&shown, &rendered);
  for (size_t i = 0; i < shown.views.size(); ++i) {
    const raster::Target& a = shown.views[i].target;
    const raster::Target& b = rendered.views[i].target;
    ASSERT_EQ(a.width, b.width);
    int differ = 0, differBelow = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const size_t p = size_t(y) * size_t(a.width) + size_t(x);
        if (a.colour[p] != b.colour[p]) (y < a.height / 2 ? differ : differBelow)++;
      }
    EXPECT_GT(differ, 100) << "overlay box and text at the top-left of view " << i;
    EXPECT_EQ(differBelow, 0) << "the rest of the image untouched, view " << i;
  }
  const std::vector<std::string> lines = s.overlayLines();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1], "MISSES 0 OF 2");
  EXPECT_EQ(lines[3], "QUALITY full");
}

}  // namespace
}  // namespace cavern
