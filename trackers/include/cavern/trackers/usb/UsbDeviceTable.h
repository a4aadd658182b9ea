// USB devices cavern recognises that are not HID trackers (cameras, vendor-class trackers), and why none is driven.
#pragma once

#include <cstdint>
#include <span>

namespace cavern::usb {

struct UsbDeviceEntry {
  uint16_t vendorId;
  uint16_t productId;
  const char* device;  // model
  const char* note;    // what it would take (trackers.md section 6)
};

std::span<const UsbDeviceEntry> usbDeviceTable() noexcept;
const UsbDeviceEntry* matchUsbDevice(uint16_t vendorId, uint16_t productId) noexcept;

}  // namespace cavern::usb
