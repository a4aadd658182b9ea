// The real HID transport: hidapi over Linux hidraw (enumeration, open, timed reads, feature reports).
#include <hidapi/hidapi.h>

#include <cwchar>
#include <fstream>
#include <iterator>
#include <mutex>

#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {
namespace {

std::string narrow(const wchar_t* w) {
  std::string s;
  if (!w) return s;
  for (; *w; ++w) s.push_back(*w >= 0x20 && *w < 0x7f ? char(*w) : '?');
  return s;
}

const char* busName(hid_bus_type b) {
  switch (b) {
    case HID_API_BUS_USB: return "usb";
    case HID_API_BUS_BLUETOOTH: return "bluetooth";
    case HID_API_BUS_I2C: return "i2c";
    case HID_API_BUS_SPI: return "spi";
    default: return "unknown";
  }
}

HidDeviceInfo infoFrom(const hid_device_info& d) {
  HidDeviceInfo i;
  i.path = d.path ? d.path : "";
  i.vendorId = d.vendor_id;
  i.productId = d.product_id;
  i.serial = narrow(d.serial_number);
  i.manufacturer = narrow(d.manufacturer_string);
  i.product = narrow(d.product_string);
  i.usagePage = d.usage_page;
  i.usage = d.usage;
  i.interfaceNumber = d.interface_number;
  i.bus = busName(d.bus_type);
  return i;
}

// hid_init once per process (hidapi's own state is global).
bool initHidapi() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] { ok = hid_init() == 0; });
  return ok;
}

class HidapiDevice final : public HidDevice {
public:
  HidapiDevice(hid_device* h, HidDeviceInfo info) : mHandle(h), mInfo(std::move(info)) {}
  ~HidapiDevice() override { hid_close(mHandle); }
  const HidDeviceInfo& info() const override { return mInfo; }

  HidIo read(std::span<uint8_t> buf, int timeoutMs) override {
    const int n = hid_read_timeout(mHandle, buf.data(), buf.size(), timeoutMs);
    if (n > 0) return {HidStatus::Ok, std::size_t(n)};
    if (n == 0) return {HidStatus::Timeout, 0};
    // hidraw: a failed read or poll means the node is no longer usable (unplug, driver unbound).
    mError = narrow(hid_error(mHandle));
    return {HidStatus::DeviceGone, 0};
  }
  HidIo getFeatureReport(std::span<uint8_t> buf) override {
    if (buf.empty()) return {HidStatus::Error, 0};
    const int n = hid_get_feature_report(mHandle, buf.data(), buf.size());
    if (n >= 0) return {HidStatus::Ok, std::size_t(n)};
    mError = narrow(hid_error(mHandle));
    return {HidStatus::Error, 0};
  }
  HidIo sendFeatureReport(std::span<const uint8_t> report) override {
    if (report.empty()) return {HidStatus::Error, 0};
    const int n = hid_send_feature_report(mHandle, report.data(), report.size());
    if (n >= 0) return {HidStatus::Ok, std::size_t(n)};
    mError = narrow(hid_error(mHandle));
    return {HidStatus::Error, 0};
  }
  std::vector<uint8_t> reportDescriptor() override {
    // /dev/hidrawN -> /sys/class/hidraw/hidrawN/device/report_descriptor
    const auto slash = mInfo.path.rfind('/');
    const std::string node = slash == std::string::npos ? mInfo.path : mInfo.path.substr(slash + 1);
    std::ifstream in("/sys/class/hidraw/" + node + "/device/report_descriptor", std::ios::binary);
    if (!in) return {};
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  std::string lastError() const override { return mError; }

private:
  hid_device* mHandle;
  HidDeviceInfo mInfo;
  std::string mError;
};

class HidapiBackend final : public HidBackend {
public:
  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId, uint16_t productId) override {
    std::vector<HidDeviceInfo> out;
    if (!initHidapi()) {
      mError = "hid_init failed";
      return out;
    }
    hid_device_info* list = hid_enumerate(vendorId, productId);
    for (const hid_device_info* d = list; d; d = d->next) out.push_back(infoFrom(*d));
    hid_free_enumeration(list);
    return out;
  }
  std::unique_ptr<HidDevice> openPath(const std::string& path) override {
    if (!initHidapi()) {
      mError = "hid_init failed";
      return nullptr;
    }
    hid_device* h = hid_open_path(path.c_str());
    if (!h) {
      mError = "cannot open " + path + ": " + narrow(hid_error(nullptr));
      return nullptr;
    }
    HidDeviceInfo info;
    info.path = path;
    if (const hid_device_info* d = hid_get_device_info(h)) info = infoFrom(*d);
    return std::make_unique<HidapiDevice>(h, std::move(info));
  }
  std::string lastError() const override { return mError; }

private:
  std::string mError;
};

}  // namespace

std::unique_ptr<HidBackend> makeHidapiBackend() { return std::make_unique<HidapiBackend>(); }

}  // namespace cavern::hid
