// Tests for reading, writing and re-orienting cavern's CSV head tracks (trackers/replay/HeadTrack.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "LongQuat.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/HeadTrack.h"

using namespace cavern;
using namespace cavern_test;

namespace {

const std::string HEADER = "t,px,py,pz,qw,qx,qy,qz\n";
const std::filesystem::path DATA = std::filesystem::path(CAVERN_SOURCE_DIR) / "tests/data/tracks";

// Parses `text` expecting an InputError; checks its file, line and that the problem (and what())
// contain each of `parts`.
void expectError(const std::string& text, int line, std::initializer_list<std::string> parts,
                 const std::string& path = "") {
  try {
    parseHeadTrack(text, "track.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "track.csv");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.path(), path) << e.what();
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("track.csv:" + std::to_string(line) + ":", 0), 0u) << what;
    for (const std::string& p : parts) EXPECT_NE(e.problem().find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

LQuat lq(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace

TEST(HeadTrackParse, ValidTrackWithCommentsBlankLinesSpacesAndCrlf) {
  const std::string text =
      "\xEF\xBB\xBF# made by hand\r\n"
      "#   second comment  \r\n"
      "\r\n"
      "# UP:  +Z\r\n"
      " t , px , py , pz , qw , qx , qy , qz \r\n"
      "0, 1, 2, 3, 2, 0, 0, 0\r\n"
      "# a comment between rows\r\n"
      "\r\n"
      "+0.5,-1e-3,+2.5,3,0,0,0,-4\r\n"
      "1.25,4,5,6,1,1,1,1";  // no final newline
  const HeadTrack t = parseHeadTrack(text, "hand.csv");
  EXPECT_EQ(t.file, "hand.csv");
  EXPECT_EQ(t.up, UpAxis::PosZ);
  EXPECT_EQ(t.description, "made by hand\nsecond comment");
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.rejectedRows, 0u);
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.samples[0].time, 0.0);
  EXPECT_EQ(t.samples[1].time, 0.5);
  EXPECT_EQ(t.samples[2].time, 1.25);
  EXPECT_EQ(t.samples[1].pose.position, Vec3d(-1e-3, 2.5, 3.0));
  // Normalized: (2,0,0,0) -> identity; (0,0,0,-4) -> 180 degrees about z; (1,1,1,1) -> halves.
  EXPECT_EQ(t.samples[0].pose.orientation, Quatd(1, 0, 0, 0));
  EXPECT_NEAR(std::fabs(t.samples[1].pose.orientation.z), 1.0, 1e-15);
  for (const auto& s : t.samples) EXPECT_NEAR(glm::length(s.pose.orientation), 1.0, 1e-15);
  EXPECT_NEAR(std::fabs(t.samples[2].pose.orientation.w), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(t.duration(), 1.25);
  EXPECT_DOUBLE_EQ(t.startTime(), 0.0);
}

TEST(HeadTrackParse, SignsAreMadeContinuousWithoutChangingTheRotations) {
  // Alternating signs as real recordings write them.
  const std::string text = "# up: y\n" + HEADER +
                           "0,0,0,0,0.9,0.1,0.2,0.3\n"
                           "1,0,0,0,-0.9,-0.12,-0.2,-0.3\n"
                           "2,0,0,0,0.88,0.14,0.2,0.3\n"
                           "3,0,0,0,-0.87,-0.15,-0.2,-0.3\n";
  const HeadTrack t = parseHeadTrack(text, "flips.csv");
  ASSERT_EQ(t.samples.size(), 4u);
  const LQuat written[4] = {{0.9, 0.1, 0.2, 0.3}, {-0.9, -0.12, -0.2, -0.3}, {0.88, 0.14, 0.2, 0.3}, {-0.87, -0.15, -0.2, -0.3}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(angleBetween(lq(t.samples[i].pose.orientation), written[i]), 1e-12L) << i;
    if (i > 0) {
      EXPECT_GT(glm::dot(t.samples[i - 1].pose.orientation, t.samples[i].pose.orientation), 0.0) << i;
    }
  }
}

TEST(HeadTrackParse, RepeatedIdenticalRowIsRejectedNotFatal) {
  const std::string text = "# up: y\n" + HEADER +
                           "0,0,0.65,0,1,0,0,0\n"
                           "0,0,0.65,0,1,0,0,0\n"   // line 4: same time, same pose as line 3
                           "0.1,0,0.65,0,1,0,0,0\n"; // same pose, later time: a normal sample
  const HeadTrack t = parseHeadTrack(text, "rep.csv");
  EXPECT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.rejectedRows, 1u);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("rep.csv:4:"), std::string::npos) << t.warnings[0];
  EXPECT_NE(t.warnings[0].find("repeats line 3"), std::string::npos) << t.warnings[0];
}

TEST(HeadTrackParse, MissingUpLine) {
  expectError(HEADER + "0,0,0,0,1,0,0,0\n", 1, {"missing '# up: <axis>' line", "'# up: y'"});
  expectError("# just a comment\n" + HEADER, 2, {"missing '# up: <axis>' line"});
  expectError("", 1, {"missing '# up: <axis>' line"});
  expectError("# only comments\n", 1, {"missing '# up: <axis>' line"});
}

TEST(HeadTrackParse, BadUpLines) {
  expectError("# up: w\n" + HEADER, 1, {"unknown up axis 'w'", "x, y, z, +x, +y, +z, -x, -y, -z"}, "up");
  expectError("# up: y\n# up: z\n" + HEADER, 2, {"second up line says +z", "line 1 says +y", "exactly one"}, "up");
  expectError("# up: y\n" + HEADER + "# up: y\n", 3, {"after the column header (line 2)", "before the header"}, "up");
}

TEST(HeadTrackParse, MissingOrWrongColumnHeader) {
  expectError("# up: y\ntime,x,y,z,qw,qx,qy,qz\n", 2,
              {"wrong column header 'time,x,y,z,qw,qx,qy,qz'", "expected the line 't,px,py,pz,qw,qx,qy,qz'"});
  expectError("# up: y\nt,px,py,pz,qx,qy,qz,qw\n", 2, {"wrong column header", "'t,px,py,pz,qw,qx,qy,qz'"});
  expectError("# up: y\n0,0,0,0,1,0,0,0\n", 2,
              {"missing column header (found a data row '0,0,0,0,1,0,0,0')", "'t,px,py,pz,qw,qx,qy,qz'"});
  expectError("# up: y\n# no header follows\n", 2, {"missing column header", "'t,px,py,pz,qw,qx,qy,qz'"});
}

TEST(HeadTrackParse, WrongFieldCount) {
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n1,0,0,0,1,0,0\n", 4,
              {"row has 7 fields", "expected 8 (t,px,py,pz,qw,qx,qy,qz)"});
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0,\n", 3, {"row has 9 fields", "expected 8"});
  expectError("# up: y\n" + HEADER + "0 0 0 0 1 0 0 0\n", 3, {"row has 1 fields", "expected 8"});
}

TEST(HeadTrackParse, NonNumericFields) {
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,abc,0,0\n", 3, {"'abc' is not a number", "decimal number"}, "qx");
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n0.5s,0,0,0,1,0,0,0\n", 4, {"'0.5s' is not a number", "seconds"}, "t");
  expectError("# up: y\n" + HEADER + "0,0,,0,1,0,0,0\n", 3, {"empty field", "metres"}, "py");
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0x1\n", 3, {"'0x1' is not a number"}, "qz");
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,1,5\n", 3, {"row has 9 fields"});  // a decimal comma
}

TEST(HeadTrackParse, TimesMustIncreaseStrictly) {
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n1,0,0,0,1,0,0,0\n0.5,0,0,0,1,0,0,0\n", 5,
              {"time 0.5 is not after the previous sample's time 1 (line 4)", "increase strictly"}, "t");
  // Same time, different pose: an error, unlike an exact repeat.
  expectError("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n0,0.1,0,0,1,0,0,0\n", 4,
              {"time 0 is not after the previous sample's time 0 (line 3)"}, "t");
}

