// Track format recognition by content and the repair report, against counts taken from the raw text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/trackers/Mmsys18Trace.h"
#include "cavern/trackers/TrackFormat.h"

namespace cavern {
namespace {

const std::string SRC = CAVERN_SOURCE_DIR;
const std::string EXCERPT = SRC + "/trackers/data/mmsys18/user1_first60s.txt";

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Independent count from the text: rows (after the header) whose four quaternion fields are the
// same strings as the previous row's while the time differs, and rows whose quaternion has a
// negative dot product with the previous row's.
struct RawCounts {
  std::size_t rows = 0, repeats = 0, flips = 0, exactDuplicates = 0;
};
RawCounts countRaw(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  RawCounts c;
  std::vector<std::string> prev;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::vector<std::string> v(6);
    for (auto& s : v) f >> s;
    ++c.rows;
    if (!prev.empty()) {
      const bool sameQ = std::equal(v.begin() + 2, v.end(), prev.begin() + 2);
      if (sameQ && v[0] == prev[0]) {
        ++c.exactDuplicates;
        continue;
      }
      if (sameQ) ++c.repeats;
      double dot = 0;
      for (int i = 2; i < 6; ++i) dot += std::stod(v[i]) * std::stod(prev[i]);
      if (dot < 0) ++c.flips;
    }
    prev = v;
  }
  return c;
}

TEST(TrackFormat, RecognisesFormatsByContent) {
  EXPECT_EQ(detectTrackFormat(readText(SRC + "/tests/data/tracks/valid_small.csv")), TrackFormat::CavernCsv);
  EXPECT_EQ(detectTrackFormat(readText(SRC + "/trackers/data/default_track.csv")), TrackFormat::CavernCsv);
  EXPECT_EQ(detectTrackFormat(readText(EXCERPT)), TrackFormat::Mmsys18);
  EXPECT_EQ(detectTrackFormat("\xEF\xBB\xBF\r\n\ntimestamp  viewpoint\tw x y z\r\n"), TrackFormat::Mmsys18);
  EXPECT_EQ(detectTrackFormat("t, px, py, pz, qw, qx, qy, qz\n"), TrackFormat::CavernCsv);
  EXPECT_FALSE(detectTrackFormat("").has_value());
  EXPECT_FALSE(detectTrackFormat("time,x,y,z\n0,1,2,3\n").has_value());
  EXPECT_FALSE(detectTrackFormat(std::string("\0\1\2", 3)).has_value());
}

TEST(TrackFormat, UnknownFormatNamesFileLineAndTheKnownFormats) {
  try {
    parseAnyTrack("\n\nsomething else\n", "odd.txt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "odd.txt");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.problem().find("MMSys'18"), std::string::npos);
    EXPECT_NE(e.problem().find("t,px,py,pz,qw,qx,qy,qz"), std::string::npos);
  }
  // A recognised format's own errors come through with their line.
  try {
    parseAnyTrack("timestamp viewpoint w x y z\n0 0 1 0 0 0\n0.1 0 1 0 0\n", "short.txt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(TrackFormat, Mmsys18ExcerptIsConvertedAndRepaired) {
  const std::string text = readText(EXCERPT);
  const RawCounts raw = countRaw(text);
  TrackLoadOptions o;
  o.roomPosition = Vec3d(0.0, 0.65, 0.1);
  const LoadedTrack t = loadAnyTrack(EXCERPT, o);
  EXPECT_EQ(t.report.format, TrackFormat::Mmsys18);
  EXPECT_EQ(t.report.rejectedRows, raw.exactDuplicates);
  EXPECT_EQ(t.report.repeatedSamples, raw.repeats);
  EXPECT_GT(raw.repeats, 100u);  // the excerpt has many held samples
  EXPECT_EQ(t.report.signFlips, raw.flips);
  EXPECT_GT(raw.flips, 0u);
  EXPECT_EQ(t.report.samplesKept, raw.rows - raw.exactDuplicates - raw.repeats);
  EXPECT_EQ(t.track.samples.size(), t.report.samplesKept);
  EXPECT_TRUE(t.report.repaired());
  // Dropping held samples only lengthens intervals: the first (0 -> 0.111 held -> 0.353) is now the longest.
  double longest = 0;
  for (std::size_t i = 1; i < t.track.samples.size(); ++i)
    longest = std::max(longest, t.track.samples[i].time - t.track.samples[i - 1].time);
  EXPECT_EQ(t.report.longestGap, longest);
  EXPECT_NEAR(t.report.longestGap, 0.353, 0.001);
  // Every kept sample: position fixed, orientation the file's quaternion in cavern's frame,
  // on the previous sample's hemisphere.
  const Mmsys18Trace trace = parseMmsys18Trace(text, EXCERPT);
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.track.samples.size(); ++i) {
    const TrackSample& s = t.track.samples[i];
    while (trace.samples[j].time != s.time) ++j;
    EXPECT_EQ(s.pose.position, o.roomPosition);
    EXPECT_NEAR(std::fabs(glm::dot(s.pose.orientation, cavernFromMmsys18(trace.samples[j].fileOrientation))), 1.0, 1e-15);
    if (i > 0) {
      EXPECT_GT(glm::dot(s.pose.orientation, t.track.samples[i - 1].pose.orientation), 0.0);
    }
  }
  EXPECT_NE(t.report.summary().find("mmsys18"), std::string::npos);
}

TEST(TrackFormat, RepeatsCanBeKeptAndANeckLeverMovesTheHead) {
  TrackLoadOptions o;
  o.repeats = TrackLoadOptions::Repeats::Keep;
  o.roomPosition = Vec3d(0.0, 0.5, 0.0);
  o.neckLever = Vec3d(0.0, 0.1, -0.08);
  const LoadedTrack t = loadAnyTrack(EXCERPT, o);
  EXPECT_EQ(t.report.repeatedSamples, 0u);
  for (const TrackSample& s : t.track.samples) {
    const Vec3d want = o.roomPosition + s.pose.orientation * o.neckLever;
    ASSERT_LT(glm::length(s.pose.position - want), 1e-15);
    ASSERT_NEAR(glm::length(s.pose.position - o.roomPosition), glm::length(o.neckLever), 1e-15);
  }
}

TEST(TrackFormat, CavernCsvCountsItsRepairs) {
  const LoadedTrack a = loadAnyTrack(SRC + "/tests/data/tracks/valid_small.csv");
  EXPECT_EQ(a.report.format, TrackFormat::CavernCsv);
  EXPECT_EQ(a.report.signFlips, 1u);  // README: one sign-flipped quaternion
  EXPECT_EQ(a.report.samplesKept, 3u);
  EXPECT_EQ(a.report.gaps, 2u);  // 0.5 s apart
  const LoadedTrack b = loadAnyTrack(SRC + "/tests/data/tracks/rejected_rows.csv");
  EXPECT_EQ(b.report.rejectedRows, 5u);  // README: lines 5, 6, 8, 9, 10
  EXPECT_EQ(b.report.warnings.size(), 5u);
  TrackLoadOptions z;
  z.roomUp = UpAxis::PosZ;
  const LoadedTrack c = loadAnyTrack(SRC + "/tests/data/tracks/valid_small.csv", z);
  EXPECT_EQ(c.track.up, UpAxis::PosZ);
  EXPECT_NEAR(c.track.samples[0].pose.position.z, 0.65, 1e-15);  // y-up height became z
}

TEST(TrackFormat, GapsAreReportedNotFilled) {
  const std::string text =
      "timestamp viewpoint w x y z\n0 0 1 0 0 0\n0.02 0 0.99 0.1 0 0\n0.32 0 0.98 0.2 0 0\n0.34 0 -0.97 -0.3 0 0\n";
  const LoadedTrack t = parseAnyTrack(text, "gap.txt");
  EXPECT_EQ(t.report.gaps, 1u);
  EXPECT_NEAR(t.report.longestGap, 0.30, 1e-12);
  EXPECT_NEAR(t.report.longestGapAt, 0.02, 1e-12);
  EXPECT_EQ(t.report.signFlips, 1u);
  EXPECT_EQ(t.track.samples.size(), 4u);
}

}  // namespace
}  // namespace cavern
