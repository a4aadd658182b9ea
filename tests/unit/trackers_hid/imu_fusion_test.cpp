// The orientation fusion filter against analytic references: exact integration, tilt convergence, yaw kept.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/hid/ImuOrientationFusion.h"

namespace cavern::hid {
namespace {

constexpr double G = 9.80665;

Vec3d rodrigues(const Vec3d& k, double a, const Vec3d& v) {
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1.0 - std::cos(a));
}

double angleBetween(const Vec3d& a, const Vec3d& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(ImuFusion, ConstantRateIntegratesToTheAnalyticRotation) {
  const Vec3d axis = glm::normalize(Vec3d(0.3, -0.8, 0.52));
  const double rate = 2.3;  // rad/s
  ImuOrientationFusion f;
  for (int i = 0; i < 1500; ++i) f.update(1e-3, axis * rate, Vec3d(0.0));  // no gravity: never "still"
  EXPECT_EQ(f.corrections(), 0u);
  const double angle = rate * 1.5;
  for (const Vec3d& v : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)}) {
    const Vec3d got = f.worldFromSensor() * v;
    const Vec3d want = rodrigues(axis, angle, v);
    EXPECT_NEAR(glm::length(got - want), 0.0, 1e-10);
  }
}

TEST(ImuFusion, RotatingSensorKeepsItsTiltErrorUncorrected) {
  // Above the still rate nothing corrects, even with gravity present.
  ImuOrientationFusion f;
  for (int i = 0; i < 500; ++i) f.update(1e-3, Vec3d(0, 0.5, 0), Vec3d(0, G, 0));
  EXPECT_EQ(f.corrections(), 0u);
}

TEST(ImuFusion, TiltConvergesToGravityAndKeepsYaw) {
  // The sensor is physically tilted 20 degrees about X and yawed 30 degrees: it measures gravity
  // (reaction, +Y up) rotated into its own frame. The filter starts at identity.
  const Quatd yaw = quatFromAxisAngle(Vec3d(0, 1, 0), 30.0 * std::numbers::pi / 180.0);
  const Quatd tilt = quatFromAxisAngle(Vec3d(1, 0, 0), 20.0 * std::numbers::pi / 180.0);
  const Quatd truth = yaw * tilt;  // worldFromSensor
  const Vec3d measured = glm::inverse(truth) * Vec3d(0, G, 0);
  ImuOrientationFusion f;
  for (int i = 0; i < 50; ++i) f.update(1e-3, Vec3d(0.0), measured);
  EXPECT_EQ(f.corrections(), 0u);  // needs more than 50 still samples
  f.update(1e-3, Vec3d(0.0), measured);
  EXPECT_EQ(f.corrections(), 1u);
  for (int i = 0; i < 100; ++i) f.update(1e-3, Vec3d(0.0), measured);
  const Vec3d up = f.worldFromSensor() * glm::normalize(measured);
  EXPECT_LT(angleBetween(up, Vec3d(0, 1, 0)), 1e-9);
  // The estimate differs from the truth only by a rotation about world up (gravity says nothing
  // about yaw) ...
  const Quatd diff = f.worldFromSensor() * glm::inverse(truth);
  EXPECT_LT(glm::length(diff * Vec3d(0, 1, 0) - Vec3d(0, 1, 0)), 1e-9);
  // ... and the corrections, starting from identity, turned about horizontal axes only: no yaw
  // was added (the quaternion's vertical component stays 0).
  EXPECT_NEAR(f.worldFromSensor().y, 0.0, 1e-12);

  // For a pure tilt the correction recovers the tilt exactly.
  const Quatd tiltOnly = quatFromAxisAngle(Vec3d(1, 0, 0), 20.0 * std::numbers::pi / 180.0);
  ImuOrientationFusion g;
  const Vec3d measuredTiltOnly = glm::inverse(tiltOnly) * Vec3d(0, G, 0);
  for (int i = 0; i < 200; ++i) g.update(1e-3, Vec3d(0.0), measuredTiltOnly);
  for (const Vec3d& v : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)})
    EXPECT_NEAR(glm::length(g.worldFromSensor() * v - tiltOnly * v), 0.0, 1e-9);
}

TEST(ImuFusion, SlowCorrectionDecaysLikeItsGain) {
  // After settling, each correction removes gain*(1 + 5|w|) of the error: with w = 0 the tilt
  // error decays geometrically, e_n = e_0 (1 - k)^n with k = 2.5e-4 (reference computed here).
  ImuOrientationFusion::Options o;
  o.settleIterations = 0;
  const double k = o.gain;
  ImuOrientationFusion f(o);
  const double e0 = 5.0 * std::numbers::pi / 180.0;
  const Vec3d measured = glm::inverse(quatFromAxisAngle(Vec3d(0, 0, 1), e0)) * Vec3d(0, G, 0);
  for (int i = 0; i < 51; ++i) f.update(1e-3, Vec3d(0.0), measured);
  double last = e0;
  int n = 0;
  for (int i = 0; i < 8000; ++i) {
    f.update(1e-3, Vec3d(0.0), measured);
    const double e = angleBetween(f.worldFromSensor() * measured, Vec3d(0, 1, 0));
    EXPECT_LE(e, last + 1e-15);
    last = e;
    ++n;
  }
  const double expected = e0 * std::pow(1.0 - k, n);
  EXPECT_NEAR(last, expected, 0.01 * expected);
}

TEST(ImuFusion, IgnoresNonFiniteSamples) {
  ImuOrientationFusion f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.update(1e-3, Vec3d(nan, 0, 0), Vec3d(0, G, 0));
  f.update(nan, Vec3d(1, 0, 0), Vec3d(0, G, 0));
  f.update(1e-3, Vec3d(0, 0, 1), Vec3d(0, std::numeric_limits<double>::infinity(), 0));
  const Quatd q = f.worldFromSensor();
  EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
  EXPECT_NEAR(glm::length(q), 1.0, 1e-12);
}

}  // namespace
}  // namespace cavern::hid
