// Tests for sampling head tracks (HeadTrack::poseAt, locate) and replaying them (ReplaySource) against long-double references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "LongQuat.h"
#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/ReplaySource.h"

using namespace cavern;
using namespace cavern_test;

namespace {

LQuat lq(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }

struct Written {
  LD t;
  LVec p;
  LQuat q;  // as written (sign flips included), not normalized
};

std::string g17(LD v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
  return buf;
}

// A random track with irregular times, neighbours up to 150 degrees apart, random sign flips and
// non-unit scales, written as CSV; `rows` receives what was written.
std::string randomTrack(std::mt19937_64& rng, int n, std::vector<Written>& rows) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), dt(0.001, 0.2), ang(0.0, 150.0 * std::numbers::pi / 180.0),
      scale(0.2, 3.0);
  std::string text = "# up: y\nt,px,py,pz,qw,qx,qy,qz\n";
  LQuat q = normalized({u(rng), u(rng), u(rng), u(rng)});
  LD t = u(rng) * 10;
  rows.clear();
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      t += dt(rng);
      q = normalized(mul(q, axisAngle({u(rng), u(rng), u(rng)}, ang(rng))));
    }
    const LD s = (rng() & 1 ? -1 : 1) * scale(rng);
    Written w{static_cast<LD>(static_cast<double>(t)), {u(rng) * 2, u(rng) * 2, u(rng) * 2}, {q.w * s, q.x * s, q.y * s, q.z * s}};
    // What the parser reads back: the doubles printed with round-trip precision.
    w.p = {static_cast<double>(w.p.x), static_cast<double>(w.p.y), static_cast<double>(w.p.z)};
    w.q = {static_cast<double>(w.q.w), static_cast<double>(w.q.x), static_cast<double>(w.q.y), static_cast<double>(w.q.z)};
    rows.push_back(w);
    text += g17(w.t) + "," + g17(w.p.x) + "," + g17(w.p.y) + "," + g17(w.p.z) + "," + g17(w.q.w) + "," + g17(w.q.x) +
            "," + g17(w.q.y) + "," + g17(w.q.z) + "\n";
  }
  return text;
}

bool finitePose(const Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) &&
         std::isfinite(p.orientation.z);
}

}  // namespace

TEST(HeadTrackInterpolation, MatchesLongDoubleLinearAndAxisAngleSlerp) {
  std::mt19937_64 rng(20240611);
  std::vector<Written> rows;
  const HeadTrack track = parseHeadTrack(randomTrack(rng, 200, rows), "random.csv");
  ASSERT_EQ(track.samples.size(), rows.size());
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worstPos = 0, worstAngle = 0, worstNorm = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::size_t i = static_cast<std::size_t>(u01(rng) * (rows.size() - 1));
    const LD t0 = rows[i].t, t1 = rows[i + 1].t;
    const double t = static_cast<double>(t0 + (t1 - t0) * static_cast<LD>(u01(rng)));
    const LD s = (static_cast<LD>(t) - t0) / (t1 - t0);
    const Pose p = track.poseAt(t);
    const LVec refP{rows[i].p.x + (rows[i + 1].p.x - rows[i].p.x) * s, rows[i].p.y + (rows[i + 1].p.y - rows[i].p.y) * s,
                    rows[i].p.z + (rows[i + 1].p.z - rows[i].p.z) * s};
    const LD dp = std::sqrt((p.position.x - refP.x) * (p.position.x - refP.x) +
                            (p.position.y - refP.y) * (p.position.y - refP.y) +
                            (p.position.z - refP.z) * (p.position.z - refP.z));
    worstPos = std::fmax(worstPos, static_cast<double>(dp));
    const LQuat refQ = slerpReference(rows[i].q, rows[i + 1].q, s);
    worstAngle = std::fmax(worstAngle, static_cast<double>(angleBetween(lq(p.orientation), refQ)));
    worstNorm = std::fmax(worstNorm, std::fabs(glm::length(p.orientation) - 1.0));
  }
  EXPECT_LT(worstPos, 1e-14);    // metres, positions within +-2 m (measured 4.5e-16)
  EXPECT_LT(worstAngle, 1e-13);  // radians (measured 5e-16)
  EXPECT_LT(worstNorm, 1e-15);
}

