// Pose prediction: extrapolates a (filtered) head pose to a later time from its linear and angular motion.
#pragma once

#include "cavern/math/Pose.h"

namespace cavern {

enum class PredictionModel { None, ConstantVelocity, ConstantAcceleration };

struct PredictionOptions {
  PredictionModel model = PredictionModel::ConstantVelocity;
  double extraHorizon = 0.0;   // seconds added to every horizon (display latency beyond the frame time)
  double maxHorizon = 0.1;     // seconds: longer horizons are clamped (no wild extrapolation)
  // The velocity and acceleration estimates: finite differences of the input poses low-passed at
  // these cutoffs (Hz). Tuned on the MMSys'18 traces (docs/bench/prediction).
  double angularVelocityCutoff = 25.0;
  double linearVelocityCutoff = 25.0;
  double accelerationCutoff = 5.0;
  bool useMeasuredAngularVelocity = true;  // trust a gyro's rate (hasAngularVelocity) over differences
  // Predict a filtered pose further by the filter's own lag (OneEuro*::lag(): the output trails a
  // ramp by 1 / (2 pi fc)), so that filtering costs no latency in steady motion. Only with a model.
  bool compensateFilterLag = true;
  // At most this much lag is made up (seconds): a head at rest has a low cutoff and a long lag, but
  // nothing to catch up with, and a long horizon would only push velocity noise into the pose.
  double maxLagCompensation = 0.03;
};

struct PoseMotion {
  Vec3d linearVelocity{0.0};       // m/s, room frame
  Vec3d linearAcceleration{0.0};   // m/s^2, room frame
  Vec3d angularVelocity{0.0};      // rad/s, head (body) frame
  Vec3d angularAcceleration{0.0};  // rad/s^2, head (body) frame
};

// Tracks the motion of a pose stream (call update with strictly increasing times) and extrapolates.
class PosePredictor {
public:
  explicit PosePredictor(PredictionOptions o = {}) : mOptions(o) {}
  // measuredAngularVelocity: head-frame gyro rate, or nullptr.
  void update(const Pose& roomFromHead, double time, const Vec3d* measuredAngularVelocity = nullptr) noexcept;
  void reset() noexcept { mCount = 0; mMotion = PoseMotion{}; mVelocityLag = mGyroLag = 0.0; }
  // The pose at time + horizon (horizon clamped to [0, maxHorizon]): constant velocity
  // q (x) exp(w h / 2), p + v h; constant acceleration adds a (lag h + h^2 / 2), where lag is how
  // far the low-passed velocity trails the newest pose (dt / 2 + 1 / (2 pi cutoff)).
  Pose predict(const Pose& roomFromHead, double horizon) const noexcept { return predict(roomFromHead, horizon, horizon); }
  // The same with separate horizons for position and orientation (each clamped likewise).
  Pose predict(const Pose& roomFromHead, double positionHorizon, double orientationHorizon) const noexcept;
  const PoseMotion& motion() const noexcept { return mMotion; }
  const PredictionOptions& options() const noexcept { return mOptions; }

private:
  PredictionOptions mOptions;
  int mCount = 0;
  double mTime = 0.0;
  Pose mLast;
  PoseMotion mMotion;
  double mVelocityLag = 0.0;  // seconds the linear velocity estimate trails the newest pose
  double mGyroLag = 0.0;      // the same for the angular velocity (0 with a gyro)
};

}  // namespace cavern
