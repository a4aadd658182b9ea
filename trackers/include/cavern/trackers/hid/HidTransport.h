// The HID transport seam: enumerate, open, read and feature-report I/O, below every HID tracker driver.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cavern::hid {

// One HID interface as enumeration sees it (a hidraw node, a libusb interface, or a scripted fake).
struct HidDeviceInfo {
  std::string path;          // platform path (hidraw: /dev/hidrawN); changes on re-enumeration
  uint16_t vendorId = 0;
  uint16_t productId = 0;
  std::string serial;        // serial number string (ASCII subset of hidapi's wide string), may be empty
  std::string manufacturer;  // manufacturer string, may be empty
  std::string product;       // product string, may be empty
  uint16_t usagePage = 0;    // top-level collection usage page (0x20 sensors, 0x01 generic desktop)
  uint16_t usage = 0;        // top-level collection usage
  int interfaceNumber = -1;  // USB interface number, -1 when not USB or unknown
  std::string bus;           // "usb", "bluetooth", "i2c", "spi" or "unknown"
};

enum class HidStatus {
  Ok,          // `bytes` bytes were transferred
  Timeout,     // nothing arrived within the timeout (not an error)
  DeviceGone,  // the device was unplugged or its node vanished: close it and re-enumerate
  Error,       // the call failed but the device may still be there (e.g. an unsupported report)
};

struct HidIo {
  HidStatus status = HidStatus::Ok;
  std::size_t bytes = 0;
  bool ok() const noexcept { return status == HidStatus::Ok; }
};

// One open HID interface. Calls come from one thread at a time (the driver's).
class HidDevice {
public:
  virtual ~HidDevice() = default;
  virtual const HidDeviceInfo& info() const = 0;
  // Reads one input report into `buf` (report id in byte 0 for numbered reports, as hid_read
  // returns it). Waits at most timeoutMs (0: poll, < 0: block).
  virtual HidIo read(std::span<uint8_t> buf, int timeoutMs) = 0;
  // buf[0] holds the feature report id on entry; on success buf holds id + payload, `bytes` counting the id.
  virtual HidIo getFeatureReport(std::span<uint8_t> buf) = 0;
  // report[0] is the report id (0 for unnumbered reports), then the payload.
  virtual HidIo sendFeatureReport(std::span<const uint8_t> report) = 0;
  // The raw HID report descriptor; empty when the transport cannot read it.
  virtual std::vector<uint8_t> reportDescriptor() = 0;
  // The last failure in words (for logs), empty when none.
  virtual std::string lastError() const = 0;
};

// Finds and opens HID interfaces (hidapi over hidraw, or a scripted fake in tests).
class HidBackend {
public:
  virtual ~HidBackend() = default;
  // Every attached HID interface matching vendorId/productId (0 = any).
  virtual std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) = 0;
  // Opens the interface at `path`; null on failure (reason in lastError()).
  virtual std::unique_ptr<HidDevice> openPath(const std::string& path) = 0;
  virtual std::string lastError() const = 0;
};

// hidapi (hidraw backend on Linux). Report descriptors are read from sysfs
// (/sys/class/hidraw/<node>/device/report_descriptor), since hidapi 0.13 has no call for them.
std::unique_ptr<HidBackend> makeHidapiBackend();

// Keeps the interfaces whose top-level collection is usagePage (and usage, when nonzero).
std::vector<HidDeviceInfo> filterByUsage(const std::vector<HidDeviceInfo>& devices, uint16_t usagePage,
                                         uint16_t usage = 0);

// Which device a user means: a path, or vendor:product with an optional serial and interface.
struct HidSelector {
  std::string path;          // non-empty: exactly this node (first open only; reconnects match the rest)
  uint16_t vendorId = 0;     // 0 = any
  uint16_t productId = 0;    // 0 = any
  std::string serial;        // empty = any
  int interfaceNumber = -1;  // -1 = any
  uint16_t usagePage = 0;    // 0 = any
  bool matches(const HidDeviceInfo& d) const noexcept;  // ignores `path`
  // The selector that finds `d` again after it is unplugged and re-enumerated under a new path.
  static HidSelector sameDevice(const HidDeviceInfo& d);
};

// Parses "path:/dev/hidraw3", "serial:ABC123" or "VVVV:PPPP[:SERIAL]" (hex ids). Empty optional-like
// result (ok = false) with `error` set when the text is none of those.
struct HidSelectorParse {
  bool ok = false;
  HidSelector selector;
  std::string error;
};
HidSelectorParse parseHidSelector(const std::string& text);

// Opens the first interface the selector matches (by path if it names one, else by enumeration;
// with a serial: by serial). Null when none matches or opening fails.
std::unique_ptr<HidDevice> openHidDevice(HidBackend& backend, const HidSelector& selector);

}  // namespace cavern::hid
