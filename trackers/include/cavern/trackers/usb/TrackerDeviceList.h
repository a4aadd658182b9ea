// What `cavern trackers list` prints: attached HID and USB devices and which driver (and which path) would take each.
#pragma once

#include <string>
#include <vector>

#include "cavern/trackers/hid/HidTransport.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::usb {

struct TrackerDeviceRow {
  std::string ids;      // "vvvv:pppp"
  std::string name;     // product string, or the table's model name
  std::string via;      // "hidraw /dev/hidraw3 (usb, interface 0)", "libusb 1-4 interface 0", "usb 1-7"
  std::string driver;   // driver name, or "-" when none
  std::string note;     // why not, or what the driver checks first
};

struct TrackerDeviceList {
  std::vector<TrackerDeviceRow> rows;
  bool usbAvailable = false;
  std::string usbUnavailableReason;
  std::size_t hidInterfacesSeen = 0;  // all HID interfaces enumerated (listed or not)
  std::size_t usbDevicesSeen = 0;     // all USB devices enumerated (listed or not)
};

// Rows for every HID interface a driver matches (or that the tables recognise), then every USB
// device the tables know that no hidraw row covers. `all`: every HID interface and USB device.
TrackerDeviceList listTrackerDevices(hid::HidBackend& hid, UsbBackend& usb, bool all = false);

// The table as text (one row per line, aligned columns), or a "none found" sentence when empty.
std::string formatTrackerDeviceList(const TrackerDeviceList& list);

}  // namespace cavern::usb
