// HID over raw USB transfers: interrupt reads, feature reports via class requests, the report descriptor.
#include "cavern/trackers/usb/UsbInterruptHidDevice.h"

#include <algorithm>
#include <cstring>

namespace cavern::usb {

const UsbInterfaceInfo* UsbDeviceInfo::interface(int number) const noexcept {
  for (const auto& i : interfaces)
    if (i.number == number) return &i;
  return nullptr;
}

const UsbInterfaceInfo* UsbDeviceInfo::firstHidInterface() const noexcept {
  for (const auto& i : interfaces)
    if (i.interfaceClass == 3 && i.interruptIn != 0) return &i;
  return nullptr;
}

UsbInterruptHidDevice::UsbInterruptHidDevice(std::unique_ptr<UsbInterfaceIo> io, hid::HidDeviceInfo info,
                                             UsbInterfaceInfo interface)
    : mIo(std::move(io)), mInfo(std::move(info)), mInterface(interface) {}

hid::HidIo UsbInterruptHidDevice::read(std::span<uint8_t> buf, int timeoutMs) {
  // libusb has no "block forever" timeout of -1: 0 means unlimited there.
  const int t = timeoutMs < 0 ? 0 : std::max(timeoutMs, 1);
  return mIo->interruptIn(mInterface.interruptIn, buf, t);
}

hid::HidIo UsbInterruptHidDevice::getFeatureReport(std::span<uint8_t> buf) {
  if (buf.empty()) return {HidStatus::Error, 0};
  const uint8_t id = buf[0];
  const uint16_t value = uint16_t(FEATURE << 8 | id);
  const uint16_t index = uint16_t(mInterface.number);
  if (id == 0) {  // unnumbered: the wire carries no id byte
    const HidIo r = mIo->control(0xA1, GET_REPORT, value, index, buf.subspan(1), CONTROL_TIMEOUT_MS);
    return r.ok() ? HidIo{HidStatus::Ok, r.bytes + 1} : r;
  }
  return mIo->control(0xA1, GET_REPORT, value, index, buf, CONTROL_TIMEOUT_MS);
}

hid::HidIo UsbInterruptHidDevice::sendFeatureReport(std::span<const uint8_t> report) {
  if (report.empty()) return {HidStatus::Error, 0};
  const uint8_t id = report[0];
  std::vector<uint8_t> data(report.begin() + (id == 0 ? 1 : 0), report.end());
  const HidIo r = mIo->control(0x21, SET_REPORT, uint16_t(FEATURE << 8 | id), uint16_t(mInterface.number), data,
                               CONTROL_TIMEOUT_MS);
  return r.ok() ? HidIo{HidStatus::Ok, report.size()} : r;
}

std::vector<uint8_t> UsbInterruptHidDevice::reportDescriptor() {
  std::vector<uint8_t> buf(4096, 0);
  const HidIo r = mIo->control(0x81, GET_DESCRIPTOR, 0x2200, uint16_t(mInterface.number), buf, CONTROL_TIMEOUT_MS);
  if (!r.ok()) return {};
  buf.resize(std::min(r.bytes, buf.size()));
  return buf;
}

}  // namespace cavern::usb
