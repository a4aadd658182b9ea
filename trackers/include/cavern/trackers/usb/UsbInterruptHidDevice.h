// A HidDevice over raw USB: interrupt-IN reads and HID class requests, for HID interfaces without a hidraw node.
#pragma once

#include <memory>

#include "cavern/trackers/hid/HidTransport.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::usb {

// HID class requests (HID 1.11 section 7.2) on the interface: GET_REPORT / SET_REPORT with report
// type 3 (feature), GET_DESCRIPTOR (0x22, report descriptor). Report ids travel as USB sends them:
// numbered reports start with their id byte, unnumbered ones (id 0) carry no id on the wire and get
// a 0 byte in front here, as hidapi does.
class UsbInterruptHidDevice final : public hid::HidDevice {
public:
  UsbInterruptHidDevice(std::unique_ptr<UsbInterfaceIo> io, hid::HidDeviceInfo info, UsbInterfaceInfo interface);
  const hid::HidDeviceInfo& info() const override { return mInfo; }
  hid::HidIo read(std::span<uint8_t> buf, int timeoutMs) override;
  hid::HidIo getFeatureReport(std::span<uint8_t> buf) override;
  hid::HidIo sendFeatureReport(std::span<const uint8_t> report) override;
  std::vector<uint8_t> reportDescriptor() override;
  std::string lastError() const override { return mIo->lastError(); }

  static constexpr uint8_t GET_REPORT = 0x01;
  static constexpr uint8_t SET_REPORT = 0x09;
  static constexpr uint8_t GET_DESCRIPTOR = 0x06;
  static constexpr uint8_t FEATURE = 3;  // report type in the high byte of wValue
  static constexpr int CONTROL_TIMEOUT_MS = 1000;

private:
  std::unique_ptr<UsbInterfaceIo> mIo;
  hid::HidDeviceInfo mInfo;
  UsbInterfaceInfo mInterface;
};

}  // namespace cavern::usb