TEST(HeadTrackParse, NoValidSample) {
  expectError("# up: y\n" + HEADER, 2, {"no valid sample (0 rows rejected)", "at least one row"});
  expectError("# up: y\n" + HEADER + "0,nan,0,0,1,0,0,0\n1,0,0,0,0,0,0,0\n", 4,
              {"no valid sample (2 rows rejected)", "finite values and a non-zero quaternion"});
}

TEST(HeadTrackParse, NonFiniteAndZeroQuaternionRowsAreRejectedCountedAndSkipped) {
  const HeadTrack t = loadHeadTrack(DATA / "rejected_rows.csv");
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].time, 0.0);
  EXPECT_EQ(t.samples[1].time, 0.3);
  EXPECT_EQ(t.rejectedRows, 5u);
  ASSERT_EQ(t.warnings.size(), 5u);
  const std::string file = (DATA / "rejected_rows.csv").string();
  const int lines[5] = {5, 6, 8, 9, 10};
  const char* why[5] = {"column px: non-finite value 'nan'", "zero quaternion", "repeats line 7",
                        "column py: non-finite value 'inf'", "column qx: non-finite value '-inf'"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(t.warnings[i].rfind(file + ":" + std::to_string(lines[i]) + ": ", 0), 0u) << t.warnings[i];
    EXPECT_NE(t.warnings[i].find(why[i]), std::string::npos) << t.warnings[i];
    EXPECT_NE(t.warnings[i].find("row skipped"), std::string::npos) << t.warnings[i];
  }
  // Never a NaN, and the last good pose holds after the trailing rejected rows.
  for (double time = -1.0; time <= 2.0; time += 0.001) {
    const Pose p = t.poseAt(time);
    ASSERT_TRUE(std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z)) << time;
    ASSERT_TRUE(std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) &&
                std::isfinite(p.orientation.z))
        << time;
  }
  for (double time : {0.3, 0.4, 0.5, 10.0, std::numeric_limits<double>::infinity()}) {
    const Pose p = t.poseAt(time);
    EXPECT_EQ(p.position, t.samples[1].pose.position);
    EXPECT_EQ(p.orientation, t.samples[1].pose.orientation);
  }
  // Across the rejected rows the track interpolates between its good neighbours (t = 0 and 0.3).
  const Pose mid = t.poseAt(0.15);
  EXPECT_LT(angleBetween(lq(mid.orientation), axisAngle({0, 1, 0}, std::numbers::pi_v<LD> / 8)), 1e-12L);
}

