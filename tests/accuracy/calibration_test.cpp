// Check 5, calibration: measured corners that are not exactly a rectangle are repaired by the
// display reader (orthonormalized: lower_left, the lower edge's direction and the height kept) to
// |vr.vu| <= 1e-9 with the residual reported; a fourth-corner residual above 1 px (or
// corner_tolerance_mm) is rejected with a message giving it in mm and px. Residuals are
// recomputed here in long double from the corners as written.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "accuracy_support.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"
#include "config_support.h"

namespace cavern::accuracy {
namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;
const Vec3d HEAD(0.0, 0.65, 0.3);  // the default head, metres

Vec3d unitRandom(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3d v(g(rng), g(rng), g(rng));
    const double l = glm::length(v);
    if (l > 1e-3) return v / l;
  }
}

// A 3 m x 2.25 m, 1920 x 1440 wall (pitch 1.5625 mm both ways) facing the default head from
// 1-3 m away in a random direction, turned a random amount about its normal.
MeasuredWall randomFacingWall(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Quatd q = quatFromAxisAngle(Vec3d(0, 1, 0), (360 * u01(rng) - 180) * DEG) *
                  quatFromAxisAngle(Vec3d(1, 0, 0), (160 * u01(rng) - 80) * DEG) *
                  quatFromAxisAngle(Vec3d(0, 0, 1), (60 * u01(rng) - 30) * DEG);
  const Vec3d vr = q * Vec3d(1, 0, 0), vu = q * Vec3d(0, 1, 0), vn = q * Vec3d(0, 0, 1);
  return rectangleWall(HEAD - (1.0 + 2.0 * u01(rng)) * vn, vr, vu, 3.0, 2.25, 1920, 1440);
}

struct Independent {
  gt::Real fourthMm = 0, planarityMm = 0, angleErrorMm = 0, pitchMm = 0;
  gt::V3 vr, vuGramSchmidt, vn;
  gt::Real height = 0;
};

Independent independent(const MeasuredWall& m) {
  Independent r;
  const gt::V3 ll = toGt(m.lowerLeft), lr = toGt(m.lowerRight), ul = toGt(m.upperLeft), ur = toGt(*m.upperRight);
  const gt::V3 ex = gt::sub(lr, ll), ey = gt::sub(ul, ll);
  const gt::Real exLen = gt::length(ex), eyLen = gt::length(ey);
  const gt::V3 n = gt::cross(ex, ey);
  r.vn = gt::scale(n, 1 / gt::length(n));
  r.vr = gt::scale(ex, 1 / exLen);
  const gt::V3 perp = gt::sub(ey, gt::scale(r.vr, gt::dot(ey, r.vr)));
  r.vuGramSchmidt = gt::scale(perp, 1 / gt::length(perp));
  r.height = eyLen;
  r.fourthMm = 1000 * gt::length(gt::sub(ur, gt::sub(gt::add(lr, ul), ll)));
  r.planarityMm = 1000 * std::abs(gt::dot(r.vn, gt::sub(ur, ll)));
  r.angleErrorMm = 1000 * std::abs(gt::dot(ex, ey)) / exLen;
  r.pitchMm = 1000 * std::min(exLen / m.pixelsX, eyLen / m.pixelsY);
  return r;
}

double maxDiff(const Vec3d& a, const gt::V3& b) { return static_cast<double>(gt::length(gt::sub(toGt(a), b))); }

