// The One Euro filter on 3-vectors and on unit quaternions (tangent space), at irregular sample times.
#include "cavern/trackers/filter/OneEuroFilter.h"

#include <cmath>
#include <numbers>

namespace cavern {
namespace {

// alpha = 1 / (1 + tau / Te), tau = 1 / (2 pi fc).
double smoothing(double cutoffHz, double te) noexcept {
  if (!(cutoffHz > 0.0)) return 0.0;
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoffHz);
  return 1.0 / (1.0 + tau / te);
}

double lagOf(double cutoffHz) noexcept { return cutoffHz > 0.0 ? 1.0 / (2.0 * std::numbers::pi * cutoffHz) : 0.0; }

}  // namespace

Vec3d rotationVectorOf(const Quatd& qIn) noexcept {
  Quatd q = qIn.w < 0.0 ? -qIn : qIn;
  const Vec3d v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-300) return 2.0 * v;  // w ~ 1
  return v * (2.0 * std::atan2(s, q.w) / s);
}

Quatd quatFromRotationVector(const Vec3d& v) noexcept {
  const double theta = glm::length(v);
  const double half = 0.5 * theta;
  // sin(theta/2)/theta, with its series near 0 (relative error < 1e-17 below 1e-4).
  const double k = theta < 1e-4 ? 0.5 - theta * theta / 48.0 : std::sin(half) / theta;
  return Quatd(std::cos(half), v.x * k, v.y * k, v.z * k);
}

Vec3d OneEuroVec3::filter(const Vec3d& x, double time) noexcept {
  if (!mHave) {
    mHave = true;
    mTime = time;
    mValue = x;
    mRaw = x;
    mDerivative = Vec3d(0.0);
    return mValue;
  }
  const double te = time - mTime;
  if (!(te > 0.0)) return mValue;  // not after the previous sample: nothing new
  const Vec3d dx = (x - mRaw) / te;
  mDerivative += smoothing(mParams.derivativeCutoff, te) * (dx - mDerivative);
  const double cutoff = mParams.minCutoff + mParams.beta * glm::length(mDerivative);
  mValue += smoothing(cutoff, te) * (x - mValue);
  mLag = lagOf(cutoff);
  mRaw = x;
  mTime = time;
  return mValue;
}

Quatd OneEuroQuat::filter(const Quatd& qIn, double time) noexcept {
  if (!mHave) {
    mHave = true;
    mTime = time;
    mValue = qIn;
    mRaw = qIn;
    mDerivative = Vec3d(0.0);
    return mValue;
  }
  const double te = time - mTime;
  if (!(te > 0.0)) return mValue;
  // Sign-align: q and -q are one rotation; the log map below takes the shorter arc either way.
  const Quatd q = glm::dot(qIn, mValue) < 0.0 ? -qIn : qIn;
  const Vec3d dx = rotationVectorOf(glm::conjugate(mRaw) * q) / te;  // body-frame rate
  mDerivative += smoothing(mParams.derivativeCutoff, te) * (dx - mDerivative);
  const double cutoff = mParams.minCutoff + mParams.beta * glm::length(mDerivative);
  const Vec3d toSample = rotationVectorOf(glm::conjugate(mValue) * q);
  mValue = glm::normalize(mValue * quatFromRotationVector(smoothing(cutoff, te) * toSample));
  mLag = lagOf(cutoff);
  mRaw = q;
  mTime = time;
  return mValue;
}

}  // namespace cavern
