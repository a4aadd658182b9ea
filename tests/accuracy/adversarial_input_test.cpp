// Stress test, adversarial input: collinear, coincident, swapped, non-planar and noisy corners are
// rejected or repaired with a logged reason; NaN and Inf pose samples are rejected and the last
// good pose holds; non-unit and sign-flipped quaternions give the same view; a head 5 m outside
// the room is valid. Never a NaN matrix or an inverted wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "accuracy_support.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"
#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/ReplaySource.h"
#include "config_support.h"

namespace cavern::accuracy {
namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;
const Vec3d HEAD(0.0, 0.65, 0.3);

Vec3d unitRandom(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3d v(g(rng), g(rng), g(rng));
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

MeasuredWall randomFacingWall(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Quatd q = quatFromAxisAngle(Vec3d(0, 1, 0), (360 * u01(rng) - 180) * DEG) *
                  quatFromAxisAngle(Vec3d(1, 0, 0), (160 * u01(rng) - 80) * DEG) *
                  quatFromAxisAngle(Vec3d(0, 0, 1), (60 * u01(rng) - 30) * DEG);
  return rectangleWall(HEAD - (1.0 + 2.0 * u01(rng)) * (q * Vec3d(0, 0, 1)), q * Vec3d(1, 0, 0), q * Vec3d(0, 1, 0),
                       3.0, 2.25, 1920, 1440);
}

// The problem text of the InputError that reading `m` must raise; empty (and a test failure) if
// it loads. The error must name the file, a line and a JSON path.
std::string rejection(const MeasuredWall& m, const char* what) {
  try {
    parseDisplayConfig(displayJson({m}, HEAD), "adversarial.json");
    ADD_FAILURE() << what << ": loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "adversarial.json");
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_FALSE(e.path().empty()) << e.what();
    return e.problem();
  }
  return {};
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// Largest absolute difference between two views' fields.
double viewDifference(const ViewSpec& a, const ViewSpec& b) {
  double d = std::abs(a.left - b.left);
  for (double x : {a.right - b.right, a.bottom - b.bottom, a.top - b.top, a.nearPlane - b.nearPlane,
                   a.distance - b.distance})
    d = std::max(d, std::abs(x));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      d = std::max({d, std::abs(a.eyeFromRoom[c][r] - b.eyeFromRoom[c][r]), std::abs(a.clipFromEye[c][r] - b.clipFromEye[c][r])});
  for (int p = 0; p < 5; ++p)
    d = std::max({d, glm::length(a.roomPlanes[p].normal - b.roomPlanes[p].normal),
                  std::abs(a.roomPlanes[p].offset - b.roomPlanes[p].offset)});
  return d + glm::length(a.eyeInRoom - b.eyeInRoom) + (a.visible != b.visible ? 1.0 : 0.0);
}

// Checks one view of a wall from an eye: finite; visible exactly when the truth says the eye is in
// front; if visible, a proper (unmirrored) frustum whose corners land on the viewport's corners
// within 1e-3 px (for eyes at least 1e-5 m away); if not, nothing that could draw.
struct ViewAudit {
  std::size_t views = 0, visible = 0, hidden = 0, failures = 0;
  ErrorStats corners;
};
void auditView(const TestWall& w, const Vec3d& eye, const gt::V3& eyeGt, Eye which, FloatPath& path, ViewAudit& a) {
  const ViewSpec v = computeViewSpec(w.screen, eye, which);
  ++a.views;
  if (!allFinite(v)) {
    ++a.failures;
    ADD_FAILURE() << w.name << ": non-finite view";
    return;
  }
  const double dGt = static_cast<double>(gt::eyeDistance(w.raw, eyeGt));
  if (std::abs(dGt - MIN_VISIBLE_DISTANCE) < 1e-12) return;
  const bool shouldSee = dGt > MIN_VISIBLE_DISTANCE;
  if (v.visible != shouldSee) {
    ++a.failures;
    ADD_FAILURE() << w.name << ": visible " << v.visible << " at distance " << dGt;
    return;
  }
  if (!v.visible) {
    ++a.hidden;
    if (v.clipFromEye != Mat4d(1.0) || v.eyeFromRoom != Mat4d(1.0) || v.left != 0 || v.right != 0) {
      ++a.failures;
      ADD_FAILURE() << w.name << ": a hidden wall still has a frustum";
    }
    return;
  }
  ++a.visible;
  const double det = glm::determinant(Mat3d(v.eyeFromRoom));
  if (!(std::abs(det - 1) < 1e-12) || !(v.clipFromEye[0][0] > 0) || !(v.clipFromEye[1][1] > 0) || !(v.nearPlane <= 0.5 * v.distance)) {
    ++a.failures;
    ADD_FAILURE() << w.name << ": inverted or near-clipped frustum, det " << det;
  }
  if (dGt < 1e-5) return;
  path.setRoomFromModel(0, w.roomFromWall);
  path.build(v);
  for (int c = 0; c < 4; ++c) {
    const Vec2d px = pixelFromClip(path.clip(0, w.cornersInWall[c]), w);
    a.corners.add(std::max(pixelError(px, gtPixel(w, eyeGt, w.cornersGt[c])),
                           std::hypot(px.x - w.expectedCornerPx[c][0], px.y - w.expectedCornerPx[c][1])));
  }
}

TestWall testWallOf(const std::string& name, const Screen& s) {
  return makeWall(WallSpec{name, s.lowerLeft, s.lowerRight, s.upperLeft, {}}, RoomFrame{});
}

TEST(AccuracyAdversarial, CornerMistakesAreRejectedWithTheirReason) {
  std::mt19937_64 rng(9001);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int noisyRejected = 0, noisyRepaired = 0;
  for (int i = 0; i < 100; ++i) {
    const MeasuredWall good = randomFacingWall(rng);
    {
      MeasuredWall m = good;
      m.lowerRight = m.lowerLeft;
      const std::string p = rejection(m, "coincident lower_left/lower_right");
      EXPECT_TRUE(contains(p, "lower_left and lower_right coincide")) << p;
      m = good;
      m.upperLeft = m.lowerLeft;
      const std::string q = rejection(m, "coincident lower_left/upper_left");
      EXPECT_TRUE(contains(q, "lower_left and upper_left coincide")) << q;
    }
    {
      MeasuredWall m = good;
      m.upperLeft = m.lowerLeft + (0.2 + 0.6 * u01(rng)) * (m.lowerRight - m.lowerLeft);
      const std::string p = rejection(m, "collinear");
      EXPECT_TRUE(contains(p, "collinear")) << p;
    }
    {
      MeasuredWall m = good;  // lower_left and lower_right exchanged
      std::swap(m.lowerLeft, m.lowerRight);
      const std::string p = rejection(m, "swapped lower corners");
      EXPECT_TRUE(contains(p, "faces away")) << p;
      EXPECT_TRUE(contains(p, "would be shown mirrored")) << p;
      EXPECT_TRUE(contains(p, "lower_left and lower_right look swapped")) << p;
      m = good;  // corners named as seen from behind: left and right exchanged
      std::swap(m.lowerLeft, m.lowerRight);
      std::swap(m.upperLeft, *m.upperRight);
      const std::string q = rejection(m, "mirrored corners");
      EXPECT_TRUE(contains(q, "faces away")) << q;
      EXPECT_TRUE(contains(q, "left and right look exchanged")) << q;
    }
    {
      MeasuredWall m = good;  // upper_right 5 mm off the plane of the other three
      const Vec3d n = glm::normalize(glm::cross(m.lowerRight - m.lowerLeft, m.upperLeft - m.lowerLeft));
      const double off = (u01(rng) < 0.5 ? -5e-3 : 5e-3);
      *m.upperRight += off * n;
      const std::string p = rejection(m, "non-planar");
      EXPECT_TRUE(contains(p, "upper_right does not complete a rectangle")) << p;
      const auto plane = numberBefore(p, " mm from the plane");
      ASSERT_TRUE(plane) << p;
      EXPECT_NEAR(*plane, 5.0, 1e-4) << p;
      const auto mmpx = findMmPx(p, "upper_right is ");
      ASSERT_TRUE(mmpx) << p;
      EXPECT_NEAR(mmpx->px, 5.0 / 1.5625, 1e-4) << p;
    }
    {
      // 5 mm survey noise on every corner: rejected when a residual exceeds 1 px (1.5625 mm),
      // otherwise repaired and logged. Either way the reason carries the residual.
      MeasuredWall m = good;
      for (Vec3d* c : {&m.lowerLeft, &m.lowerRight, &m.upperLeft, &*m.upperRight}) *c += 5e-3 * unitRandom(rng);
      const Vec3d ex = m.lowerRight - m.lowerLeft, ey = m.upperLeft - m.lowerLeft;
      const double angleMm = 1000 * std::abs(glm::dot(ex, ey)) / glm::length(ex);
      const double fourthMm = 1000 * glm::length(*m.upperRight - (m.lowerRight + ey));
      const double pitchMm = 1000 * std::min(glm::length(ex) / 1920, glm::length(ey) / 1440);
      if (angleMm > pitchMm * (1 + 1e-6) || fourthMm > pitchMm * (1 + 1e-6)) {
        const std::string p = rejection(m, "5 mm noise");
        EXPECT_TRUE(contains(p, "not a rectangle") || contains(p, "does not complete a rectangle")) << p;
        EXPECT_TRUE(contains(p, "more than the tolerance of")) << p;
        ++noisyRejected;
      } else if (angleMm < pitchMm * (1 - 1e-6) && fourthMm < pitchMm * (1 - 1e-6)) {
        const DisplayConfig cfg = parseDisplayConfig(displayJson({m}, HEAD), "adversarial.json");
        ASSERT_EQ(cfg.notes.size(), 1u);
        EXPECT_TRUE(contains(cfg.notes[0], "orthonormalized")) << cfg.notes[0];
        ++noisyRepaired;
      }
    }
  }
  report("adversarial: 5 mm-noise corner sets rejected", noisyRejected);
  report("adversarial: 5 mm-noise corner sets within 1 px, repaired", noisyRepaired);
  EXPECT_GT(noisyRejected, 80);
}

TEST(AccuracyAdversarial, RepairedNoisyAndNonPlanarCornersNeverGiveNaNOrAnInvertedWall) {
  std::mt19937_64 rng(9002);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  FloatPath path(1);
  ViewAudit audit;
  for (int i = 0; i < 200; ++i) {
    MeasuredWall m = randomFacingWall(rng);
    for (Vec3d* c : {&m.lowerLeft, &m.lowerRight, &m.upperLeft}) *c += 0.25e-3 * unitRandom(rng);
    const Vec3d n = glm::normalize(glm::cross(m.lowerRight - m.lowerLeft, m.upperLeft - m.lowerLeft));
    *m.upperRight = m.lowerRight + (m.upperLeft - m.lowerLeft) + 0.5e-3 * n;  // 0.5 mm out of plane
    const DisplayConfig cfg = parseDisplayConfig(displayJson({m}, HEAD), "repaired.json");
    ASSERT_EQ(cfg.notes.size(), 1u);
    EXPECT_TRUE(contains(cfg.notes[0], "orthonormalized")) << cfg.notes[0];
    const auto plane = numberBefore(cfg.notes[0], " mm, accepted");
    ASSERT_TRUE(plane) << cfg.notes[0];
    EXPECT_NEAR(*plane, 0.5, 1e-5) << cfg.notes[0];
    EXPECT_NEAR(cfg.walls[0].residuals.planarityMm, 0.5, 1e-9);
    // The repaired rectangle seen from anywhere in a 6 m box around it, in front and behind.
    const TestWall w = testWallOf("repaired", cfg.walls[0].screen);
    for (int k = 0; k < 200; ++k) {
      const Vec3d eye = w.screen.centre() + 3.0 * Vec3d(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
      auditView(w, eye, toGt(eye), k % 2 ? Eye::Right : Eye::Left, path, audit);
    }
  }
  const Figures f = audit.corners.figures();
  report("adversarial: repaired walls, visible views", static_cast<double>(audit.visible));
  report("adversarial: repaired walls, hidden views (eye behind)", static_cast<double>(audit.hidden));
  report("adversarial: repaired walls, corner identity (px)", f, "px");
  EXPECT_EQ(audit.failures, 0u);
  EXPECT_GT(audit.visible, 10000u);
  EXPECT_GT(audit.hidden, 10000u);
  EXPECT_LE(f.worst, 1e-3);
}

const char* TRACK_HEADER = "# up: y\nt,px,py,pz,qw,qx,qy,qz\n";

std::string trackRow(double t, const Vec3d& p, const Quatd& q) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, p.x, p.y, p.z, q.w, q.x, q.y,
                q.z);
  return buf;
}

Pose walkPose(int i) {
  return Pose{Vec3d(0.1 * i, 0.65, 0.3 - 0.05 * i), quatFromAxisAngle(Vec3d(0, 1, 0), 5.0 * i * DEG)};
}

TEST(AccuracyAdversarial, NaNAndInfPoseSamplesAreRejectedAndTheLastGoodPoseHolds) {
  std::string text = TRACK_HEADER;
  for (int i = 0; i <= 10; ++i) {
    text += trackRow(0.1 * i, walkPose(i).position, walkPose(i).orientation);
    if (i == 5) text += "0.55,nan,0.65,0.3,1,0,0,0\n";  // a dropout in the middle
  }
  text += "1.1,0,inf,0,1,0,0,0\n1.2,0,0,0,1,-inf,0,0\n1.3,0,0,0,nan,0,0,0\n1.4,1e999,0,0,1,0,0,0\n";  // at the end
  const HeadTrack track = parseHeadTrack(text, "dropouts.csv");
  ASSERT_EQ(track.samples.size(), 11u);
  EXPECT_EQ(track.rejectedRows, 5u);
  ASSERT_EQ(track.warnings.size(), 5u);
  for (const std::string& w : track.warnings) EXPECT_TRUE(contains(w, "dropouts.csv:")) << w;
  const DisplayConfig cave4 = loadDisplayConfig(std::filesystem::path(CAVERN_SOURCE_DIR) / "display_configs/cave4.json");
  ReplaySource replay(track);
  const Pose last = track.samples.back().pose;
  std::size_t views = 0;
  for (int f = 0; f <= 2000; ++f) {
    const double t = 0.001 * f;  // 0 .. 2 s, past the rejected rows at the end
    const PoseSample s = replay.sample(t);
    ASSERT_TRUE(s.valid) << t;
    ASSERT_TRUE(isFinite(s.pose.position) && std::isfinite(s.pose.orientation.w) && std::isfinite(s.pose.orientation.x) &&
                std::isfinite(s.pose.orientation.y) && std::isfinite(s.pose.orientation.z))
        << t;
    if (t >= 1.0) {  // the last good pose holds
      EXPECT_EQ(s.pose.position, last.position) << t;
      EXPECT_EQ(s.pose.orientation, last.orientation) << t;
    }
    const Viewer viewer{s.pose, cave4.viewer.eyes};
    for (const WallConfig& w : cave4.walls)
      for (Eye e : {Eye::Left, Eye::Right}) {
        const ViewSpec v = computeViewSpec(w.screen, viewer.eyeInRoom(e), e, cave4.viewer.nearCap);
        ASSERT_TRUE(allFinite(v)) << t << " " << w.name;
        ASSERT_TRUE(v.visible) << t << " " << w.name;
        ++views;
      }
  }
  // Across the dropout at 0.55 s the pose is the good neighbours' interpolation.
  const Pose mid = replay.sample(0.55).pose;
  EXPECT_LT(glm::length(mid.position - 0.5 * (walkPose(5).position + walkPose(6).position)), 1e-12);
  report("adversarial: views from a track with NaN/Inf rows, all finite", static_cast<double>(views));
}

TEST(AccuracyAdversarial, NonUnitQuaternionsAreNormalizedAndSignFlippedOnesGiveTheSameView) {
  std::mt19937_64 rng(9003);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const DisplayConfig cave4 = loadDisplayConfig(std::filesystem::path(CAVERN_SOURCE_DIR) / "display_configs/cave4.json");
  double worstNorm = 0, worstScaled = 0, worstFlip = 0;
  for (int i = 0; i < 500; ++i) {
    const Quatd q = randomRotation(rng);
    const Vec3d position(2 * u01(rng) - 1, 0.65 + 0.5 * u01(rng), 2 * u01(rng) - 1);
    // The tracker writes the same rotation scaled (non-unit) and sign-flipped.
    const double scale = std::pow(10.0, 6 * u01(rng) - 3);  // 1e-3 .. 1e3
    const Quatd scaled = (i % 2 ? -scale : scale) * q;
    const HeadTrack track = parseHeadTrack(std::string(TRACK_HEADER) + trackRow(0, position, q) +
                                               trackRow(1, position, scaled) + trackRow(2, position, -q),
                                           "quaternions.csv");
    ASSERT_EQ(track.samples.size(), 3u);
    ASSERT_EQ(track.rejectedRows, 0u);
    std::vector<Pose> poses;
    for (const TrackSample& s : track.samples) {
      worstNorm = std::max(worstNorm, std::abs(glm::length(s.pose.orientation) - 1.0));
      poses.push_back(s.pose);
    }
    poses.push_back(Pose{position, -q});  // a sign-flipped pose handed straight to the engine
    const Viewer reference{Pose{position, q}, cave4.viewer.eyes};
    for (const WallConfig& w : cave4.walls)
      for (Eye e : {Eye::Left, Eye::Right}) {
        const ViewSpec ref = computeViewSpec(w.screen, reference.eyeInRoom(e), e);
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const ViewSpec v = computeViewSpec(w.screen, Viewer{poses[k], cave4.viewer.eyes}.eyeInRoom(e), e);
          const double diff = viewDifference(ref, v);
          (k == 3 ? worstFlip : worstScaled) = std::max(k == 3 ? worstFlip : worstScaled, diff);
        }
      }
  }
  report("adversarial: | |q| - 1 | of parsed quaternions", worstNorm);
  report("adversarial: view difference, scaled/flipped quaternions through the track reader", worstScaled);
  report("adversarial: view difference, q vs -q handed to the engine", worstFlip);
  EXPECT_LE(worstNorm, 1e-15);
  EXPECT_LE(worstScaled, 1e-12);
  EXPECT_LE(worstFlip, 1e-15);
}

TEST(AccuracyAdversarial, AHeadFiveMetresOutsideTheRoomIsValid) {
  const DisplayConfig cave4 = loadDisplayConfig(std::filesystem::path(CAVERN_SOURCE_DIR) / "display_configs/cave4.json");
  std::mt19937_64 rng(9004);
  // 5 m beyond each wall, beyond the open back, above the open top.
  std::vector<std::pair<std::string, Vec3d>> places;
  for (const WallConfig& w : cave4.walls)
    places.push_back({"behind " + w.name, w.screen.centre() - 5.0 * w.screen.normal});
  places.push_back({"behind the open back", Vec3d(0.0, 0.65, 1.5 + 5.0)});
  places.push_back({"above the open top", Vec3d(0.0, 1.25 + 5.0, 0.0)});
  FloatPath path(1);
  ViewAudit audit;
  for (const auto& [where, head] : places) {
    std::size_t hiddenHere = 0, viewsHere = 0;
    for (int i = 0; i < 500; ++i) {
      const Viewer viewer{Pose{head, randomRotation(rng)}, cave4.viewer.eyes};
      for (const WallConfig& wc : cave4.walls) {
        const TestWall w = testWallOf(wc.name, wc.screen);
        for (Eye e : {Eye::Left, Eye::Right}) {
          const std::size_t before = audit.hidden;
          auditView(w, viewer.eyeInRoom(e), toGt(viewer.eyeInRoom(e)), e, path, audit);
          hiddenHere += audit.hidden - before;
          ++viewsHere;
          // The wall the head is 5 m behind is never visible.
          if (where == "behind " + wc.name) {
            EXPECT_EQ(audit.hidden - before, 1u) << where;
          }
        }
      }
    }
    report("adversarial: head 5 m outside, " + where + ": hidden views of " + std::to_string(viewsHere),
           static_cast<double>(hiddenHere));
  }
  // Corner accuracy from out here is reported, not asserted: the side walls seen from beyond the
  // open back are 5-8 m along their own plane, the eye 1.7-2.7 wall widths beside the wall, which
  // is AccuracyCornerIdentity.EyesBesideTheWall's case.
  const Figures f = audit.corners.figures();
  report("adversarial: head 5 m outside, corner identity of visible walls (px)", f, "px");
  EXPECT_EQ(audit.failures, 0u);
  EXPECT_GT(audit.visible, 0u);
}

}  // namespace
}  // namespace cavern::accuracy