TEST(HeadTrackInterpolation, ExactOnSamplesAndClampedAtTheEnds) {
  std::mt19937_64 rng(7);
  std::vector<Written> rows;
  const HeadTrack track = parseHeadTrack(randomTrack(rng, 50, rows), "random.csv");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Pose p = track.poseAt(static_cast<double>(rows[i].t));
    EXPECT_EQ(p.position, track.samples[i].pose.position) << i;
    EXPECT_EQ(p.orientation, track.samples[i].pose.orientation) << i;
    EXPECT_EQ(p.position, Vec3d(static_cast<double>(rows[i].p.x), static_cast<double>(rows[i].p.y),
                                static_cast<double>(rows[i].p.z)));
    EXPECT_LT(angleBetween(lq(p.orientation), rows[i].q), 1e-15L) << i;
  }
  const TrackSample& first = track.samples.front();
  const TrackSample& last = track.samples.back();
  for (double t : {first.time - 1.0, first.time - 1e-9, -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_EQ(track.poseAt(t).position, first.pose.position) << t;
    EXPECT_EQ(track.poseAt(t).orientation, first.pose.orientation) << t;
  }
  for (double t : {last.time + 1e-9, last.time + 100.0, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(track.poseAt(t).position, last.pose.position) << t;
    EXPECT_EQ(track.poseAt(t).orientation, last.pose.orientation) << t;
  }
  // An empty track (built by hand) answers the identity, never NaN.
  const HeadTrack empty;
  EXPECT_EQ(empty.poseAt(1.0).orientation, Quatd(1, 0, 0, 0));
  EXPECT_EQ(empty.poseAt(1.0).position, Vec3d(0.0));
}

TEST(HeadTrackInterpolation, ShortestPathUnderSignFlipsAndMonotonicAngle) {
  // 0 -> 160 degrees about an oblique axis, the second written with the opposite sign: the path
  // must be the 160-degree arc (not the 200-degree one), the angle from the start growing
  // linearly with time.
  const LQuat a = normalized({0.8, 0.1, -0.3, 0.2});
  const LQuat r = axisAngle({1, 2, -0.5}, 160.0L * std::numbers::pi_v<LD> / 180);
  const LQuat b = mul(a, r);
  const std::string text = "# up: y\nt,px,py,pz,qw,qx,qy,qz\n0,0,0,0," + g17(a.w) + "," + g17(a.x) + "," + g17(a.y) +
                           "," + g17(a.z) + "\n2,1,0,0," + g17(-b.w) + "," + g17(-b.x) + "," + g17(-b.y) + "," +
                           g17(-b.z) + "\n";
  const HeadTrack track = parseHeadTrack(text, "flip.csv");
  const LD total = 160.0L * std::numbers::pi_v<LD> / 180;
  double previous = -1.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 2.0 * k / 1000;
    const Pose p = track.poseAt(t);
    const double angle = static_cast<double>(angleBetween(lq(p.orientation), a));
    EXPECT_NEAR(angle, static_cast<double>(total * k / 1000), 1e-9) << t;
    EXPECT_GT(angle, previous - 1e-12) << t;
    previous = angle;
    // Always on the great circle of the rotation: the rotation from a stays about r's axis.
    const LQuat rel = mul(conj(a), lq(p.orientation));
    if (k > 0 && k < 1000) {
      const LD v = std::sqrt(rel.x * rel.x + rel.y * rel.y + rel.z * rel.z);
      const LD rv = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
      EXPECT_NEAR(static_cast<double>(std::fabs(rel.x * r.x + rel.y * r.y + rel.z * r.z) / (v * rv)), 1.0, 1e-12);
    }
    EXPECT_NEAR(p.position.x, t / 2, 1e-16);
  }
  // The same with a track built by hand (no parser to make the signs continuous): the flipped
  // second sample must still give the 160-degree arc.
  HeadTrack manual;
  manual.samples.push_back({0.0, Pose{Vec3d(0.0), Quatd(static_cast<double>(a.w), static_cast<double>(a.x),
                                                        static_cast<double>(a.y), static_cast<double>(a.z))}});
  manual.samples.push_back({2.0, Pose{Vec3d(1, 0, 0), Quatd(static_cast<double>(-b.w), static_cast<double>(-b.x),
                                                            static_cast<double>(-b.y), static_cast<double>(-b.z))}});
  for (int k = 1; k < 10; ++k) {
    const Pose p = manual.poseAt(0.2 * k);
    EXPECT_NEAR(static_cast<double>(angleBetween(lq(p.orientation), a)), static_cast<double>(total * k / 10), 1e-9) << k;
  }
}

