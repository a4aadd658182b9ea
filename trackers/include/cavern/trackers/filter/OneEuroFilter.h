// The One Euro filter (Casiez, Roussel, Vogel, CHI 2012) on positions and on orientations (in the tangent space).
#pragma once

#include "cavern/math/Pose.h"

namespace cavern {

// The derivative is taken between consecutive raw inputs (as the authors' C++ code does) and
// low-passed at derivativeCutoff. Cutoff fc = minCutoff + beta * |filtered derivative|; alpha = 1 / (1 + 1 / (2 pi fc Te)).
// Units: minCutoff and derivativeCutoff in Hz; beta in Hz per (m/s) for positions and in Hz per
// (rad/s) for orientations. The published defaults (1 Hz, beta 0, 1 Hz) lag far too much for
// head tracking; cavern's defaults were tuned on the MMSys'18 head traces (docs/bench/prediction).
struct OneEuroParams {
  double minCutoff = 1.0;
  double beta = 0.0;
  double derivativeCutoff = 1.0;
};

// cavern's defaults, tuned on the MMSys'18 head traces with a constant-velocity prediction that
// makes up the filter's lag (docs/bench/prediction/README.md: the grid, the error they give).
// A high beta: a head turning at 1 rad/s gets a 21 Hz cutoff (7.6 ms lag), one at rest 1 Hz.
// Position speeds of a head turning on the neck are about 0.1 x its angular speed, hence 10 x beta.
struct PoseFilterOptions {
  bool enabled = true;
  OneEuroParams position{1.0, 200.0, 4.0};    // Hz, Hz per m/s, Hz
  OneEuroParams orientation{1.0, 20.0, 4.0};  // Hz, Hz per rad/s, Hz
};

// One Euro on a 3-vector (samples at irregular times; the first sample passes through).
class OneEuroVec3 {
public:
  explicit OneEuroVec3(OneEuroParams p = {}) : mParams(p) {}
  Vec3d filter(const Vec3d& x, double time) noexcept;
  void reset() noexcept { mHave = false; mLag = 0.0; }
  bool primed() const noexcept { return mHave; }
  Vec3d value() const noexcept { return mValue; }
  Vec3d derivative() const noexcept { return mDerivative; }  // the low-passed derivative (per second)
  // Seconds the output trails a steady ramp at the last step's cutoff: 1 / (2 pi fc) (a first-order
  // low pass with alpha = 1 / (1 + tau / Te) lags a ramp by exactly tau). 0 before two samples.
  double lag() const noexcept { return mLag; }

private:
  OneEuroParams mParams;
  bool mHave = false;
  double mTime = 0.0;
  double mLag = 0.0;
  Vec3d mValue{0.0};
  Vec3d mRaw{0.0};          // the previous input (the derivative is taken between raw inputs)
  Vec3d mDerivative{0.0};
};

// One Euro on a unit quaternion: each sample is sign-aligned to the filtered orientation, its
// difference taken as a body-frame rotation vector (log map), the derivative is that vector over
// the sample period, and the output moves alpha of the way along the geodesic (exp map).
class OneEuroQuat {
public:
  explicit OneEuroQuat(OneEuroParams p = {}) : mParams(p) {}
  Quatd filter(const Quatd& q, double time) noexcept;
  void reset() noexcept { mHave = false; mLag = 0.0; }
  bool primed() const noexcept { return mHave; }
  Quatd value() const noexcept { return mValue; }
  Vec3d derivative() const noexcept { return mDerivative; }  // body-frame angular velocity (rad/s)
  double lag() const noexcept { return mLag; }  // as OneEuroVec3::lag

private:
  OneEuroParams mParams;
  bool mHave = false;
  double mTime = 0.0;
  double mLag = 0.0;
  Quatd mValue{1.0, 0.0, 0.0, 0.0};
  Quatd mRaw{1.0, 0.0, 0.0, 0.0};  // the previous input, sign-aligned
  Vec3d mDerivative{0.0};
};

// Rotation vector (axis * angle, radians) of a unit quaternion, taking the shorter arc, and back.
Vec3d rotationVectorOf(const Quatd& q) noexcept;
Quatd quatFromRotationVector(const Vec3d& v) noexcept;

}  // namespace cavern
