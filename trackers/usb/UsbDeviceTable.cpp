// The table of recognised non-HID USB tracking devices (no driver in cavern; listed so `trackers list` can say so).
#include "cavern/trackers/usb/UsbDeviceTable.h"

namespace cavern::usb {
namespace {

const UsbDeviceEntry TABLE[] = {
    {0x2833, 0x0201, "Oculus DK2 positional camera", "UVC-like video over libusb: not supported (orientation comes from the HMD)"},
    {0x2833, 0x0211, "Oculus CV1 Sensor", "vendor-class video via the eSP770U bridge: not supported"},
    {0x131d, 0x0155, "NaturalPoint TrackIR", "vendor class, needs a firmware upload (linuxtrack): not supported"},
};

}  // namespace

std::span<const UsbDeviceEntry> usbDeviceTable() noexcept { return TABLE; }

const UsbDeviceEntry* matchUsbDevice(uint16_t vendorId, uint16_t productId) noexcept {
  for (const auto& e : TABLE)
    if (e.vendorId == vendorId && e.productId == productId) return &e;
  return nullptr;
}

}  // namespace cavern::usb
