// The real USB transport: libusb enumeration, hotplug callbacks queued to handleEvents, claimed-interface transfers.
#include <libusb-1.0/libusb.h>

#include <algorithm>
#include <deque>
#include <utility>

#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::usb {
namespace {

HidIo result(int rc, std::string& error) {
  if (rc >= 0) return {HidStatus::Ok, std::size_t(rc)};
  error = libusb_strerror(rc);
  switch (rc) {
    case LIBUSB_ERROR_TIMEOUT: return {HidStatus::Timeout, 0};
    case LIBUSB_ERROR_NO_DEVICE:
    case LIBUSB_ERROR_IO: return {HidStatus::DeviceGone, 0};
    default: return {HidStatus::Error, 0};
  }
}

UsbDeviceInfo describe(libusb_device* dev) {
  UsbDeviceInfo info;
  info.bus = libusb_get_bus_number(dev);
  info.address = libusb_get_device_address(dev);
  libusb_device_descriptor dd{};
  if (libusb_get_device_descriptor(dev, &dd) == 0) {
    info.vendorId = dd.idVendor;
    info.productId = dd.idProduct;
  }
  libusb_config_descriptor* cfg = nullptr;
  if (libusb_get_active_config_descriptor(dev, &cfg) == 0 && cfg) {
    for (int i = 0; i < cfg->bNumInterfaces; ++i) {
      const libusb_interface& itf = cfg->interface[i];
      if (itf.num_altsetting < 1) continue;
      const libusb_interface_descriptor& alt = itf.altsetting[0];
      UsbInterfaceInfo u;
      u.number = alt.bInterfaceNumber;
      u.interfaceClass = alt.bInterfaceClass;
      u.subclass = alt.bInterfaceSubClass;
      u.protocol = alt.bInterfaceProtocol;
      for (int e = 0; e < alt.bNumEndpoints; ++e) {
        const libusb_endpoint_descriptor& ep = alt.endpoint[e];
        if ((ep.bmAttributes & 3) == LIBUSB_TRANSFER_TYPE_INTERRUPT && (ep.bEndpointAddress & 0x80)) {
          u.interruptIn = ep.bEndpointAddress;
          u.maxPacket = ep.wMaxPacketSize;
          break;
        }
      }
      info.interfaces.push_back(u);
    }
    libusb_free_config_descriptor(cfg);
  }
  return info;
}

class LibusbInterface final : public UsbInterfaceIo {
public:
  LibusbInterface(libusb_device_handle* h, int iface) : mHandle(h), mInterface(iface) {}
  ~LibusbInterface() override {
    libusb_release_interface(mHandle, mInterface);  // re-attaches the kernel driver (auto-detach)
    libusb_close(mHandle);
  }
  HidIo control(uint8_t requestType, uint8_t request, uint16_t value, uint16_t index, std::span<uint8_t> data,
                int timeoutMs) override {
    const int rc = libusb_control_transfer(mHandle, requestType, request, value, index, data.data(),
                                           uint16_t(std::min<std::size_t>(data.size(), 0xFFFF)), unsigned(timeoutMs));
    return result(rc, mError);
  }
  HidIo interruptIn(uint8_t endpoint, std::span<uint8_t> data, int timeoutMs) override {
    int got = 0;
    const int rc = libusb_interrupt_transfer(mHandle, endpoint, data.data(), int(data.size()), &got, unsigned(timeoutMs));
    if (rc == 0) return {HidStatus::Ok, std::size_t(got)};
    return result(rc, mError);
  }
  std::string lastError() const override { return mError; }

private:
  libusb_device_handle* mHandle;
  int mInterface;
  std::string mError;
};

class LibusbBackend final : public UsbBackend {
public:
  LibusbBackend() {
    const int rc = libusb_init(&mContext);
    if (rc != 0) {
      mContext = nullptr;
      mReason = std::string("libusb_init failed: ") + libusb_strerror(rc) + " (no USB file system?)";
    }
  }
  ~LibusbBackend() override {
    if (mContext) {
      if (mHotplugRegistered) libusb_hotplug_deregister_callback(mContext, mHotplugHandle);
      libusb_exit(mContext);
    }
  }
  bool available() const override { return mContext != nullptr; }
  std::string unavailableReason() const override { return mReason; }

