// Tests that the shipped default head track (trackers/data/default_track.csv) is what cavern replay needs in cave4.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>

#include "LongQuat.h"
#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/ReplaySource.h"

using namespace cavern;
using namespace cavern_test;

namespace {

const std::filesystem::path TRACK = std::filesystem::path(CAVERN_SOURCE_DIR) / "trackers/data/default_track.csv";

// cave4 as the brief and display_configs/cave4.json describe it (room origin at the CAVE centre,
// 1.0 m above the floor, y up): each wall a plane point . normal = offset with its rectangle.
struct Wall {
  const char* name;
  LVec inward;      // unit normal pointing into the CAVE
  LD offset;        // the wall is {p : p . (-inward) = offset}
  LD lo[3], hi[3];  // the rectangle's extent per axis (the wall's own axis ignored)
};
const Wall WALLS[4] = {
    {"front", {0, 0, 1}, 1.5, {-1.5, -1, 0}, {1.5, 1.25, 0}},
    {"left", {1, 0, 0}, 1.5, {0, -1, -1.5}, {0, 1.25, 1.5}},
    {"right", {-1, 0, 0}, 1.5, {0, -1, -1.5}, {0, 1.25, 1.5}},
    {"floor", {0, 1, 0}, 1.0, {-1.5, 0, -1.5}, {1.5, 0, 1.5}},
};

LQuat lq(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }
LD dotv(const LVec& a, const LVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Index of the first wall the gaze ray from p hits inside its rectangle, or -1.
int firstWallHit(const LVec& p, const LVec& g) {
  int best = -1;
  LD bestT = std::numeric_limits<LD>::infinity();
  for (int w = 0; w < 4; ++w) {
    const Wall& wall = WALLS[w];
    const LD toward = -dotv(g, wall.inward);  // > 0: moving toward the wall
    if (toward <= 0) continue;
    const LD dist = dotv(p, {-wall.inward.x, -wall.inward.y, -wall.inward.z});
    const LD t = (wall.offset - dist) / toward;
    const LVec hit{p.x + g.x * t, p.y + g.y * t, p.z + g.z * t};
    const LD c[3] = {hit.x, hit.y, hit.z};
    bool inside = true;
    for (int a = 0; a < 3; ++a)
      if (wall.lo[a] != wall.hi[a] && (c[a] < wall.lo[a] || c[a] > wall.hi[a])) inside = false;
    if (inside && t > 0 && t < bestT) {
      bestT = t;
      best = w;
    }
  }
  return best;
}

}  // namespace

TEST(DefaultTrack, LoadsCleanlyAndSaysHowItWasMade) {
  const HeadTrack t = loadHeadTrack(TRACK);
  EXPECT_EQ(t.up, UpAxis::PosY);
  EXPECT_EQ(t.rejectedRows, 0u);
  EXPECT_NEAR(t.duration(), 20.0, 2.0);
  EXPECT_EQ(t.startTime(), 0.0);
  EXPECT_LT(std::filesystem::file_size(TRACK), 300u * 1024u);
  for (const char* needle : {"demos/make_default_track.cpp", "demo_make_default_track --out trackers/data/default_track.csv",
                             "trackers/data/mmsys18/user1_first60s.txt", "MIT licence", "Corbillon", "60 Hz"})
    EXPECT_NE(t.description.find(needle), std::string::npos) << needle;
  // 60 Hz (times written to the microsecond).
  for (std::size_t i = 1; i < t.samples.size(); ++i)
    ASSERT_NEAR(t.samples[i].time - t.samples[i - 1].time, 1.0 / 60.0, 2e-6) << i;
}

TEST(DefaultTrack, StaysInsideTheCaveAtHeadHeight) {
  const HeadTrack t = loadHeadTrack(TRACK);
  for (const TrackSample& s : t.samples) {
    const Vec3d& p = s.pose.position;
    ASSERT_LE(std::fabs(p.x), 1.1) << s.time;
    ASSERT_LE(std::fabs(p.z), 1.1) << s.time;
    ASSERT_GT(p.y, 0.45) << s.time;  // at least 1.45 m above the floor
    ASSERT_LT(p.y, 0.80) << s.time;
  }
}

TEST(DefaultTrack, LooksAtTheFrontLeftAndRightWallsAndTheFloor) {
  const HeadTrack t = loadHeadTrack(TRACK);
  // For each wall: some sample whose gaze ray hits that wall first, inside it, and points mostly
  // at it (the gaze's component toward the wall above 0.85).
  bool seen[4] = {false, false, false, false};
  LD bestToward[4] = {0, 0, 0, 0};
  for (const TrackSample& s : t.samples) {
    const LVec g = rotate(lq(s.pose.orientation), {0, 0, -1});
    const LVec p{s.pose.position.x, s.pose.position.y, s.pose.position.z};
    const int w = firstWallHit(p, g);
    if (w < 0) continue;
    const LD toward = -dotv(g, WALLS[w].inward);
    bestToward[w] = std::fmax(bestToward[w], toward);
    if (toward > 0.85L) seen[w] = true;
  }
  for (int w = 0; w < 4; ++w)
    EXPECT_TRUE(seen[w]) << WALLS[w].name << ": best gaze component toward it " << static_cast<double>(bestToward[w]);
}

TEST(DefaultTrack, MovesAtPlausibleSpeedsAndSmoothly) {
  const HeadTrack t = loadHeadTrack(TRACK);
  double maxSpeed = 0, maxAngular = 0, maxAccel = 0;
  for (std::size_t i = 1; i < t.samples.size(); ++i) {
    const TrackSample& a = t.samples[i - 1];
    const TrackSample& b = t.samples[i];
    const double dt = b.time - a.time;
    maxSpeed = std::fmax(maxSpeed, glm::length(b.pose.position - a.pose.position) / dt);
    maxAngular = std::fmax(maxAngular, static_cast<double>(angleBetween(lq(a.pose.orientation), lq(b.pose.orientation))) / dt);
    if (i + 1 < t.samples.size()) {
      const TrackSample& c = t.samples[i + 1];
      const Vec3d acc = (c.pose.position - 2.0 * b.pose.position + a.pose.position) / (dt * dt);
      maxAccel = std::fmax(maxAccel, glm::length(acc));
    }
  }
  EXPECT_LT(maxSpeed, 1.5);                             // m/s: a walk
  EXPECT_GT(maxSpeed, 0.1);                             // it does walk
  EXPECT_LT(maxAngular, 300.0 * std::numbers::pi / 180);  // rad/s
  EXPECT_LT(maxAccel, 5.0);                             // m/s^2: no jumps
}

TEST(DefaultTrack, ReplaysAtTheCliFrameRateWithoutNaN) {
  ReplaySource replay(loadHeadTrack(TRACK));
  const double duration = replay.track().duration();
  for (int k = 0; static_cast<double>(k) / 90.0 <= duration + 1.0; ++k) {
    const PoseSample s = replay.sample(k / 90.0);
    ASSERT_TRUE(s.valid);
    ASSERT_TRUE(std::isfinite(s.pose.position.x) && std::isfinite(s.pose.position.y) && std::isfinite(s.pose.position.z));
    ASSERT_NEAR(glm::length(s.pose.orientation), 1.0, 1e-12);
    ASSERT_LE(s.age, k / 90.0 > duration ? 1.0 + 1e-9 : 1.0 / 120.0 + 1e-6);
  }
}
