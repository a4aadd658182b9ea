// Tests degradation: the level order, the controller's hysteresis (pure arithmetic), and the
// scheduler degrading under an injected heavy cost model, not with headroom, and recovering.
#include <gtest/gtest.h>

#include "LoopFixture.h"
#include "cavern/frame/Degradation.h"
#include "cavern/frame/FrameScheduler.h"

namespace cavern {
namespace {

constexpr double T = 1.0 / 90.0;

TEST(Degradation, LevelsFollowTheConfiguredOrder) {
  DegradationOptions o;
  o.enabled = true;
  const auto a = degradationLevels(16, o);  // samples first, then scale
  ASSERT_EQ(a.size(), 5u);
  const QualityLevel wantA[5] = {{16, 1.0}, {4, 1.0}, {1, 1.0}, {1, 0.75}, {1, 0.5}};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a[i].samples, wantA[i].samples) << i;
    EXPECT_EQ(a[i].scale, wantA[i].scale) << i;
  }
  o.order = {DegradeStep::ResolutionScale, DegradeStep::Samples};
  const auto b = degradationLevels(4, o);
  const QualityLevel wantB[4] = {{4, 1.0}, {4, 0.75}, {4, 0.5}, {1, 0.5}};
  ASSERT_EQ(b.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b[i].samples, wantB[i].samples) << i;
    EXPECT_EQ(b[i].scale, wantB[i].scale) << i;
  }
  o.order = {DegradeStep::Samples};
  EXPECT_EQ(degradationLevels(1, o).size(), 1u) << "one sample and no scales: nothing to give up";
  EXPECT_EQ(describeLevel(a[0], a[0]), "full");
  EXPECT_EQ(describeLevel(a[3], a[0]), "AA 16->1, scale 0.75");
}

TEST(Degradation, DisabledNeverLeavesFullQuality) {
  DegradationController c(4, DegradationOptions{});
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(c.chooseLevel(T), 0);
    c.frameDone(0, 3 * T, true, true, T);
  }
  EXPECT_EQ(c.stats().stepsDown, 0u);
  EXPECT_EQ(c.stats().framesAtLevel[0], 50u);
}

TEST(Degradation, ControllerStepsDownBeforeAMissAndUpOnlyAfterSustainedHeadroom) {
  DegradationOptions o;
  o.enabled = true;
  o.recoverFrames = 10;
  DegradationController c(4, o);  // levels: 4/1, 1/1, 1/.75, 1/.5
  // Work halves per level; level 0 needs 1.2 periods: predicted over 0.9 -> down.
  auto work = [](int level, double load) { return load * T / double(1 << level); };
  double load = 1.2;
  int level = 0;
  std::vector<int> seen;
  for (int k = 0; k < 30; ++k) {
    level = c.chooseLevel(T);
    seen.push_back(level);
    const double w = work(level, load);
    c.frameDone(level, w, w > T, true, T);
  }
  EXPECT_EQ(seen[0], 0);
  EXPECT_EQ(seen[1], 1) << "one frame over budget: the next frame steps down";
  for (int k = 2; k < 30; ++k) EXPECT_EQ(seen[size_t(k)], 1) << "0.6 T fits and full quality would not: stays";
  EXPECT_EQ(c.stats().stepsUp, 0u);
  // The load drops: level 0 would now need 0.5 T (< 0.7 T): back up after 10 frames of headroom.
  load = 0.5;
  int up = -1;
  for (int k = 0; k < 30; ++k) {
    level = c.chooseLevel(T);
    if (level == 0 && up < 0) up = k;
    const double w = work(level, load);
    c.frameDone(level, w, w > T, true, T);
  }
  EXPECT_EQ(up, 10);
  EXPECT_EQ(c.level(), 0);
  EXPECT_EQ(c.stats().stepsUp, 1u);
  // Between the thresholds (level 0 would need 0.8 T): no change either way (hysteresis).
  DegradationController h(4, o);
  h.chooseLevel(T);
  h.frameDone(0, 1.2 * T, true, true, T);
  EXPECT_EQ(h.chooseLevel(T), 1);
  for (int k = 0; k < 40; ++k) {
    h.frameDone(h.level(), 0.4 * T, false, true, T);  // level 0 predicted at 0.8 T
    EXPECT_EQ(h.chooseLevel(T), 1);
  }
}

TEST(Degradation, ReusedFramesSayNothingAboutTheLevel) {
  DegradationOptions o;
  o.enabled = true;
  DegradationController c(4, o);
  c.chooseLevel(T);
  c.frameDone(0, 0.5 * T, false, true, T);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.chooseLevel(T), 0);
    c.frameDone(0, 5 * T, true, false, T);  // a slow present of a re-presented frame
  }
  EXPECT_EQ(c.stats().stepsDown, 0u);
  EXPECT_EQ(c.stats().framesAtLevel[0], 6u);
}

struct Rig {
  DisplayConfig display = loopfixture::smallCave(32, 24);
  Scene scene = loopfixture::fourQuadScene();
  FrameRendererOptions ropts = [] {
    FrameRendererOptions r;
    r.samples = 4;
    return r;
  }();
  FrameRenderer renderer{display, scene, ropts};
  ManualFrameClock clock{0.0};
  LinearCost cost;
  int frame = 0;
  // A head that moves every frame (nothing is re-presented).
  FrameScheduler::HeadAt head = [this](double) {
    HeadSample s;
    s.roomFromHead.position = Vec3d(0.001 * frame++, 0.65, 0.3);
    s.valid = true;
    return s;
  };
};

