// Pose prediction: low-passed finite-difference velocity and acceleration, constant-velocity or -acceleration extrapolation.
#include "cavern/trackers/filter/PosePredictor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cavern/trackers/filter/OneEuroFilter.h"

namespace cavern {
namespace {

double smoothing(double cutoffHz, double te) noexcept {
  if (!(cutoffHz > 0.0)) return 1.0;  // no cutoff: take the raw difference
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoffHz);
  return 1.0 / (1.0 + tau / te);
}

}  // namespace

void PosePredictor::update(const Pose& pose, double time, const Vec3d* gyro) noexcept {
  const bool useGyro = gyro != nullptr && mOptions.useMeasuredAngularVelocity;
  if (mCount == 0) {
    mCount = 1;
    mTime = time;
    mLast = pose;
    mMotion = PoseMotion{};
    if (useGyro) mMotion.angularVelocity = *gyro;
    return;
  }
  const double dt = time - mTime;
  if (!(dt > 0.0)) return;
  const Quatd q = glm::dot(pose.orientation, mLast.orientation) < 0.0 ? -pose.orientation : pose.orientation;
  const Vec3d v = (pose.position - mLast.position) / dt;
  const Vec3d w = useGyro ? *gyro : rotationVectorOf(glm::conjugate(mLast.orientation) * q) / dt;
  const PoseMotion before = mMotion;
  if (mCount == 1) {
    mMotion.linearVelocity = v;
    mMotion.angularVelocity = w;
  } else {
    mMotion.linearVelocity += smoothing(mOptions.linearVelocityCutoff, dt) * (v - mMotion.linearVelocity);
    const double a = smoothing(mOptions.angularVelocityCutoff, dt);
    mMotion.angularVelocity = useGyro ? w : mMotion.angularVelocity + a * (w - mMotion.angularVelocity);
    const Vec3d acc = (mMotion.linearVelocity - before.linearVelocity) / dt;
    const Vec3d angAcc = (mMotion.angularVelocity - before.angularVelocity) / dt;
    if (mCount == 2) {
      mMotion.linearAcceleration = acc;
      mMotion.angularAcceleration = angAcc;
    } else {
      const double b = smoothing(mOptions.accelerationCutoff, dt);
      mMotion.linearAcceleration += b * (acc - mMotion.linearAcceleration);
      mMotion.angularAcceleration += b * (angAcc - mMotion.angularAcceleration);
    }
  }
  // A first-order low pass at alpha = 1 / (1 + tau / dt) trails a ramp by exactly tau, and a
  // difference over dt is the rate at its middle: the velocity estimate is this old.
  auto tau = [](double fc) { return fc > 0.0 ? 1.0 / (2.0 * std::numbers::pi * fc) : 0.0; };
  mVelocityLag = 0.5 * dt + (mCount >= 2 ? tau(mOptions.linearVelocityCutoff) : 0.0);
  mGyroLag = useGyro ? 0.0 : 0.5 * dt + (mCount >= 2 ? tau(mOptions.angularVelocityCutoff) : 0.0);
  mCount = std::min(mCount + 1, 3);
  mTime = time;
  mLast = Pose{pose.position, q};
}

Pose PosePredictor::predict(const Pose& pose, double positionHorizon, double orientationHorizon) const noexcept {
  if (mOptions.model == PredictionModel::None || mCount < 2) return pose;
  const double hp = std::clamp(positionHorizon, 0.0, mOptions.maxHorizon);
  const double hq = std::clamp(orientationHorizon, 0.0, mOptions.maxHorizon);
  if (!(hp > 0.0) && !(hq > 0.0)) return pose;  // also NaN horizons
  Vec3d dp = mMotion.linearVelocity * hp;
  Vec3d dr = mMotion.angularVelocity * hq;
  if (mOptions.model == PredictionModel::ConstantAcceleration && mCount >= 3) {
    // The velocities brought forward over their lag, then the acceleration term.
    dp += (mVelocityLag * hp + 0.5 * hp * hp) * mMotion.linearAcceleration;
    dr += (mGyroLag * hq + 0.5 * hq * hq) * mMotion.angularAcceleration;
  }
  return Pose{pose.position + dp, glm::normalize(pose.orientation * quatFromRotationVector(dr))};
}

}  // namespace cavern