TEST(HeadTrackParse, OutOfRangeNumbersAreRejectedNotFatal) {
  const HeadTrack t = parseHeadTrack("# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n1,1e999,0,0,1,0,0,0\n2,0,0,0,1,0,0,0\n", "big.csv");
  EXPECT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.rejectedRows, 1u);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("big.csv:4: column px: '1e999' is out of the range of double"), std::string::npos)
      << t.warnings[0];
}

TEST(HeadTrackParse, WarningsAreCappedButEveryRowIsCounted) {
  std::string text = "# up: y\n" + HEADER + "0,0,0,0,1,0,0,0\n";
  const int bad = static_cast<int>(HeadTrack::MAX_WARNINGS) + 50;
  for (int i = 1; i <= bad; ++i) text += std::to_string(i) + ",nan,0,0,1,0,0,0\n";
  const HeadTrack t = parseHeadTrack(text, "many.csv");
  EXPECT_EQ(t.rejectedRows, static_cast<uint64_t>(bad));
  EXPECT_EQ(t.warnings.size(), HeadTrack::MAX_WARNINGS + 1);
  EXPECT_NE(t.warnings.back().find("counted but not listed"), std::string::npos);
}

TEST(HeadTrackLoad, ReadsAFileAndNamesMissingOnes) {
  const HeadTrack t = loadHeadTrack(DATA / "valid_small.csv");
  EXPECT_EQ(t.file, (DATA / "valid_small.csv").string());
  EXPECT_EQ(t.up, UpAxis::PosY);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.samples[2].pose.position, Vec3d(0.2, 0.60, 0.3));
  EXPECT_EQ(t.description, "A small valid head track for tests/unit/trackers (hand written).");

  const std::filesystem::path missing = DATA / "no_such_track.csv";
  try {
    loadHeadTrack(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(e.problem().find("cannot open the head track file; check the path"), std::string::npos) << e.what();
  }
  try {
    loadHeadTrack(DATA);
    ADD_FAILURE() << "no error for a directory";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(HeadTrackFormat, RoundTripsThroughTheParser) {
  HeadTrack t;
  t.up = UpAxis::NegZ;
  t.description = "line one\n\nup: this is not an up line";
  for (int i = 0; i < 20; ++i) {
    TrackSample s;
    s.time = 0.1 * i - 0.5;
    s.pose.position = Vec3d(std::sin(i), -0.25 * i, 1e3 + i);
    s.pose.orientation = glm::normalize(Quatd(std::cos(0.3 * i), 0.1, std::sin(0.2 * i), -0.4));
    t.samples.push_back(s);
  }
  const std::string csv = formatHeadTrack(t, 9, 9, 12);
  const HeadTrack back = parseHeadTrack(csv, "round.csv");
  EXPECT_EQ(back.up, UpAxis::NegZ);
  EXPECT_EQ(back.description, "line one\n\nnote, up: this is not an up line");
  ASSERT_EQ(back.samples.size(), t.samples.size());
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    EXPECT_NEAR(back.samples[i].time, t.samples[i].time, 0.6e-9);
    EXPECT_NEAR(glm::length(back.samples[i].pose.position - t.samples[i].pose.position), 0.0, 1e-9);
    EXPECT_LT(angleBetween(lq(back.samples[i].pose.orientation), lq(t.samples[i].pose.orientation)), 1e-11L);
  }
  EXPECT_NE(csv.find("# up: -z\nt,px,py,pz,qw,qx,qy,qz\n"), std::string::npos);
}

TEST(HeadTrackWithUp, YUpToZUpTurnsTheGazeFromMinusZToPlusY) {
  // A head 0.65 m up and 0.5 m in front of the origin, looking forward (-z) in a y-up room.
  const HeadTrack y = parseHeadTrack("# up: y\n" + HEADER + "0,0,0.65,-0.5,1,0,0,0\n", "y.csv");
  const HeadTrack z = y.withUp(UpAxis::PosZ);
  EXPECT_EQ(z.up, UpAxis::PosZ);
  ASSERT_EQ(z.samples.size(), 1u);
  // Expected by hand: in the z-up room (x right, y forward, z up) the head is 0.65 m up (+z),
  // 0.5 m forward (+y), looks along +y and its up axis is +z.
  const Pose p = z.samples[0].pose;
  EXPECT_NEAR(p.position.x, 0.0, 1e-15);
  EXPECT_NEAR(p.position.y, 0.5, 1e-15);
  EXPECT_NEAR(p.position.z, 0.65, 1e-15);
  const LVec gaze = rotate(lq(p.orientation), {0, 0, -1});
  const LVec up = rotate(lq(p.orientation), {0, 1, 0});
  const LVec right = rotate(lq(p.orientation), {1, 0, 0});
  EXPECT_NEAR(static_cast<double>(gaze.y), 1.0, 1e-15);
  EXPECT_NEAR(static_cast<double>(up.z), 1.0, 1e-15);
  EXPECT_NEAR(static_cast<double>(right.x), 1.0, 1e-15);
  EXPECT_NE(z.description.find("re-expressed for a room with up +z"), std::string::npos);
}

TEST(HeadTrackWithUp, KeepsTheMotionAndRoundTrips) {
  const HeadTrack y = loadHeadTrack(DATA / "valid_small.csv");
  const HeadTrack same = y.withUp(UpAxis::PosY);
  for (std::size_t i = 0; i < y.samples.size(); ++i) {
    EXPECT_EQ(same.samples[i].pose.position, y.samples[i].pose.position);
    EXPECT_EQ(same.samples[i].pose.orientation, y.samples[i].pose.orientation);
  }
  // A head looking at the left wall (yaw +90 degrees about y) keeps looking along -x after y -> z;
  // the distances between poses and the angles between orientations are unchanged; y -> -y -> y
  // returns to the start.
  for (UpAxis to : {UpAxis::PosZ, UpAxis::NegY, UpAxis::NegZ, UpAxis::PosX, UpAxis::NegX}) {
    const HeadTrack o = y.withUp(to);
    const HeadTrack back = o.withUp(UpAxis::PosY);
    for (std::size_t i = 0; i < y.samples.size(); ++i) {
      EXPECT_LT(glm::length(back.samples[i].pose.position - y.samples[i].pose.position), 1e-15);
      EXPECT_LT(angleBetween(lq(back.samples[i].pose.orientation), lq(y.samples[i].pose.orientation)), 1e-15L);
      // The head's up vector points along the new room's up exactly when it did before.
      const LVec headUp = rotate(lq(o.samples[i].pose.orientation), {0, 1, 0});
      const LVec oldUp = rotate(lq(y.samples[i].pose.orientation), {0, 1, 0});
      const Vec3d roomUp = upVector(to);
      EXPECT_NEAR(static_cast<double>(headUp.x * roomUp.x + headUp.y * roomUp.y + headUp.z * roomUp.z),
                  static_cast<double>(oldUp.y), 1e-15);
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_NEAR(glm::length(o.samples[i].pose.position - o.samples[j].pose.position),
                    glm::length(y.samples[i].pose.position - y.samples[j].pose.position), 1e-15);
        EXPECT_NEAR(static_cast<double>(angleBetween(lq(o.samples[i].pose.orientation), lq(o.samples[j].pose.orientation))),
                    static_cast<double>(angleBetween(lq(y.samples[i].pose.orientation), lq(y.samples[j].pose.orientation))),
                    1e-12);
      }
    }
  }
  const HeadTrack left = parseHeadTrack("# up: y\n" + HEADER + "0,0,0,0,0.7071067811865476,0,0.7071067811865476,0\n", "l.csv");
  const LVec g = rotate(lq(left.withUp(UpAxis::PosZ).samples[0].pose.orientation), {0, 0, -1});
  EXPECT_NEAR(static_cast<double>(g.x), -1.0, 1e-15);
}
