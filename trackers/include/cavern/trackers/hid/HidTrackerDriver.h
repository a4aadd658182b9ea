// The interface every HID tracker driver implements: start an opened device, decode its reports, keep it alive.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {

// Cold boundary (one virtual call per report). Drivers never throw: a report they cannot use goes
// to sink.reject(why) and decoding goes on with the next one.
class HidTrackerDriver {
public:
  virtual ~HidTrackerDriver() = default;
  virtual std::string name() const = 0;
  // Prepares a freshly opened device (descriptor checks, enabling feature reports). Called after the
  // first open and after every reconnect. False: not a device this driver can use (why in `error`).
  virtual bool start(HidDevice& device, double now, std::string& error) = 0;
  // One input report as read (report id first for numbered reports), arrived at host time arrivalTime.
  virtual void onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) = 0;
  // Upkeep on the driver's thread, called between reads (keep-alive feature reports).
  virtual void tick(HidDevice& /*device*/, double /*now*/) {}
  // Before a deliberate close while the device is still there (e.g. switch reporting off).
  virtual void stop(HidDevice& /*device*/) {}
  // The read buffer size this driver needs.
  virtual std::size_t maxReportBytes() const { return 64; }
};

}  // namespace cavern::hid
