// Rift DK2/CV1: keep-alive upkeep, per-sample time steps from the microsecond counter, fused orientation out.
#include "cavern/trackers/hid/RiftDriver.h"

#include <cmath>

namespace cavern::hid {

bool RiftDriver::sendKeepAlive(HidDevice& device, double now) {
  mLastKeepAlive = now;
  if (!device.sendFeatureReport(encodeRiftKeepAlive(0)).ok()) return false;
  ++mKeepAlives;
  return true;
}

bool RiftDriver::start(HidDevice& device, double now, std::string& error) {
  mFusion.reset();
  mHaveTime = false;
  ++mEpoch;  // the fused frame restarts: re-anchor
  if (!sendKeepAlive(device, now)) {
    error = "cannot send the keep-alive feature report: " + device.lastError();
    return false;
  }
  return true;
}

void RiftDriver::tick(HidDevice& device, double now) {
  if (now - mLastKeepAlive >= mKeepAliveEvery) (void)sendKeepAlive(device, now);
}

void RiftDriver::onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) {
  if (!report.empty() && report[0] != RIFT_SENSOR_REPORT_ID) {
    ++mOther;
    return;
  }
  const char* why = "rift: bad report";
  const auto s = decodeRiftSensorReport(report, &why);
  if (!s) {
    sink.reject(why);
    return;
  }
  constexpr double TICK = 1e-3;  // the IMU samples at 1 kHz
  // The time stamp is the newest sample's; the first sample's step is the stamp difference less
  // one tick per further sample. A first report, or a gap above one second (sleep, replug), steps
  // one tick instead of integrating across the gap.
  double dt = TICK;
  if (mHaveTime) {
    const uint32_t delta = s->timestampUs - mLastTimestamp;  // wraps every ~72 min
    mUnwrappedUs += delta;
    const double stepped = delta * 1e-6 - (s->samples - 1) * TICK;
    if (stepped > 0.0 && stepped < 1.0) dt = stepped;
  } else {
    mUnwrappedUs = s->timestampUs;
  }
  mHaveTime = true;
  mLastTimestamp = s->timestampUs;
  for (int i = 0; i < s->samples; ++i) {
    mFusion.update(dt, s->imu[std::size_t(i)].gyro, s->imu[std::size_t(i)].accel);
    dt = TICK;
  }
  const Quatd q = mFusion.worldFromSensor();
  if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z))) {
    mFusion.reset();
    sink.reject("rift: fusion lost (reset)");
    return;
  }
  TrackerMeasurement m;
  m.hostTime = arrivalTime;
  m.arrivalTime = arrivalTime;
  m.deviceTime = double(mUnwrappedUs) * 1e-6;
  m.hasOrientation = true;
  m.trackerFromSensor.orientation = q;
  m.hasAngularVelocity = true;
  m.angularVelocity = s->imu[std::size_t(s->samples - 1)].gyro;
  m.discontinuity = mEpoch;
  sink.push(m);
}

}  // namespace cavern::hid
