// USB hotplug for trackers: an attach opens the matching driver (hidraw first, raw interrupt transfers as fallback), a detach closes it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/HidTransport.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::usb {

// Single-threaded: start() and poll() run on the tracker thread. Without hotplug support (or with
// no USB file system) start() still opens what hidraw enumerates, and nothing follows.
class HotplugMonitor {
public:
  struct Options {
    hid::HidTrackerSession::Options session;
    // A supported device whose HID interface has no hidraw node this long after it arrived is
    // opened with raw interrupt transfers instead (libusb detaches the kernel driver meanwhile).
    double hidrawGraceSeconds = 2.0;
    bool rawFallback = true;
    std::vector<std::string> drivers;  // only these drivers are opened (empty: every driver)
  };
  struct Tracker {
    std::string usbId;     // "bus-address", or "hidraw" for devices found without USB
    std::string driver;    // driver name
    std::string path;      // "hidraw <node>" or "libusb <bus-address> interface <n>"
    const hid::HidTrackerSession* session;
  };

  HotplugMonitor(UsbBackend& usb, hid::HidBackend& hid, MeasurementSink& sink, Options options);
  ~HotplugMonitor();

  // Opens a session for every supported device already attached, then follows hotplug events.
  void start(double now);
  // Delivers USB events (waiting up to timeoutMs), retries pending arrivals, polls every session once.
  void poll(double now, int timeoutMs);

  std::vector<Tracker> trackers() const;
  uint64_t attaches() const noexcept { return mAttaches; }
  uint64_t detaches() const noexcept { return mDetaches; }

private:
  struct Open;
  struct Pending {
    UsbDeviceInfo device;
    double since;
  };
  void onEvent(UsbHotplugEvent event, const UsbDeviceInfo& device);
  bool openViaHidraw(const UsbDeviceInfo& device);
  bool openViaLibusb(const UsbDeviceInfo& device);
  bool isOpen(const std::string& usbId) const;
  bool wanted(const char* driver) const;

  UsbBackend& mUsb;
  hid::HidBackend& mHid;
  MeasurementSink& mSink;
  Options mOptions;
  std::vector<std::unique_ptr<Open>> mOpen;
  std::vector<Pending> mPending;
  double mNow = 0.0;
  uint64_t mAttaches = 0, mDetaches = 0;
};

}  // namespace cavern::usb
