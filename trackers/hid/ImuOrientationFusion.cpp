// Gyro integration as exact rotations plus gravity tilt correction from the mean world-frame acceleration.
#include "cavern/trackers/hid/ImuOrientationFusion.h"

#include <algorithm>
#include <cmath>

#include "cavern/math/Quaternion.h"

namespace cavern::hid {
namespace {

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void ImuOrientationFusion::reset() noexcept {
  const Options o = mOptions;
  *this = ImuOrientationFusion(o);
}

void ImuOrientationFusion::update(double dt, const Vec3d& gyro, const Vec3d& accel) noexcept {
  if (!finite(gyro) || !finite(accel)) return;
  const double rate = glm::length(gyro);
  if (std::isfinite(dt) && dt > 0.0 && rate > 0.0) {
    // Body rates: the increment is applied in the sensor frame (right-multiplied); exact for a rate
    // that is constant over the sample.
    mWorldFromSensor = mWorldFromSensor * quatFromAxisAngle(gyro / rate, rate * dt);
  }
  ++mIterations;

  const Vec3d worldAccel = mWorldFromSensor * accel;
  mWorldAccel[std::size_t(mRingNext)] = worldAccel;
  mRingNext = (mRingNext + 1) % MEAN_WINDOW;
  mRingCount = std::min(mRingCount + 1, MEAN_WINDOW);

  const bool still = std::abs(glm::length(accel) - mOptions.gravity) < mOptions.accelTolerance && rate < mOptions.stillRate;
  mStillRun = still ? mStillRun + 1 : 0;

  if (mStillRun > mOptions.stillSamples && mRingCount == MEAN_WINDOW) {
    Vec3d mean(0.0);
    for (const Vec3d& a : mWorldAccel) mean += a;
    const double len = glm::length(mean);
    if (len > 0.0) {
      const Vec3d up(0.0, 1.0, 0.0);
      const Vec3d dir = mean / len;
      mTiltError = std::acos(std::clamp(glm::dot(dir, up), -1.0, 1.0));
      const Vec3d axis = glm::cross(dir, up);  // horizontal: the correction never touches yaw
      const double axisLen = glm::length(axis);
      if (axisLen > 1e-15 && mTiltError > 0.0) {
        const double fraction = mIterations <= uint64_t(mOptions.settleIterations)
                                    ? 1.0
                                    : std::min(1.0, mOptions.gain * (1.0 + mOptions.rateGain * rate));
        const Quatd correction = quatFromAxisAngle(axis / axisLen, mTiltError * fraction);
        mWorldFromSensor = correction * mWorldFromSensor;
        // The stored samples are world-frame: move them with the frame so the error is not re-applied.
        for (Vec3d& a : mWorldAccel) a = correction * a;
        ++mCorrections;
      }
    }
  }
  mWorldFromSensor = glm::normalize(mWorldFromSensor);
}

}  // namespace cavern::hid
