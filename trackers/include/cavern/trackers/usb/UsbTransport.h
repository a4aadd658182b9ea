// The USB transport seam: enumeration, hotplug events and raw control/interrupt transfers (libusb below, a fake in tests).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::usb {

using hid::HidIo;
using hid::HidStatus;

struct UsbInterfaceInfo {
  int number = 0;
  uint8_t interfaceClass = 0;  // 3 = HID, 0x0e = video, 0xff = vendor specific
  uint8_t subclass = 0;
  uint8_t protocol = 0;
  uint8_t interruptIn = 0;     // address of the first interrupt IN endpoint (0x81, ...), 0 when none
  uint16_t maxPacket = 0;      // of that endpoint
};

struct UsbDeviceInfo {
  uint8_t bus = 0;
  uint8_t address = 0;         // changes on every re-plug
  uint16_t vendorId = 0;
  uint16_t productId = 0;
  std::vector<UsbInterfaceInfo> interfaces;  // of the active configuration
  std::string id() const { return std::to_string(bus) + "-" + std::to_string(address); }
  const UsbInterfaceInfo* interface(int number) const noexcept;
  // The first HID-class interface with an interrupt IN endpoint, or null.
  const UsbInterfaceInfo* firstHidInterface() const noexcept;
};

enum class UsbHotplugEvent { Arrived, Left };

// Raw transfers on one claimed interface (the kernel driver detached while it is claimed).
class UsbInterfaceIo {
public:
  virtual ~UsbInterfaceIo() = default;
  // A control transfer; requestType bit 7 set = device-to-host (data filled), else host-to-device.
  virtual HidIo control(uint8_t requestType, uint8_t request, uint16_t value, uint16_t index,
                        std::span<uint8_t> data, int timeoutMs) = 0;
  virtual HidIo interruptIn(uint8_t endpoint, std::span<uint8_t> data, int timeoutMs) = 0;
  virtual std::string lastError() const = 0;
};

class UsbBackend {
public:
  virtual ~UsbBackend() = default;
  // False when libusb cannot start (no USB file system, e.g. in a container); then the rest is empty.
  virtual bool available() const = 0;
  virtual std::string unavailableReason() const = 0;
  virtual std::vector<UsbDeviceInfo> enumerate() = 0;
  virtual bool hasHotplug() const = 0;
  // Called from handleEvents() (on the caller's thread), once per attach or detach.
  virtual void setHotplugHandler(std::function<void(UsbHotplugEvent, const UsbDeviceInfo&)> handler) = 0;
  // Waits up to timeoutMs for USB events and delivers the hotplug ones.
  virtual void handleEvents(int timeoutMs) = 0;
  // Opens the device and claims `interfaceNumber`; null on failure (reason in lastError()).
  virtual std::unique_ptr<UsbInterfaceIo> openInterface(const UsbDeviceInfo& device, int interfaceNumber) = 0;
  virtual std::string lastError() const = 0;
};

// libusb-1.0. available() is false when libusb_init fails.
std::unique_ptr<UsbBackend> makeLibusbBackend();

}  // namespace cavern::usb