  std::vector<UsbDeviceInfo> enumerate() override {
    std::vector<UsbDeviceInfo> out;
    if (!mContext) return out;
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(mContext, &list);
    for (ssize_t i = 0; i < n; ++i) out.push_back(describe(list[i]));
    if (list) libusb_free_device_list(list, 1);
    return out;
  }

  bool hasHotplug() const override { return mContext && libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG); }

  void setHotplugHandler(std::function<void(UsbHotplugEvent, const UsbDeviceInfo&)> handler) override {
    mHandler = std::move(handler);
    if (!hasHotplug() || mHotplugRegistered) return;
    const int rc = libusb_hotplug_register_callback(
        mContext, libusb_hotplug_event(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        libusb_hotplug_flag(0), LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
        &LibusbBackend::onHotplug, this, &mHotplugHandle);
    mHotplugRegistered = rc == LIBUSB_SUCCESS;
    if (!mHotplugRegistered) mError = std::string("hotplug registration failed: ") + libusb_strerror(rc);
  }

  void handleEvents(int timeoutMs) override {
    if (!mContext) return;
    timeval tv{timeoutMs / 1000, (timeoutMs % 1000) * 1000};
    libusb_handle_events_timeout_completed(mContext, &tv, nullptr);
    // Deliver outside libusb's callback, where opening devices is allowed.
    while (!mQueue.empty()) {
      auto [event, info] = std::move(mQueue.front());
      mQueue.pop_front();
      if (mHandler) mHandler(event, info);
    }
  }

  std::unique_ptr<UsbInterfaceIo> openInterface(const UsbDeviceInfo& device, int interfaceNumber) override {
    if (!mContext) return nullptr;
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(mContext, &list);
    libusb_device_handle* handle = nullptr;
    for (ssize_t i = 0; i < n && !handle; ++i) {
      if (libusb_get_bus_number(list[i]) != device.bus || libusb_get_device_address(list[i]) != device.address) continue;
      const int rc = libusb_open(list[i], &handle);
      if (rc != 0) {
        mError = std::string("libusb_open: ") + libusb_strerror(rc);
        handle = nullptr;
        break;
      }
    }
    if (list) libusb_free_device_list(list, 1);
    if (!handle) {
      if (mError.empty()) mError = "device " + device.id() + " not found";
      return nullptr;
    }
    libusb_set_auto_detach_kernel_driver(handle, 1);
    const int rc = libusb_claim_interface(handle, interfaceNumber);
    if (rc != 0) {
      mError = std::string("libusb_claim_interface: ") + libusb_strerror(rc);
      libusb_close(handle);
      return nullptr;
    }
    return std::make_unique<LibusbInterface>(handle, interfaceNumber);
  }
  std::string lastError() const override { return mError; }

private:
  static int LIBUSB_CALL onHotplug(libusb_context*, libusb_device* dev, libusb_hotplug_event event, void* self) {
    auto* b = static_cast<LibusbBackend*>(self);
    b->mQueue.emplace_back(event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED ? UsbHotplugEvent::Arrived : UsbHotplugEvent::Left,
                           describe(dev));
    return 0;  // stay registered
  }

  libusb_context* mContext = nullptr;
  std::string mReason, mError;
  std::function<void(UsbHotplugEvent, const UsbDeviceInfo&)> mHandler;
  libusb_hotplug_callback_handle mHotplugHandle{};
  bool mHotplugRegistered = false;
  std::deque<std::pair<UsbHotplugEvent, UsbDeviceInfo>> mQueue;
};

}  // namespace

std::unique_ptr<UsbBackend> makeLibusbBackend() { return std::make_unique<LibusbBackend>(); }

}  // namespace cavern::usb
