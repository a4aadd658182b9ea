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

// cavern's defaults, tuned on the MMSys'18 head traces (docs/bench/prediction/README.md).
struct PoseFilterOptions {
  bool enabled = true;
  OneEuroParams position{2.0, 5.0, 5.0};      // Hz, Hz per m/s, Hz
  OneEuroParams orientation{2.0, 0.5, 5.0};   // Hz, Hz per rad/s, Hz
};

// One Euro on a 3-vector (samples at irregular times; the first sample passes through).
class OneEuroVec3 {
public:
  explicit OneEuroVec3(OneEuroParams p = {}) : mParams(p) {}
  Vec3d filter(const Vec3d& x, double time) noexcept;
  void reset() noexcept { mHave = false; }
  bool primed() const noexcept { return mHave; }
  Vec3d value() const noexcept { return mValue; }
  Vec3d derivative() const noexcept { return mDerivative; }  // the low-passed derivative (per second)

private:
  OneEuroParams mParams;
  bool mHave = false;
  double mTime = 0.0;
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
  void reset() noexcept { mHave = false; }
  bool primed() const noexcept { return mHave; }
  Quatd value() const noexcept { return mValue; }
  Vec3d derivative() const noexcept { return mDerivative; }  // body-frame angular velocity (rad/s)

private:
  OneEuroParams mParams;
  bool mHave = false;
  double mTime = 0.0;
  Quatd mValue{1.0, 0.0, 0.0, 0.0};
  Quatd mRaw{1.0, 0.0, 0.0, 0.0};  // the previous input, sign-aligned
  Vec3d mDerivative{0.0};
};

// Rotation vector (axis * angle, radians) of a unit quaternion, taking the shorter arc, and back.
Vec3d rotationVectorOf(const Quatd& q) noexcept;
Quatd quatFromRotationVector(const Vec3d& v) noexcept;

}  // namespace cavern
