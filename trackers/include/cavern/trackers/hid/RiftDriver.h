// The Rift DK2/CV1 driver: keep-alive, sensor messages through the fusion filter, orientation-only measurements.
#pragma once

#include <cstdint>

#include "cavern/trackers/hid/HidTrackerDriver.h"
#include "cavern/trackers/hid/ImuOrientationFusion.h"
#include "cavern/trackers/hid/RiftSensor.h"

namespace cavern::hid {

// Orientation-only head tracker for HMD-style displays. trackerFromSensor.orientation is the fused
// worldFromSensor (tracker frame: +Y up, yaw fixed at the first sample); the IMU frame is the one
// the sensor reports in (level: accel reads +9.81 on +Y). deviceTime is the unwrapped microsecond
// counter in seconds; hostTime is the arrival time (the live source maps device time to host time).
class RiftDriver final : public HidTrackerDriver {
public:
  explicit RiftDriver(ImuOrientationFusion::Options fusion = {}, double keepAliveSeconds = 3.0)
      : mFusion(fusion), mKeepAliveEvery(keepAliveSeconds) {}
  std::string name() const override { return "rift-dk2-cv1"; }
  bool start(HidDevice& device, double now, std::string& error) override;
  void onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) override;
  void tick(HidDevice& device, double now) override;
  std::size_t maxReportBytes() const override { return RIFT_SENSOR_REPORT_BYTES; }
  const ImuOrientationFusion& fusion() const noexcept { return mFusion; }
  uint64_t keepAlivesSent() const noexcept { return mKeepAlives; }
  uint64_t otherReports() const noexcept { return mOther; }

private:
  bool sendKeepAlive(HidDevice& device, double now);
  ImuOrientationFusion mFusion;
  double mKeepAliveEvery;  // seconds between keep-alives (the device times out after 10 s)
  double mLastKeepAlive = -1e300;
  uint64_t mKeepAlives = 0;
  uint64_t mOther = 0;     // reports of other ids (radio, remote): not errors, not used
  bool mHaveTime = false;
  uint32_t mLastTimestamp = 0;
  uint64_t mUnwrappedUs = 0;
  uint32_t mEpoch = 0;
};

}  // namespace cavern::hid
