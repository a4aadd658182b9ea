// The scripted USB backend: queued attach/detach events and claimed interfaces that answer from a script.
#include "cavern/trackers/usb/ScriptedUsb.h"

#include <algorithm>
#include <cstring>

namespace cavern::usb {
namespace {

class ScriptedInterfaceIo final : public UsbInterfaceIo {
public:
  ScriptedInterfaceIo(std::shared_ptr<ScriptedUsbInterface> script, std::shared_ptr<bool> present,
                      std::shared_ptr<ScriptedUsbBackend::Shared> log)
      : mScript(std::move(script)), mPresent(std::move(present)), mLog(std::move(log)) {
    ++mLog->open;
  }
  ~ScriptedInterfaceIo() override { --mLog->open; }

  HidIo control(uint8_t requestType, uint8_t request, uint16_t value, uint16_t index, std::span<uint8_t> data,
                int) override {
    if (!*mPresent) return fail(HidStatus::DeviceGone, "no device");
    mLog->controls.push_back({requestType, request, value, index,
                              (requestType & 0x80) ? std::vector<uint8_t>{} : std::vector<uint8_t>(data.begin(), data.end())});
    if (!(requestType & 0x80)) return {HidStatus::Ok, data.size()};
    const std::vector<uint8_t>* src = nullptr;
    if (request == 0x06 && value == 0x2200) src = &mScript->reportDescriptor;
    if (request == 0x01 && (value >> 8) == 3) {
      const auto it = mScript->featureReports.find(uint8_t(value & 0xFF));
      if (it != mScript->featureReports.end()) src = &it->second;
    }
    if (!src) return fail(HidStatus::Error, "pipe error (request not supported)");
    const std::size_t n = std::min(src->size(), data.size());
    if (n) std::memcpy(data.data(), src->data(), n);
    return {HidStatus::Ok, n};
  }
  HidIo interruptIn(uint8_t, std::span<uint8_t> data, int) override {
    if (!*mPresent) return fail(HidStatus::DeviceGone, "no device");
    if (mScript->reads.empty()) return {HidStatus::Timeout, 0};
    hid::ScriptedEvent e = std::move(mScript->reads.front());
    mScript->reads.pop_front();
    if (e.kind == hid::ScriptedEvent::Timeout) return {HidStatus::Timeout, 0};
    if (e.kind == hid::ScriptedEvent::Gone) {
      *mPresent = false;
      return fail(HidStatus::DeviceGone, "no device");
    }
    const std::size_t n = std::min(e.bytes.size(), data.size());
    if (n) std::memcpy(data.data(), e.bytes.data(), n);
    return {HidStatus::Ok, n};
  }
  std::string lastError() const override { return mError; }

private:
  HidIo fail(HidStatus s, const char* why) {
    mError = why;
    return {s, 0};
  }
  std::shared_ptr<ScriptedUsbInterface> mScript;
  std::shared_ptr<bool> mPresent;
  std::shared_ptr<ScriptedUsbBackend::Shared> mLog;
  std::string mError;
};

}  // namespace

void ScriptedUsbBackend::attach(ScriptedUsbDevice device) {
  mQueue.emplace_back(UsbHotplugEvent::Arrived, device.info);
  Attached a;
  a.info = device.info;
  for (auto& [n, itf] : device.interfaces) a.interfaces[n] = std::make_shared<ScriptedUsbInterface>(std::move(itf));
  a.present = std::make_shared<bool>(true);
  mDevices.push_back(std::move(a));
}

void ScriptedUsbBackend::detach(uint8_t bus, uint8_t address) {
  for (auto it = mDevices.begin(); it != mDevices.end(); ++it)
    if (it->info.bus == bus && it->info.address == address) {
      *it->present = false;
      mQueue.emplace_back(UsbHotplugEvent::Left, it->info);
      mDevices.erase(it);
      return;
    }
}

std::vector<UsbDeviceInfo> ScriptedUsbBackend::enumerate() {
  std::vector<UsbDeviceInfo> out;
  if (!mAvailable) return out;
  for (const auto& d : mDevices) out.push_back(d.info);
  return out;
}

void ScriptedUsbBackend::handleEvents(int) {
  if (!mHotplug) {
    mQueue.clear();
    return;
  }
  while (!mQueue.empty()) {
    auto [event, info] = std::move(mQueue.front());
    mQueue.pop_front();
    if (mHandler) mHandler(event, info);
  }
}

std::unique_ptr<UsbInterfaceIo> ScriptedUsbBackend::openInterface(const UsbDeviceInfo& device, int interfaceNumber) {
  for (auto& d : mDevices)
    if (d.info.bus == device.bus && d.info.address == device.address) {
      const auto it = d.interfaces.find(interfaceNumber);
      if (it == d.interfaces.end()) break;
      return std::make_unique<ScriptedInterfaceIo>(it->second, d.present, mLog);
    }
  mError = "cannot claim interface " + std::to_string(interfaceNumber) + " of " + device.id();
  return nullptr;
}

}  // namespace cavern::usb
