// Tests for the MMSys'18 trace reader and its Unity -> cavern orientation conversion (trackers/replay/Mmsys18Trace.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "LongQuat.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/Mmsys18Trace.h"

using namespace cavern;
using namespace cavern_test;

namespace {

const std::filesystem::path ROOT(CAVERN_SOURCE_DIR);
const std::filesystem::path EXCERPT = ROOT / "trackers/data/mmsys18/user1_first60s.txt";
constexpr LD PI = std::numbers::pi_v<LD>;
constexpr LD DEG = PI / 180;

LQuat lq(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }
Quatd dq(const LQuat& q) {
  return Quatd(static_cast<double>(q.w), static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z));
}

// Unity's Euler angles (degrees; Unity applies z, then x, then y, about the fixed axes) as a
// rotation matrix in Unity's own axes, from the documented convention: R = Ry(y) Rx(x) Rz(z).
LMat unityEuler(LD xDeg, LD yDeg, LD zDeg) { return mul(mul(rotY(yDeg * DEG), rotX(xDeg * DEG)), rotZ(zDeg * DEG)); }

// The quaternion of a rotation matrix (Shepperd's method), for building Unity inputs independently.
LQuat fromMatrix(const LMat& m) {
  const LD tr = m[0][0] + m[1][1] + m[2][2];
  LQuat q;
  if (tr > 0) {
    const LD s = std::sqrt(tr + 1) * 2;
    q = {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const LD s = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
    q = {(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] > m[2][2]) {
    const LD s = std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s};
  } else {
    const LD s = std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4};
  }
  return normalized(q);
}

// Gaze of a cavern head (looking along its -z) in the room.
LVec cavernGaze(const Quatd& q) { return rotate(lq(q), {0, 0, -1}); }

void expectError(const std::string& text, int line, std::initializer_list<std::string> parts, const std::string& path = "") {
  try {
    parseMmsys18Trace(text, "trace.txt");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "trace.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.path(), path) << e.what();
    for (const std::string& p : parts) EXPECT_NE(e.problem().find(p), std::string::npos) << "'" << p << "' not in: " << e.what();
  }
}

const std::string HEAD = "timestamp viewpoint w x y z\n";

}  // namespace

TEST(Mmsys18Trace, ReadsTheShippedExcerptRowForRow) {
  const Mmsys18Trace trace = loadMmsys18Trace(EXCERPT);
  // Independent count: every non-empty line after the first is a sample; the first rows repeat
  // one orientation at different times, which is legal.
  std::ifstream in(EXCERPT);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "timestamp viewpoint w x y z");
  std::size_t rows = 0;
  double lastTime = 0, firstW = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    double t, v, w;
    fields >> t >> v >> w;
    if (rows == 0) firstW = w;
    lastTime = t;
    ++rows;
  }
  EXPECT_EQ(rows, 3504u);
  EXPECT_EQ(trace.samples.size(), rows);
  EXPECT_EQ(trace.rejectedRows, 0u);
  EXPECT_EQ(trace.samples.back().time, lastTime);
  EXPECT_NEAR(trace.samples.front().fileOrientation.w, firstW, 1e-15);
  EXPECT_EQ(trace.samples[0].fileOrientation, trace.samples[1].fileOrientation);  // the repeated first sample
  for (std::size_t i = 1; i < trace.samples.size(); ++i) ASSERT_GT(trace.samples[i].time, trace.samples[i - 1].time);

  // As a cavern track: signs made continuous (the file flips them), and real head motion never
  // jumps: at most 25 degrees between neighbouring samples (the largest gap is 0.24 s).
  const HeadTrack track = toHeadTrack(trace, Vec3d(0, 0.65, 0));
  ASSERT_EQ(track.samples.size(), rows);
  int flipsInFile = 0;
  for (std::size_t i = 1; i < track.samples.size(); ++i) {
    if (glm::dot(trace.samples[i].fileOrientation, trace.samples[i - 1].fileOrientation) < 0) ++flipsInFile;
    ASSERT_GE(glm::dot(track.samples[i].pose.orientation, track.samples[i - 1].pose.orientation), 0.0) << i;
    ASSERT_LT(angleBetween(lq(track.samples[i].pose.orientation), lq(track.samples[i - 1].pose.orientation)), 25 * DEG) << i;
    ASSERT_EQ(track.samples[i].pose.position, Vec3d(0, 0.65, 0));
  }
  EXPECT_GT(flipsInFile, 0);
  EXPECT_EQ(track.up, UpAxis::PosY);
}

