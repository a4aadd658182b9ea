// One HID tracker in use: opens the device, feeds its reports to a driver, and reconnects cleanly after unplug.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/hid/HidTrackerDriver.h"
#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {

class HidTrackerSession {
public:
  struct Options {
    int readTimeoutMs = 10;                 // longest wait in one read
    double reconnectIntervalSeconds = 0.5;  // at most one re-open attempt per interval while gone
  };
  enum class State {
    Waiting,  // no device open: not found yet, unplugged, or the driver refused it (retried)
    Running,  // open and started; reports flow to the driver
    Closed,   // close() was called; poll() does nothing
  };
  struct Stats {
    uint64_t reports = 0;      // input reports handed to the driver
    uint64_t timeouts = 0;     // reads that returned nothing
    uint64_t opens = 0;        // successful open + start (the first one and each reconnect)
    uint64_t disconnects = 0;  // device-gone errors seen
    uint64_t failedOpens = 0;  // open attempts that found nothing, or that the driver refused
  };
  using Opener = std::function<std::unique_ptr<HidDevice>()>;

  // Finds the device through `backend` by `selector`; after the first open, reconnects look for
  // the same device (vendor, product, serial, interface, usage page) under whatever path it gets.
  HidTrackerSession(HidBackend& backend, HidSelector selector, std::unique_ptr<HidTrackerDriver> driver,
                    MeasurementSink& sink, Options options);
  // Opens with `opener` (e.g. the libusb interrupt transport); it is called again to reconnect.
  HidTrackerSession(Opener opener, std::unique_ptr<HidTrackerDriver> driver, MeasurementSink& sink, Options options);
  ~HidTrackerSession();
  HidTrackerSession(const HidTrackerSession&) = delete;
  HidTrackerSession& operator=(const HidTrackerSession&) = delete;

  // One step at host time `now` (seconds): when no device is open and a retry is due, tries to open
  // and start one; when open, reads one report (waiting up to readTimeoutMs), hands it to the
  // driver and lets the driver do its upkeep. True when a report was handled. Never throws.
  bool poll(double now);
  // Stops the driver (while the device is there) and closes it for good.
  void close();
  // The driver-thread body: poll(hostSeconds()) until a stop is requested, then close().
  void run(std::stop_token stop);

  State state() const noexcept { return mState; }
  const Stats& stats() const noexcept { return mStats; }
  const std::string& lastError() const noexcept { return mLastError; }
  // The open device's identity, or the last one open; empty before the first open.
  const std::optional<HidDeviceInfo>& device() const noexcept { return mInfo; }
  const HidTrackerDriver& driver() const noexcept { return *mDriver; }

private:
  void tryOpen(double now);
  void drop();

  Opener mOpener;
  std::unique_ptr<HidTrackerDriver> mDriver;
  MeasurementSink& mSink;
  Options mOptions;
  std::unique_ptr<HidDevice> mDevice;
  std::optional<HidDeviceInfo> mInfo;
  std::shared_ptr<HidSelector> mSelector;  // backend sessions: what the next open looks for
  std::vector<uint8_t> mBuffer;
  State mState = State::Waiting;
  double mNextAttempt = -1e300;
  Stats mStats;
  std::string mLastError;
};

}  // namespace cavern::hid
