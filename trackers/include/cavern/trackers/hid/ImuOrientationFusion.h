// Orientation from a gyro and an accelerometer: gyro integration with gravity tilt correction (no yaw reference).
#pragma once

#include <array>
#include <cstdint>

#include "cavern/math/Types.h"

namespace cavern::hid {

// A complementary filter in the form OpenHMD's fusion documents (trackers.md section 2): each gyro
// sample is integrated exactly as a rotation (body rates, right-multiplied); while the device is
// still (|a| near g and |w| small for a run of samples) the mean world-frame acceleration of the
// last samples is rotated towards +Y (up) about a horizontal axis, all at once during a settling
// phase, then by a small gain. Yaw is never corrected: it drifts with the gyro bias.
class ImuOrientationFusion {
public:
  struct Options {
    double gravity = 9.80665;         // m/s^2
    double accelTolerance = 0.8;      // still: | |a| - gravity | below this (m/s^2)
    double stillRate = 0.1;           // still: |w| below this (rad/s)
    int stillSamples = 50;            // corrections start after more than this many still samples
    int settleIterations = 2000;      // samples during which the whole tilt error is removed at once
    double gain = 0.05 * 0.005;       // after settling: fraction of the error removed per sample ...
    double rateGain = 5.0;            // ... times (1 + rateGain * |w|)
  };
  static constexpr int MEAN_WINDOW = 20;  // world-frame accel samples averaged for the tilt error

  ImuOrientationFusion() : ImuOrientationFusion(Options{}) {}
  explicit ImuOrientationFusion(Options o) : mOptions(o) {}

  // One IMU sample: dt seconds since the previous one (<= 0 or non-finite: no integration), gyro in
  // rad/s and accel in m/s^2, both in the sensor frame. Non-finite samples are ignored.
  void update(double dt, const Vec3d& gyro, const Vec3d& accel) noexcept;
  void reset() noexcept;

  // The sensor's orientation in the world frame (+Y up; yaw as it was at the first sample).
  const Quatd& worldFromSensor() const noexcept { return mWorldFromSensor; }
  // Angle (rad) between the last mean world-frame acceleration and +Y: the remaining tilt error.
  double tiltError() const noexcept { return mTiltError; }
  uint64_t iterations() const noexcept { return mIterations; }
  uint64_t corrections() const noexcept { return mCorrections; }

private:
  Options mOptions;
  Quatd mWorldFromSensor{1.0, 0.0, 0.0, 0.0};
  std::array<Vec3d, MEAN_WINDOW> mWorldAccel{};  // ring of world-frame accelerations
  int mRingCount = 0, mRingNext = 0;
  int mStillRun = 0;
  uint64_t mIterations = 0, mCorrections = 0;
  double mTiltError = 0.0;
};

}  // namespace cavern::hid