TEST(Mmsys18Trace, ParseErrorsNameFileLineAndFix) {
  expectError("t v w x y z\n", 1, {"wrong or missing column header 't v w x y z'", "'timestamp viewpoint w x y z'"});
  expectError("0.0 0 1 0 0 0\n", 1, {"wrong or missing column header", "'timestamp viewpoint w x y z'"});
  expectError("", 1, {"empty trace"});
  expectError(HEAD + "0.0 0 1 0 0\n", 2, {"row has 5 fields", "expected 6 separated by spaces"});
  expectError(HEAD + "0.0 0 1 0 0 0 0\n", 2, {"row has 7 fields"});
  expectError(HEAD + "0.0 0 1 0 zero 0\n", 2, {"'zero' is not a number"}, "y");
  expectError(HEAD + "0.0 0.5 1 0 0 0\n", 2, {"'0.5' is not a viewpoint index", "whole number"}, "viewpoint");
  expectError(HEAD + "0.0 0 1 0 0 0\n1.0 0 1 0 0 0.1\n0.5 0 1 0 0 0\n", 4,
              {"time 0.5 is not after the previous sample's time 1 (line 3)", "increase strictly"}, "timestamp");
  expectError(HEAD + "0.0 0 nan 0 0 0\n", 2, {"no valid sample (1 rows rejected)"});
}

TEST(Mmsys18Trace, RejectsNonFiniteZeroAndRepeatedRows) {
  const Mmsys18Trace t = parseMmsys18Trace(HEAD +
                                               "0.0 0 1 0 0 0\n"
                                               "0.0 0 1 0 0 0\n"       // line 3: exact repeat
                                               "0.1 0 nan 0 0 0\n"     // line 4
                                               "0.2 1 0 0 0 0\n"       // line 5: zero quaternion
                                               "0.3 1 0 0 inf 0\n"     // line 6
                                               "0.4 1 -2 0 0 0\n",     // kept, normalized to -1
                                           "trace.txt");
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.rejectedRows, 4u);
  ASSERT_EQ(t.warnings.size(), 4u);
  EXPECT_NE(t.warnings[0].find("trace.txt:3: repeats line 2"), std::string::npos) << t.warnings[0];
  EXPECT_NE(t.warnings[1].find("trace.txt:4: column w: non-finite"), std::string::npos) << t.warnings[1];
  EXPECT_NE(t.warnings[2].find("trace.txt:5: zero quaternion"), std::string::npos) << t.warnings[2];
  EXPECT_NE(t.warnings[3].find("trace.txt:6: column y: non-finite"), std::string::npos) << t.warnings[3];
  EXPECT_EQ(t.samples[1].fileOrientation, Quatd(-1, 0, 0, 0));
  EXPECT_EQ(t.samples[1].viewpoint, 1);
  const HeadTrack h = toHeadTrack(t);
  EXPECT_EQ(h.rejectedRows, 4u);
  EXPECT_EQ(h.samples[1].pose.orientation, Quatd(1, 0, 0, 0));  // sign made continuous
}

TEST(Mmsys18Conversion, UnityToCavernIsTheZMirrorOfTheRotationMatrix) {
  // Independent reference: R' = M R M with M = diag(1, 1, -1), in long double.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 1000; ++k) {
    const LQuat qu = normalized({u(rng), u(rng), u(rng), u(rng)});
    LMat r = matrix(qu);
    for (int i = 0; i < 3; ++i) {
      r[2][i] = -r[2][i];
      r[i][2] = -r[i][2];
    }
    const Quatd qc = cavernFromUnityOrientation(dq(qu));
    EXPECT_LT(maxAbsDiff(matrix(lq(qc)), r), 1e-15L) << k;
  }
}

TEST(Mmsys18Conversion, AUnityYawToTheRightIsACavernYawToTheRight) {
  // Unity: Euler (0, +30, 0) turns the head to the right: its forward +z goes toward +x.
  const LMat unity = unityEuler(0, 30, 0);
  EXPECT_GT(unity[0][2], 0.49L);  // forward's x component = sin 30
  const Quatd qc = cavernFromUnityOrientation(dq(fromMatrix(unity)));
  // cavern: the gaze (-z of the head) also turns to the right (+x) ...
  const LVec g = cavernGaze(qc);
  EXPECT_NEAR(static_cast<double>(g.x), 0.5, 1e-15);
  EXPECT_NEAR(static_cast<double>(g.z), -std::sqrt(3.0) / 2, 1e-15);
  // ... which is a negative rotation of 30 degrees about cavern's +y.
  EXPECT_LT(angleBetween(lq(qc), axisAngle({0, 1, 0}, -30 * DEG)), 1e-15L);
}