TEST(HeadTrackInterpolation, HintedLocateAgreesWithBinarySearch) {
  std::mt19937_64 rng(99);
  std::vector<Written> rows;
  const HeadTrack track = parseHeadTrack(randomTrack(rng, 300, rows), "random.csv");
  const double t0 = track.samples.front().time, t1 = track.samples.back().time;
  std::uniform_real_distribution<double> u(t0 - 1.0, t1 + 1.0);
  std::uniform_int_distribution<std::size_t> hint(0, 400);
  for (int k = 0; k < 5000; ++k) {
    const double t = u(rng);
    const TrackLocation a = track.locate(t);
    const TrackLocation b = track.locate(t, hint(rng));
    EXPECT_EQ(a.index, b.index) << t;
    EXPECT_EQ(a.fraction, b.fraction) << t;
    ASSERT_LT(a.index, track.samples.size());
    EXPECT_GE(a.fraction, 0.0);
    EXPECT_LT(a.fraction, 1.0);
    if (a.fraction > 0.0) {
      EXPECT_LE(track.samples[a.index].time, t);
      EXPECT_LT(t, track.samples[a.index + 1].time);
    }
  }
  // Sequential: each step moves the hint forward.
  std::size_t cursor = 0;
  for (double t = t0 - 0.5; t < t1 + 0.5; t += 0.0037) {
    const TrackLocation b = track.locate(t, cursor);
    const TrackLocation a = track.locate(t);
    ASSERT_EQ(a.index, b.index);
    ASSERT_EQ(a.fraction, b.fraction);
    cursor = b.index;
  }
}

