// Point registration (Horn): known transforms recovered exactly, with noise within its expected error, degenerate sets refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/calibration/PointRegistration.h"

namespace cavern {
namespace {

double angleBetween(const Quatd& a, const Quatd& b) {
  const Quatd d = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(Vec3d(d.x, d.y, d.z)), std::fabs(d.w));
}

std::vector<PointPair> pairsFor(const Pose& roomFromTracker, const std::vector<Vec3d>& tracker, double noise,
                                unsigned seed, double scale = 1.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<PointPair> out;
  for (const Vec3d& t : tracker) {
    const Vec3d room = roomFromTracker.position + roomFromTracker.orientation * (scale * t);
    out.push_back({t, room + Vec3d(n(rng), n(rng), n(rng))});
  }
  return out;
}

TEST(PointRegistration, RecoversAKnownTransformFromThreePoints) {
  const Pose truth{Vec3d(1.2, -0.4, 2.5), quatFromAxisAngle(glm::normalize(Vec3d(-0.3, 0.8, 0.2)), 2.4)};
  const auto pairs = pairsFor(truth, {{0, 0, 0}, {1.5, 0, 0}, {0, 0.9, 0.4}}, 0.0, 1);
  const PointRegistration r = registerPoints(pairs);
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_LT(angleBetween(r.roomFromTracker.orientation, truth.orientation), 1e-13);
  EXPECT_LT(glm::length(r.roomFromTracker.position - truth.position), 1e-13);
  EXPECT_LT(r.rmsError, 1e-13);
}

TEST(PointRegistration, WithNoiseTheErrorIsOfTheNoisesOrder) {
  // 12 points spread over a 3 m CAVE, 1 mm noise per axis: the fitted rotation is good to about
  // noise / (spread sqrt(n)) ~ 0.01 degrees; allow 0.05. The rms residual estimates the noise
  // (sqrt(3 (n - 2) / n) * sigma for 3 degrees of freedom per point minus the 6 fitted).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose truth{Vec3d(u(rng), u(rng), u(rng)),
                     quatFromAxisAngle(glm::normalize(Vec3d(u(rng), u(rng), u(rng))), 3.0 * u(rng))};
    std::vector<Vec3d> pts;
    for (int i = 0; i < 12; ++i) pts.push_back(Vec3d(u(rng), u(rng) + 1.5, u(rng)));
    const PointRegistration r = registerPoints(pairsFor(truth, pts, 0.001, 100 + trial));
    ASSERT_TRUE(r.ok);
    EXPECT_LT(angleBetween(r.roomFromTracker.orientation, truth.orientation), 0.05 * M_PI / 180);
    EXPECT_LT(glm::length(r.roomFromTracker.position - truth.position), 0.003);
    EXPECT_GT(r.rmsError, 0.0007);
    EXPECT_LT(r.rmsError, 0.0025);
    EXPECT_GE(r.maxError, r.rmsError);
  }
}

TEST(PointRegistration, EstimatesAUnitMistakeAsScale) {
  const Pose truth{Vec3d(0.1, 0.2, 0.3), quatFromAxisAngle(Vec3d(0, 1, 0), 0.5)};
  // The tracker reported millimetres where metres were expected: room = 0.001 R t + p.
  const auto pairs = pairsFor(truth, {{0, 0, 0}, {1000, 0, 0}, {0, 800, 0}, {200, 300, 1200}}, 0.0, 3, 0.001);
  const PointRegistration r = registerPoints(pairs, true);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.scale, 0.001, 1e-15);
  EXPECT_LT(angleBetween(r.roomFromTracker.orientation, truth.orientation), 1e-12);
  EXPECT_LT(glm::length(r.roomFromTracker.position - truth.position), 1e-12);
}

TEST(PointRegistration, RefusesTooFewCollinearOrNonFinitePoints) {
  const Pose id;
  EXPECT_FALSE(registerPoints(pairsFor(id, {{0, 0, 0}, {1, 0, 0}}, 0.0, 1)).ok);
  const PointRegistration line = registerPoints(pairsFor(id, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-3, -3, -3}}, 0.0, 1));
  EXPECT_FALSE(line.ok);
  EXPECT_NE(line.problem.find("collinear"), std::string::npos);
  auto bad = pairsFor(id, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 0.0, 1);
  bad[1].room.y = std::nan("");
  EXPECT_FALSE(registerPoints(bad).ok);
}

}  // namespace
}  // namespace cavern