TEST(Mmsys18Conversion, UnityPitchDownAndRollKeepTheirMeaning) {
  // Unity Euler x = +20 looks down (forward +z toward -y).
  const LVec down = cavernGaze(cavernFromUnityOrientation(dq(fromMatrix(unityEuler(20, 0, 0)))));
  EXPECT_NEAR(static_cast<double>(down.y), -std::sin(20 * std::numbers::pi / 180), 1e-15);
  EXPECT_LT(down.z, -0.9L);
  // Unity Euler z = +15 lifts the right ear (x toward +y); the cavern head's x axis does the same.
  const Quatd roll = cavernFromUnityOrientation(dq(fromMatrix(unityEuler(0, 0, 15))));
  const LVec rightEar = rotate(lq(roll), {1, 0, 0});
  EXPECT_NEAR(static_cast<double>(rightEar.y), std::sin(15 * std::numbers::pi / 180), 1e-15);
  EXPECT_NEAR(static_cast<double>(cavernGaze(roll).z), -1.0, 1e-15);
}

TEST(Mmsys18Conversion, FileQuaternionsAreBuiltFromUnityEulerAnglesWithZUp) {
  // Rows of the upstream Euler and quaternion files with the same timestamps.
  std::ifstream in(ROOT / "tests/data/tracks/mmsys18_user1_euler_rows.txt");
  ASSERT_TRUE(in) << "tests/data/tracks/mmsys18_user1_euler_rows.txt";
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::istringstream f(line);
    LD t, ex, ey, ez, w, x, y, z;
    f >> t >> ex >> ey >> ez >> w >> x >> y >> z;
    ASSERT_TRUE(f) << line;
    ++rows;
    // The file's convention, as documented: q = Rx(-ex) Rz(ey) Ry(-ez) (radians), z vertical.
    const LMat built = mul(mul(rotX(-ex), rotZ(ey)), rotY(-ez));
    EXPECT_LT(maxAbsDiff(matrix(normalized({w, x, y, z})), built), 1e-12L) << line;
    // In Unity's axes the gaze heading is the Euler yaw (within the pitch/roll ordering
    // difference, about a degree here), and in cavern a negative Unity yaw turns left (+ about +y).
    const Quatd file = glm::normalize(Quatd(static_cast<double>(w), static_cast<double>(x), static_cast<double>(y),
                                            static_cast<double>(z)));
    const LVec fwd = rotate(lq(unityFromMmsys18(file)), {0, 0, 1});
    LD heading = std::atan2(fwd.x, fwd.z) - ey;
    heading = std::remainder(heading, 2 * PI);
    EXPECT_LT(std::fabs(heading), 1.5L * DEG) << line;
    const LVec g = cavernGaze(cavernFromMmsys18(file));
    LD cavernHeading = std::atan2(g.x, -g.z) - ey;  // cavern: right is +x, forward -z
    cavernHeading = std::remainder(cavernHeading, 2 * PI);
    EXPECT_LT(std::fabs(cavernHeading), 1.5L * DEG) << line;
  }
  EXPECT_EQ(rows, 12);
}

TEST(Mmsys18Conversion, SingleAxisRotationsMapExactlyToUnity) {
  for (LD a : {-170.0L, -60.0L, -5.0L, 10.0L, 89.0L, 135.0L}) {
    const LD r = a * DEG;
    // yaw alone: the file's Rz(yaw) is Unity's Ry(yaw); pitch: Rx(-pitch) -> Rx(pitch); roll: Ry(-roll) -> Rz(roll).
    EXPECT_LT(maxAbsDiff(matrix(lq(unityFromMmsys18(dq(fromMatrix(rotZ(r)))))), unityEuler(0, a, 0)), 1e-15L) << a;
    EXPECT_LT(maxAbsDiff(matrix(lq(unityFromMmsys18(dq(fromMatrix(rotX(-r)))))), unityEuler(a, 0, 0)), 1e-15L) << a;
    EXPECT_LT(maxAbsDiff(matrix(lq(unityFromMmsys18(dq(fromMatrix(rotY(-r)))))), unityEuler(0, 0, a)), 1e-15L) << a;
  }
  // cavernFromMmsys18 is the composition.
  const Quatd q = glm::normalize(Quatd(0.7, -0.2, 0.3, 0.6));
  EXPECT_EQ(cavernFromMmsys18(q), cavernFromUnityOrientation(unityFromMmsys18(q)));
}

TEST(Mmsys18Conversion, RealYawLeftBecomesCavernYawLeft) {
  // At 3.839 s user 1 has turned 60 degrees to the left (Unity Euler y = -60.1 degrees in the
  // upstream Euler file): in cavern the gaze points forward-left (-x, -z).
  const Mmsys18Trace trace = loadMmsys18Trace(EXCERPT);
  const HeadTrack track = toHeadTrack(trace);
  const LVec g = cavernGaze(track.poseAt(3.8390045166015625).orientation);
  EXPECT_NEAR(static_cast<double>(std::atan2(-g.x, -g.z) / DEG), 60.1, 1.0);
}