TEST(AccuracyCalibration, NoisyCornersAreOrthonormalizedWithTheResidualReported) {
  std::mt19937_64 rng(5001);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  ErrorStats dotRvU, residualMm, residualPx, cornerPx;
  FloatPath path(1);
  int repaired = 0;
  for (int i = 0; i < 1500; ++i) {
    MeasuredWall m = randomFacingWall(rng);
    // Survey noise: every corner moved by up to 0.3 mm (so every residual stays under 1 px).
    for (Vec3d* c : {&m.lowerLeft, &m.lowerRight, &m.upperLeft, &*m.upperRight})
      *c += 0.3e-3 * std::cbrt(u01(rng)) * unitRandom(rng);
    const DisplayConfig cfg = parseDisplayConfig(displayJson({m}, HEAD), "noisy.json");
    ASSERT_EQ(cfg.walls.size(), 1u);
    const Screen& s = cfg.walls[0].screen;
    const WallResiduals& res = cfg.walls[0].residuals;
    const Independent ind = independent(m);
    // Repaired basis: orthonormal, right-handed.
    dotRvU.add(std::abs(glm::dot(s.right, s.up)));
    EXPECT_LE(std::abs(glm::dot(s.right, s.up)), 1e-9);
    EXPECT_NEAR(glm::length(s.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(s.right), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(s.up), 1.0, 1e-12);
    EXPECT_LT(glm::length(glm::cross(s.right, s.up) - s.normal), 1e-12);
    // The documented repair: lower_left and lower_right kept, right along the lower edge, up by
    // Gram-Schmidt of the left edge, the left edge's length kept as the height.
    EXPECT_EQ(s.lowerLeft, m.lowerLeft);
    EXPECT_EQ(s.lowerRight, m.lowerRight);
    EXPECT_LT(maxDiff(s.right, ind.vr), 1e-12);
    EXPECT_LT(maxDiff(s.up, ind.vuGramSchmidt), 1e-12);
    EXPECT_LT(maxDiff(s.normal, ind.vn), 1e-12);
    EXPECT_NEAR(s.height, static_cast<double>(ind.height), 1e-12);
    EXPECT_LT(maxDiff(s.upperLeft, gt::add(toGt(m.lowerLeft), gt::scale(ind.vuGramSchmidt, ind.height))), 1e-12);
    // The residuals are reported, and match the independent values.
    ASSERT_TRUE(res.fourthCornerMm && res.fourthCornerPx);
    EXPECT_NEAR(*res.fourthCornerMm, static_cast<double>(ind.fourthMm), 1e-9);
    EXPECT_NEAR(*res.fourthCornerPx, static_cast<double>(ind.fourthMm / ind.pitchMm), 1e-9);
    EXPECT_NEAR(res.planarityMm, static_cast<double>(ind.planarityMm), 1e-9);
    EXPECT_NEAR(res.cornerAngleErrorMm, static_cast<double>(ind.angleErrorMm), 1e-9);
    EXPECT_NEAR(ind.pitchMm, 1.5625L, 1e-3L);  // 1 px at 1.5625 mm, up to the survey noise
    residualMm.add(*res.fourthCornerMm);
    residualPx.add(*res.fourthCornerPx);
    // ... and logged, with the wall's name.
    if (!res.repair.empty()) {
      ++repaired;
      EXPECT_NE(res.repair.find("orthonormalized"), std::string::npos) << res.repair;
    }
    bool logged = false;
    for (const std::string& n : cfg.notes) {
      const auto got = findMmPx(n, "upper_right residual ");
      if (!got || n.find("wall \"wall\"") == std::string::npos) continue;
      logged = true;
      EXPECT_NEAR(got->mm, static_cast<double>(ind.fourthMm), 1e-5 * static_cast<double>(ind.fourthMm)) << n;
      EXPECT_NEAR(got->px, static_cast<double>(ind.fourthMm / ind.pitchMm), 1e-5 * static_cast<double>(ind.fourthMm)) << n;
    }
    EXPECT_TRUE(logged) << "no note giving the residual in mm and px";
    // The repaired rectangle is what is projected: its corners land on the viewport corners.
    WallSpec spec{"repaired", s.lowerLeft, s.lowerRight, s.upperLeft, {}};
    const TestWall w = makeWall(spec, RoomFrame{});
    const Vec3d eye = HEAD + 0.1 * Vec3d(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
    const ViewSpec v = computeViewSpec(s, eye, Eye::Left);
    ASSERT_TRUE(v.visible);
    path.setRoomFromModel(0, w.roomFromWall);
    path.build(v);
    for (int c = 0; c < 4; ++c) {
      const Vec2d px = pixelFromClip(path.clip(0, w.cornersInWall[c]), w);
      cornerPx.add(pixelError(px, gtPixel(w, toGt(eye), w.cornersGt[c])));
    }
  }
  const Figures dot = dotRvU.figures(), mm = residualMm.figures(), px = residualPx.figures(), corners = cornerPx.figures();
  report("check5 |vr.vu| after repair", dot, "");
  report("check5 reported fourth-corner residual (mm)", mm, "mm");
  report("check5 reported fourth-corner residual (px)", px, "px");
  report("check5 repaired walls' corners on the float path (px)", corners, "px");
  EXPECT_GT(repaired, 1400);
  EXPECT_LE(corners.worst, 1e-3);
}

TEST(AccuracyCalibration, FourthCornerBeyondOnePixelIsRejectedWithMmAndPx) {
  std::mt19937_64 rng(5002);
  int rejected = 0, accepted = 0;
  for (int i = 0; i < 300; ++i) {
    MeasuredWall m = randomFacingWall(rng);
    // upper_right off the rectangle by 0.9 .. 3.2 px at 1.5625 mm, in a random direction.
    const double pxOff = 0.9 + 2.3 * (i % 23) / 22.0;
    *m.upperRight += pxOff * 1.5625e-3 * unitRandom(rng);
    const Independent ind = independent(m);
    const double wantMm = static_cast<double>(ind.fourthMm), wantPx = static_cast<double>(ind.fourthMm / ind.pitchMm);
    const std::string text = displayJson({m}, HEAD);
    if (wantPx <= 1.0 - 1e-6) {
      const DisplayConfig cfg = parseDisplayConfig(text, "measured.json");
      ASSERT_TRUE(cfg.walls[0].residuals.fourthCornerPx);
      EXPECT_NEAR(*cfg.walls[0].residuals.fourthCornerPx, wantPx, 1e-9);
      ++accepted;
      continue;
    }
    if (wantPx < 1.0 + 1e-6) continue;  // too close to call in 6-digit messages
    try {
      parseDisplayConfig(text, "measured.json");
      ADD_FAILURE() << "accepted a fourth-corner residual of " << wantPx << " px";
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_EQ(e.path(), "/walls/0/corners/upper_right") << e.what();
      const auto got = findMmPx(e.problem(), "upper_right is ");
      ASSERT_TRUE(got) << e.what();
      EXPECT_NEAR(got->mm, wantMm, 1e-5 * wantMm) << e.what();
      EXPECT_NEAR(got->px, wantPx, 1e-5 * wantPx) << e.what();
      const auto plane = numberBefore(e.problem(), " mm from the plane");
      ASSERT_TRUE(plane) << e.what();
      EXPECT_NEAR(*plane, static_cast<double>(ind.planarityMm), 1e-5 * static_cast<double>(ind.planarityMm) + 1e-9);
    }
  }
  report("check5 fourth-corner residuals > 1 px rejected", rejected);
  report("check5 fourth-corner residuals < 1 px accepted", accepted);
  EXPECT_GT(rejected, 200);
  EXPECT_GT(accepted, 5);
}

TEST(AccuracyCalibration, ConfiguredToleranceInMillimetresReplacesOnePixel) {
  std::mt19937_64 rng(5003);
  for (int i = 0; i < 40; ++i) {
    MeasuredWall m = randomFacingWall(rng);
    const Vec3d dir = unitRandom(rng);
    const double offMm = i % 2 ? 4.9 : 5.1;  // around a 5 mm tolerance (3.2 px at 1.5625 mm)
    *m.upperRight += offMm * 1e-3 * dir;
    const Independent ind = independent(m);
    const std::string text = displayJson({m}, HEAD, 5.0);
    if (offMm < 5) {
      const DisplayConfig cfg = parseDisplayConfig(text, "tol.json");
      EXPECT_NEAR(*cfg.walls[0].residuals.fourthCornerMm, static_cast<double>(ind.fourthMm), 1e-9);
      // The loader's option overrides the file: 2 mm rejects the same corners.
      LoadOptions strict;
      strict.cornerToleranceMm = 2.0;
      EXPECT_THROW(parseDisplayConfig(text, "tol.json", strict), InputError);
      continue;
    }
    try {
      parseDisplayConfig(text, "tol.json");
      ADD_FAILURE() << "accepted " << offMm << " mm with a 5 mm tolerance";
    } catch (const InputError& e) {
      EXPECT_NE(e.problem().find("5 mm (corner_tolerance_mm)"), std::string::npos) << e.what();
      const auto got = findMmPx(e.problem(), "upper_right is ");
      ASSERT_TRUE(got) << e.what();
      EXPECT_NEAR(got->mm, static_cast<double>(ind.fourthMm), 1e-5 * 5.1);
      EXPECT_NEAR(got->px, static_cast<double>(ind.fourthMm / ind.pitchMm), 1e-5 * 3.3);
    }
  }
}

TEST(AccuracyCalibration, DefaultToleranceIsOnePixelAtTheReferencePitchForCoarseWalls) {
  // The reader's default: 1 px at the wall's own (smaller) pitch, but never more than 1 px at the
  // reference pitch (1.5625 mm, 1920 px across 3 m) at which the issue states pixel thresholds.
  // cave4's 3 m / 1024 px walls (2.93 mm pitch) therefore accept at most 1.5625 mm; residuals are
  // reported in mm, in the wall's pixels and in reference pixels.
  std::mt19937_64 rng(5004);
  const double pitchMm = 3000.0 / 1024.0, referenceMm = 3000.0 / 1920.0;
  for (double offMm : {1.5, 1.65, 2.8}) {
    MeasuredWall m = randomFacingWall(rng);
    m.pixelsX = 1024;
    m.pixelsY = 768;
    *m.upperRight += offMm * 1e-3 * unitRandom(rng);
    const std::string text = displayJson({m}, HEAD);
    if (offMm < referenceMm) {
      const DisplayConfig cfg = parseDisplayConfig(text, "cave4like.json");
      EXPECT_NEAR(*cfg.walls[0].residuals.fourthCornerPx, offMm / pitchMm, 1e-9);
      continue;
    }
    try {
      parseDisplayConfig(text, "cave4like.json");
      ADD_FAILURE() << "accepted " << offMm << " mm, more than 1 px at the reference pitch";
    } catch (const InputError& e) {
      const auto got = findMmPx(e.problem(), "upper_right is ");
      ASSERT_TRUE(got) << e.what();
      EXPECT_NEAR(got->mm, offMm, 1e-5 * offMm);
      EXPECT_NEAR(got->px, offMm / pitchMm, 1e-5 * offMm);
      const std::string p = e.problem();
      const size_t at = p.find(" px at the reference pitch of 1.5625 mm");
      ASSERT_NE(at, std::string::npos) << p;
      const size_t start = p.rfind('(', at - 1) + 1;
      EXPECT_NEAR(std::stod(p.substr(start, at - start)), offMm / referenceMm, 1e-5 * offMm) << p;
    }
  }
}

}  // namespace
}  // namespace cavern::accuracy
