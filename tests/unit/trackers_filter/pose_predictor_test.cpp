// Pose prediction against analytic motion: constant velocity exact under CV, constant acceleration exact under CA.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/filter/PosePredictor.h"
#include "unit/trackers/LongQuat.h"

namespace cavern {
namespace {

using cavern_test::LD;
using cavern_test::LQuat;
using cavern_test::LVec;

// Analytic motion: position p0 + v t + a t^2 / 2; orientation q0 * exp about one body axis with
// angle w t + al t^2 / 2 (one fixed axis, so the body rate is exactly w + al t).
struct Motion {
  LVec p0{0.1L, 1.6L, -0.2L}, v{0.4L, -0.1L, 0.25L}, a{0, 0, 0};
  LQuat q0 = cavern_test::normalized({0.9L, 0.1L, -0.3L, 0.2L});
  LVec axis{0.3L, 0.9L, 0.1L};
  LD w = 2.5L, al = 0;
  LVec position(LD t) const {
    return {p0.x + v.x * t + a.x * t * t / 2, p0.y + v.y * t + a.y * t * t / 2, p0.z + v.z * t + a.z * t * t / 2};
  }
  LQuat orientation(LD t) const { return cavern_test::mul(q0, cavern_test::axisAngle(axis, w * t + al * t * t / 2)); }
  Pose pose(LD t) const {
    const LVec p = position(t);
    const LQuat q = orientation(t);
    return Pose{Vec3d(double(p.x), double(p.y), double(p.z)), Quatd(double(q.w), double(q.x), double(q.y), double(q.z))};
  }
};

LD positionError(const Pose& got, const LVec& want) {
  const LD dx = got.position.x - want.x, dy = got.position.y - want.y, dz = got.position.z - want.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
LD angleError(const Pose& got, const LQuat& want) {
  return cavern_test::angleBetween(want, {got.orientation.w, got.orientation.x, got.orientation.y, got.orientation.z});
}

TEST(PosePredictor, ConstantVelocityMotionIsPredictedExactly) {
  PredictionOptions o;
  o.model = PredictionModel::ConstantVelocity;
  PosePredictor pred(o);
  const Motion m;
  LD t = 0;
  for (int k = 0; k < 200; ++k) {
    t += 0.008L + 0.004L * LD(k % 3);  // irregular
    pred.update(m.pose(t), double(t));
  }
  for (LD h : {0.0L, 0.01L, 0.02L, 0.05L}) {
    const Pose p = pred.predict(m.pose(t), double(h));
    EXPECT_LT(double(positionError(p, m.position(t + h))), 1e-12) << double(h);
    EXPECT_LT(double(angleError(p, m.orientation(t + h))), 1e-11) << double(h);
  }
}

TEST(PosePredictor, ConstantAccelerationMotionIsPredictedExactlyByTheAccelerationModel) {
  Motion m;
  m.a = {1.5L, -0.8L, 0.6L};
  m.al = -4.0L;
  for (PredictionModel model : {PredictionModel::ConstantVelocity, PredictionModel::ConstantAcceleration}) {
    PredictionOptions o;
    o.model = model;
    PosePredictor pred(o);
    LD t = 0;
    for (int k = 0; k < 400; ++k) {  // 4 s at 100 Hz: the low passes have settled
      t += 0.01L;
      pred.update(m.pose(t), double(t));
    }
    const LD h = 0.03L;
    const Pose p = pred.predict(m.pose(t), double(h));
    const LD ep = positionError(p, m.position(t + h)), eq = angleError(p, m.orientation(t + h));
    if (model == PredictionModel::ConstantAcceleration) {
      EXPECT_LT(double(ep), 1e-9);
      EXPECT_LT(double(eq), 1e-8);
    } else {
      // CV misses a (lag h + h^2/2) at least: a = 1.85 m/s^2, h^2/2 = 4.5e-4 s^2.
      EXPECT_GT(double(ep), 1e-3);
      EXPECT_GT(double(eq), 1e-3);
    }
  }
}

TEST(PosePredictor, NoneHoldsAndHorizonIsClamped) {
  PredictionOptions o;
  o.model = PredictionModel::None;
  PosePredictor none(o);
  const Motion m;
  for (int k = 0; k < 10; ++k) none.update(m.pose(k * 0.01L), k * 0.01);
  const Pose last = m.pose(0.09L);
  const Pose p = none.predict(last, 0.02);
  EXPECT_EQ(p.position, last.position);
  EXPECT_EQ(p.orientation, last.orientation);

  o.model = PredictionModel::ConstantVelocity;
  o.maxHorizon = 0.05;
  PosePredictor cv(o);
  for (int k = 0; k < 10; ++k) cv.update(m.pose(k * 0.01L), k * 0.01);
  const Pose far = cv.predict(last, 10.0);
  EXPECT_LT(double(positionError(far, m.position(0.09L + 0.05L))), 1e-12);
  const Pose back = cv.predict(last, -1.0);
  EXPECT_EQ(back.position, last.position);
}

TEST(PosePredictor, MeasuredAngularVelocityIsUsedAsIs) {
  PredictionOptions o;
  PosePredictor pred(o);
  const Vec3d gyro(0.0, 0.0, 1.0);  // 1 rad/s about head z
  Pose held;  // the pose does not move, the gyro says it turns: the gyro wins
  pred.update(held, 0.0, &gyro);
  pred.update(held, 0.01, &gyro);
  const Pose p = pred.predict(held, 0.02);
  const LD angle = 2 * std::atan2(std::hypot((LD)p.orientation.x, (LD)p.orientation.y, (LD)p.orientation.z),
                                  (LD)p.orientation.w);
  EXPECT_NEAR(double(angle), 0.02, 1e-15);
  EXPECT_NEAR(p.orientation.z, std::sin(0.01), 1e-15);
}

}  // namespace
}  // namespace cavern