FrameSchedulerOptions degrading() {
  FrameSchedulerOptions o;
  o.rateHz = 90.0;
  o.degradation.enabled = true;
  o.degradation.recoverFrames = 20;
  return o;
}

// Pixels of the rig's display: 4 walls x 2 eyes, three 32x24 and one 32x32.
constexpr double PIXELS = 2.0 * (3 * 32 * 24 + 32 * 32);

TEST(Degradation, AHeavyCostModelDegradesSamplesThenResolutionUntilFramesFit) {
  Rig r;
  // 4 samples: 2.2 T; 1 sample: 0.55 T at full resolution -> AA is dropped, resolution kept.
  r.cost.perPixelSampleS = 2.2 * T / (PIXELS * 4);
  FrameScheduler s(r.renderer, r.head, nullptr, degrading(), &r.clock, &r.cost);
  for (int k = 0; k < 40; ++k) s.runFrame();
  const auto& rec = s.records();
  EXPECT_EQ(rec[0].viewsRasterized, 8) << "every view draws one of the four quads";
  EXPECT_EQ(rec[0].level, 0);
  EXPECT_EQ(rec[0].samples, 4);
  EXPECT_TRUE(rec[0].missed);
  for (size_t k = 1; k < rec.size(); ++k) {
    EXPECT_EQ(rec[k].level, 1) << k;
    EXPECT_EQ(rec[k].samples, 1);
    EXPECT_EQ(rec[k].scale, 1.0);
    EXPECT_FALSE(rec[k].missed) << k;
  }
  EXPECT_EQ(s.degradation().stats().stepsDown, 1u);
  EXPECT_EQ(s.degradation().stats().framesAtLevel[1], 39u);
  EXPECT_NEAR(s.degradation().stats().secondsAtLevel[1], 39 * T, 1e-12);

  // Heavier still: one sample at full resolution needs 1.6 T -> resolution scale too.
  Rig h;
  h.cost.perPixelSampleS = 1.6 * T / PIXELS;
  FrameScheduler s2(h.renderer, h.head, nullptr, degrading(), &h.clock, &h.cost);
  for (int k = 0; k < 40; ++k) s2.runFrame();
  const FrameRecord& last = s2.records().back();
  EXPECT_EQ(last.samples, 1);
  EXPECT_LT(last.scale, 1.0);
  EXPECT_FALSE(last.missed);
  EXPECT_EQ(s2.renderedFrame().views[0].target.width, h.renderer.scaledPixels(32));
  EXPECT_LT(s2.renderedFrame().views[0].target.width, 32);
  // Presented at the walls' own pixels.
  EXPECT_EQ(s2.presentedFrame().views[0].target.width, 32);
  EXPECT_EQ(s2.presentedFrame().views[0].target.height, 24);
  EXPECT_EQ(s2.presentedFrame().views[6].target.height, 32);
  int late = 0;
  for (const FrameRecord& f : s2.records()) late += f.missed ? 1 : 0;
  EXPECT_LE(late, 3) << "one miss per level stepped through at most";
}

TEST(Degradation, WithHeadroomNothingDegrades) {
  Rig r;
  r.cost.perPixelSampleS = 0.5 * T / (PIXELS * 4);  // half the budget at full quality
  FrameScheduler s(r.renderer, r.head, nullptr, degrading(), &r.clock, &r.cost);
  for (int k = 0; k < 60; ++k) EXPECT_EQ(s.runFrame().level, 0);
  EXPECT_EQ(s.degradation().stats().stepsDown, 0u);
  EXPECT_EQ(s.stats().missed, 0u);
  EXPECT_EQ(s.records().back().samples, 4);
}

TEST(Degradation, TheSchedulerRecoversWhenTheLoadDrops) {
  Rig r;
  r.cost.perPixelSampleS = 2.2 * T / (PIXELS * 4);
  FrameScheduler s(r.renderer, r.head, nullptr, degrading(), &r.clock, &r.cost);
  for (int k = 0; k < 25; ++k) s.runFrame();
  EXPECT_EQ(s.records().back().level, 1);
  r.cost.perPixelSampleS = 0.4 * T / (PIXELS * 4);  // the scene got lighter
  int back = -1;
  for (int k = 0; k < 30; ++k)
    if (s.runFrame().level == 0 && back < 0) back = k;
  EXPECT_GE(back, 20) << "not before recoverFrames frames of headroom";
  EXPECT_LE(back, 22);
  EXPECT_EQ(s.records().back().samples, 4);
  EXPECT_EQ(s.degradation().stats().stepsUp, 1u);
  EXPECT_EQ(s.stats().missed, 1u) << "only the very first frame";
}

TEST(Degradation, ReplayStaysDeterministicWithDegradationOff) {
  // The frame clock with degradation off renders every frame at full quality whatever the cost.
  Rig r;
  r.cost.perPixelSampleS = 5 * T / (PIXELS * 4);
  FrameSchedulerOptions o;
  o.mode = FrameClockMode::FrameClock;
  FrameScheduler s(r.renderer, r.head, nullptr, o, &r.clock, &r.cost);
  for (int k = 0; k < 20; ++k) {
    const FrameRecord& f = s.runFrame();
    EXPECT_EQ(f.level, 0);
    EXPECT_EQ(f.samples, 4);
    EXPECT_TRUE(f.missed);
  }
}

}  // namespace
}  // namespace cavern
