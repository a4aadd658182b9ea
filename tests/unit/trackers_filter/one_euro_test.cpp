// One Euro filter: first-order low-pass recurrences against a long-double reference, tangent-space orientation, sign flips.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/filter/OneEuroFilter.h"
#include "unit/trackers/LongQuat.h"

namespace cavern {
namespace {

using cavern_test::LD;

// alpha of a first-order low pass at cutoff fc and sample period te, in long double.
LD alphaRef(LD fc, LD te) { return 1 / (1 + 1 / (2 * std::numbers::pi_v<LD> * fc * te)); }

TEST(OneEuro, RotationVectorRoundTripsAxisAngle) {
  const Vec3d axis = glm::normalize(Vec3d(0.3, -0.8, 0.5));
  for (double angle : {0.0, 1e-9, 1e-5, 0.01, 0.5, 2.0, 3.1}) {
    const Quatd q = quatFromAxisAngle(axis, angle);
    const Vec3d v = rotationVectorOf(q);
    EXPECT_NEAR(glm::length(v), angle, 1e-15 + 1e-14 * angle);
    if (angle > 0) {
      EXPECT_NEAR(glm::dot(v / glm::length(v), axis), 1.0, 1e-12);
    }
    EXPECT_NEAR(std::fabs(glm::dot(quatFromRotationVector(v), q)), 1.0, 1e-15);
    // -q is the same rotation: the shorter-arc vector is the same.
    const Vec3d vn = rotationVectorOf(-q);
    EXPECT_NEAR(glm::length(vn - v), 0.0, 1e-14);
  }
}

TEST(OneEuro, FirstSamplePassesThroughAndConstantStays) {
  OneEuroVec3 f({2.0, 1.0, 5.0});
  EXPECT_EQ(f.filter(Vec3d(1, 2, 3), 0.0), Vec3d(1, 2, 3));
  for (int i = 1; i < 100; ++i) EXPECT_EQ(f.filter(Vec3d(1, 2, 3), i * 0.01), Vec3d(1, 2, 3));
}

TEST(OneEuro, BetaZeroIsAFirstOrderLowPassAtIrregularTimes) {
  // beta = 0: y_k = y_{k-1} + alpha(fc, te_k) (x_k - y_{k-1}), alpha from the definition.
  const OneEuroParams p{3.0, 0.0, 1.0};
  OneEuroVec3 f(p);
  LD y = 0, t = 0;
  f.filter(Vec3d(0.0), 0.0);
  for (int k = 1; k < 300; ++k) {
    const LD te = 0.004L + 0.003L * LD((k * 7919) % 11) / 10;  // 4..7 ms, irregular
    t += te;
    const LD x = std::sin(3 * t) + (k > 100 ? 1 : 0);
    y += alphaRef(3, te) * (x - y);
    const Vec3d out = f.filter(Vec3d(double(x), -double(x), 2 * double(x)), double(t));
    ASSERT_NEAR(out.x, double(y), 1e-12) << k;
    ASSERT_NEAR(out.y, -double(y), 1e-12);
    ASSERT_NEAR(out.z, 2 * double(y), 1e-12);
  }
}

TEST(OneEuro, BetaRaisesTheCutoffWithSpeed) {
  // A ramp at 1 m/s sampled at 100 Hz: the derivative converges to 1, so the steady-state lag is
  // the low pass's tau at fc = minCutoff + beta * 1 (a first-order low pass trails a ramp by tau).
  for (double beta : {0.0, 4.0, 20.0}) {
    OneEuroVec3 f({1.0, beta, 5.0});
    Vec3d out(0.0);
    for (int k = 0; k <= 2000; ++k) out = f.filter(Vec3d(0.01 * k, 0, 0), 0.01 * k);
    const LD tau = 1 / (2 * std::numbers::pi_v<LD> * (1 + beta));
    EXPECT_NEAR(20.0 - out.x, double(tau), 1e-6) << beta;
    EXPECT_NEAR(f.derivative().x, 1.0, 1e-9);
  }
}

TEST(OneEuroQuat, AboutOneAxisItIsTheScalarFilterOnTheAngle) {
  // Rotations about one fixed axis commute: the tangent-space filter is the scalar One Euro on
  // the angle. Reference: the scalar recurrence in long double, including beta's speed term.
  const OneEuroParams p{1.5, 0.7, 4.0};
  OneEuroQuat f(p);
  const cavern_test::LVec axis{0.2L, 0.9L, -0.3L};
  const Vec3d axisD = glm::normalize(Vec3d(0.2, 0.9, -0.3));
  LD y = 0, raw = 0, d = 0, t = 0;
  f.filter(quatFromAxisAngle(axisD, 0.0), 0.0);
  for (int k = 1; k < 400; ++k) {
    const LD te = 0.011L + 0.006L * LD((k * 31) % 7) / 6;
    t += te;
    const LD x = 1.2L * std::sin(2.1L * t) + 0.4L * std::sin(7.7L * t);
    d += alphaRef(p.derivativeCutoff, te) * ((x - raw) / te - d);
    const LD fc = p.minCutoff + p.beta * std::fabs(d);
    y += alphaRef(fc, te) * (x - y);
    raw = x;
    Quatd q = quatFromAxisAngle(axisD, double(x));
    if (k % 3 == 0) q = -q;  // sign flips must not matter
    const Quatd out = f.filter(q, double(t));
    const cavern_test::LQuat ref = cavern_test::axisAngle(axis, y);
    const LD err = cavern_test::angleBetween(ref, {out.w, out.x, out.y, out.z});
    ASSERT_LT(double(err), 1e-11) << k;
  }
}

TEST(OneEuroQuat, OutputStaysUnitAndFollowsAFastTurn) {
  OneEuroQuat f({2.0, 0.5, 5.0});
  Quatd out;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 120.0;
    const Quatd q = quatFromAxisAngle(Vec3d(0, 1, 0), 3.0 * t) * quatFromAxisAngle(Vec3d(1, 0, 0), 0.4 * std::sin(t));
    out = f.filter(k % 2 ? -q : q, t);
    ASSERT_NEAR(glm::length(out), 1.0, 1e-14);
  }
  // 3 rad/s yaw: the derivative estimate is about that speed.
  EXPECT_NEAR(glm::length(f.derivative()), 3.0, 0.05);
}

}  // namespace
}  // namespace cavern
