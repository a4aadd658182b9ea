// A scripted USB backend for tests: devices attach and detach on cue; claimed interfaces play scripted transfers.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "cavern/trackers/hid/ScriptedHid.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::usb {

// What a claimed HID interface answers: GET_DESCRIPTOR(report), GET_REPORT(feature) by id, and
// interrupt-IN reads from `reads` (Gone: the device is unplugged from then on).
struct ScriptedUsbInterface {
  std::vector<uint8_t> reportDescriptor;
  std::map<uint8_t, std::vector<uint8_t>> featureReports;  // id -> bytes as sent on the wire
  std::deque<hid::ScriptedEvent> reads;
};

struct ScriptedUsbDevice {
  UsbDeviceInfo info;
  std::map<int, ScriptedUsbInterface> interfaces;  // by interface number (only those that can be claimed)
};

// Single-threaded. attach()/detach() queue hotplug events that handleEvents() delivers.
class ScriptedUsbBackend final : public UsbBackend {
public:
  explicit ScriptedUsbBackend(bool available = true, bool hotplug = true)
      : mAvailable(available), mHotplug(hotplug) {}
  void attach(ScriptedUsbDevice device);
  void detach(uint8_t bus, uint8_t address);

  bool available() const override { return mAvailable; }
  std::string unavailableReason() const override { return mAvailable ? "" : "no USB file system (scripted)"; }
  std::vector<UsbDeviceInfo> enumerate() override;
  bool hasHotplug() const override { return mHotplug; }
  void setHotplugHandler(std::function<void(UsbHotplugEvent, const UsbDeviceInfo&)> handler) override {
    mHandler = std::move(handler);
  }
  void handleEvents(int timeoutMs) override;
  std::unique_ptr<UsbInterfaceIo> openInterface(const UsbDeviceInfo& device, int interfaceNumber) override;
  std::string lastError() const override { return mError; }

  // Control transfers seen (requestType, request, value, index, data), oldest first.
  struct ControlRecord {
    uint8_t requestType, request;
    uint16_t value, index;
    std::vector<uint8_t> data;
  };
  const std::vector<ControlRecord>& controls() const noexcept { return mLog->controls; }
  int openInterfaces() const noexcept { return mLog->open; }

  struct Shared {
    std::vector<ControlRecord> controls;
    int open = 0;
  };
  struct Attached {
    UsbDeviceInfo info;
    std::map<int, std::shared_ptr<ScriptedUsbInterface>> interfaces;  // shared with claimed handles
    std::shared_ptr<bool> present;
  };

private:
  bool mAvailable, mHotplug;
  std::vector<Attached> mDevices;
  std::deque<std::pair<UsbHotplugEvent, UsbDeviceInfo>> mQueue;
  std::function<void(UsbHotplugEvent, const UsbDeviceInfo&)> mHandler;
  std::shared_ptr<Shared> mLog = std::make_shared<Shared>();
  std::string mError;
};

}  // namespace cavern::usb