TEST(ReplaySource, SamplesFromTheTrackStartWithAgeAndValidity) {
  // A track whose clock starts at 100 s: replay time 0 is its first sample.
  const std::string text =
      "# up: y\nt,px,py,pz,qw,qx,qy,qz\n"
      "100.0,0,0.65,0,1,0,0,0\n"
      "100.5,1,0.65,0,1,0,0,0\n"
      "101.5,1,0.65,-2,1,0,0,0\n";
  ReplaySource replay(parseHeadTrack(text, "clock.csv"));
  struct Case {
    double t, x, z, age;
  };
  const Case cases[] = {
      {0.0, 0.0, 0.0, 0.0},    {0.5, 1.0, 0.0, 0.0},    {1.5, 1.0, -2.0, 0.0},
      {0.1, 0.2, 0.0, 0.1},    {0.4, 0.8, 0.0, 0.1},    {0.75, 1.0, -0.5, 0.25},
      {1.25, 1.0, -1.5, 0.25}, {3.5, 1.0, -2.0, 2.0},   {-0.25, 0.0, 0.0, 0.25},
  };
  for (const Case& c : cases) {
    const PoseSample s = replay.sample(c.t);
    EXPECT_TRUE(s.valid) << c.t;
    EXPECT_EQ(s.time, c.t);
    EXPECT_NEAR(s.pose.position.x, c.x, 1e-12) << c.t;
    EXPECT_NEAR(s.pose.position.z, c.z, 1e-12) << c.t;
    EXPECT_NEAR(s.age, c.age, 1e-12) << c.t;
  }
  EXPECT_EQ(replay.sample(0.5).age, 0.0);  // exactly on a sample
  const PoseSample nan = replay.sample(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(nan.valid);
  EXPECT_TRUE(finitePose(nan.pose));
  EXPECT_FALSE(std::isnan(nan.age));

  const PoseSourceStats st = replay.stats();
  EXPECT_EQ(st.samplesRead, 3u);
  EXPECT_EQ(st.samplesRejected, 0u);
  const std::string d = replay.describe();
  EXPECT_NE(d.find("clock.csv"), std::string::npos) << d;
  EXPECT_NE(d.find("3 samples"), std::string::npos) << d;
  EXPECT_NE(d.find("1.500 s"), std::string::npos) << d;
}

TEST(ReplaySource, SequentialAndRandomAccessGiveTheTrackPose) {
  std::mt19937_64 rng(5);
  std::vector<Written> rows;
  HeadTrack track = parseHeadTrack(randomTrack(rng, 100, rows), "random.csv");
  const HeadTrack copy = track;
  ReplaySource replay(std::move(track));
  const double start = copy.startTime();
  for (int k = 0; k < 2000; ++k) {
    const double t = k / 90.0;  // a 90 Hz frame clock
    const PoseSample s = replay.sample(t);
    const Pose p = copy.poseAt(start + t);
    ASSERT_EQ(s.pose.position, p.position) << t;
    ASSERT_EQ(s.pose.orientation, p.orientation) << t;
    ASSERT_TRUE(s.valid);
    ASSERT_GE(s.age, 0.0);
  }
  std::uniform_real_distribution<double> u(-1.0, copy.duration() + 1.0);
  for (int k = 0; k < 2000; ++k) {
    const double t = u(rng);
    const PoseSample s = replay.sample(t);
    const Pose p = copy.poseAt(start + t);
    ASSERT_EQ(s.pose.position, p.position) << t;
    ASSERT_EQ(s.pose.orientation, p.orientation) << t;
  }
}

TEST(ReplaySource, RejectedRowsAreCountedAndNeverGiveNaN) {
  const std::string text =
      "# up: y\nt,px,py,pz,qw,qx,qy,qz\n"
      "0,0,0.65,0,1,0,0,0\n"
      "0.1,nan,0.65,0,1,0,0,0\n"
      "0.2,0,0.65,0,0,0,0,0\n"
      "0.3,0.3,0.65,0,1,0,0,0\n"
      "0.4,0,0.65,0,inf,0,0,0\n";
  ReplaySource replay(parseHeadTrack(text, "bad.csv"));
  EXPECT_EQ(replay.stats().samplesRead, 2u);
  EXPECT_EQ(replay.stats().samplesRejected, 3u);
  for (double t = -0.1; t < 1.0; t += 0.01) {
    const PoseSample s = replay.sample(t);
    ASSERT_TRUE(s.valid);
    ASSERT_TRUE(finitePose(s.pose)) << t;
    ASSERT_TRUE(std::isfinite(s.age)) << t;
  }
  // After the last good sample (0.3 s) its pose holds; the age says how old it is.
  const PoseSample late = replay.sample(0.45);
  EXPECT_EQ(late.pose.position, Vec3d(0.3, 0.65, 0.0));
  EXPECT_NEAR(late.age, 0.15, 1e-12);
  EXPECT_NE(replay.describe().find("3 rows rejected"), std::string::npos);
}

TEST(ReplaySource, AnEmptyTrackIsNeverValid) {
  ReplaySource replay{HeadTrack{}};
  const PoseSample s = replay.sample(1.0);
  EXPECT_FALSE(s.valid);
  EXPECT_TRUE(finitePose(s.pose));
  EXPECT_EQ(replay.stats().samplesRead, 0u);
}
