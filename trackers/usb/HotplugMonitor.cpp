// Hotplug-driven tracker sessions: attach -> match -> open (hidraw or libusb interrupt), detach -> close.
#include "cavern/trackers/usb/HotplugMonitor.h"

#include <algorithm>

#include "cavern/trackers/hid/HidDriverTable.h"
#include "cavern/trackers/hid/ReportDescriptor.h"
#include "cavern/trackers/usb/UsbInterruptHidDevice.h"

namespace cavern::usb {

struct HotplugMonitor::Open {
  Tracker summary;
  std::unique_ptr<hid::HidTrackerSession> session;
};

HotplugMonitor::HotplugMonitor(UsbBackend& usb, hid::HidBackend& hid, MeasurementSink& sink, Options options)
    : mUsb(usb), mHid(hid), mSink(sink), mOptions(options) {}

HotplugMonitor::~HotplugMonitor() { mUsb.setHotplugHandler(nullptr); }

bool HotplugMonitor::wanted(const char* driver) const {
  return mOptions.drivers.empty() ||
         std::find(mOptions.drivers.begin(), mOptions.drivers.end(), std::string(driver)) != mOptions.drivers.end();
}

bool HotplugMonitor::isOpen(const std::string& usbId) const {
  return std::any_of(mOpen.begin(), mOpen.end(), [&](const auto& o) { return o->summary.usbId == usbId; });
}

bool HotplugMonitor::openViaHidraw(const UsbDeviceInfo& device) {
  bool any = false;
  for (const hid::HidDeviceInfo& d : mHid.enumerate(device.vendorId, device.productId)) {
    if (d.bus == "bluetooth" || d.bus == "i2c" || d.bus == "spi") continue;  // not this USB device
    const hid::HidDriverEntry* e = hid::matchHidDriver(d);
    if (!e || !e->make || !wanted(e->driver)) continue;
    hid::HidSelector sel;
    sel.path = d.path;
    auto o = std::make_unique<Open>();
    o->session = std::make_unique<hid::HidTrackerSession>(mHid, sel, e->make(), mSink, mOptions.session);
    o->summary = {device.id(), e->driver, "hidraw " + d.path, o->session.get()};
    mOpen.push_back(std::move(o));
    any = true;
  }
  return any;
}

namespace {

// A HID interface with ids no entry names: read its report descriptor over the wire and look for
// the Android head tracker's collection (Sensors / Other: Custom), as hidraw enumeration would.
const hid::HidDriverEntry* probeByDescriptor(UsbBackend& usb, const UsbDeviceInfo& device, const UsbInterfaceInfo& itf) {
  auto io = usb.openInterface(device, itf.number);
  if (!io) return nullptr;
  hid::HidDeviceInfo info;
  info.vendorId = device.vendorId;
  info.productId = device.productId;
  info.interfaceNumber = itf.number;
  UsbInterruptHidDevice dev(std::move(io), info, itf);
  const auto parsed = hid::parseHidReportDescriptor(dev.reportDescriptor());
  if (!parsed.ok) return nullptr;
  const uint32_t app = parsed.descriptor.applicationUsage();
  info.usagePage = uint16_t(app >> 16);
  info.usage = uint16_t(app & 0xFFFF);
  const hid::HidDriverEntry* e = hid::matchHidDriver(info);
  return e && e->make ? e : nullptr;
}

}  // namespace

bool HotplugMonitor::openViaLibusb(const UsbDeviceInfo& device) {
  const hid::HidDriverEntry* e = hid::matchHidDriverByIds(device.vendorId, device.productId);
  const UsbInterfaceInfo* itf = e && e->interfaceNumber >= 0 ? device.interface(e->interfaceNumber) : device.firstHidInterface();
  if (!itf || itf->interruptIn == 0) return false;
  if (!e) e = probeByDescriptor(mUsb, device, *itf);
  if (!e || !wanted(e->driver)) return false;
  hid::HidDeviceInfo info;
  info.path = "libusb:" + device.id() + ":" + std::to_string(itf->number);
  info.vendorId = device.vendorId;
  info.productId = device.productId;
  info.interfaceNumber = itf->number;
  info.bus = "usb";
  UsbBackend* usb = &mUsb;
  const UsbDeviceInfo dev = device;
  const UsbInterfaceInfo iface = *itf;
  hid::HidTrackerSession::Opener opener = [usb, dev, iface, info]() -> std::unique_ptr<hid::HidDevice> {
    auto io = usb->openInterface(dev, iface.number);
    if (!io) return nullptr;
    return std::make_unique<UsbInterruptHidDevice>(std::move(io), info, iface);
  };
  auto o = std::make_unique<Open>();
  o->session = std::make_unique<hid::HidTrackerSession>(std::move(opener), e->make(), mSink, mOptions.session);
  o->summary = {device.id(), e->driver, "libusb " + device.id() + " interface " + std::to_string(itf->number),
                o->session.get()};
  mOpen.push_back(std::move(o));
  return true;
}

void HotplugMonitor::onEvent(UsbHotplugEvent event, const UsbDeviceInfo& device) {
  if (event == UsbHotplugEvent::Arrived) {
    ++mAttaches;
    if (isOpen(device.id())) return;
    if (openViaHidraw(device)) return;
    // Supported by id (or a HID interface that may be an Android tracker): wait for its hidraw node.
    if (hid::matchHidDriverByIds(device.vendorId, device.productId) || device.firstHidInterface())
      mPending.push_back({device, mNow});
    return;
  }
  ++mDetaches;
  const std::string id = device.id();
  mPending.erase(std::remove_if(mPending.begin(), mPending.end(), [&](const Pending& p) { return p.device.id() == id; }),
                 mPending.end());
  for (auto it = mOpen.begin(); it != mOpen.end();) {
    if ((*it)->summary.usbId == id) {
      (*it)->session->close();
      it = mOpen.erase(it);
    } else {
      ++it;
    }
  }
}

void HotplugMonitor::start(double now) {
  mNow = now;
  mUsb.setHotplugHandler([this](UsbHotplugEvent e, const UsbDeviceInfo& d) { onEvent(e, d); });
  for (const UsbDeviceInfo& d : mUsb.enumerate()) onEvent(UsbHotplugEvent::Arrived, d);
  // Trackers that are not on USB (Bluetooth head trackers, or no USB file system here): hidraw only.
  for (const hid::HidDeviceInfo& d : mHid.enumerate()) {
    if (d.bus == "usb" && mUsb.available()) continue;  // seen through USB above
    const hid::HidDriverEntry* e = hid::matchHidDriver(d);
    if (!e || !e->make || !wanted(e->driver)) continue;
    hid::HidSelector sel;
    sel.path = d.path;
    auto o = std::make_unique<Open>();
    o->session = std::make_unique<hid::HidTrackerSession>(mHid, sel, e->make(), mSink, mOptions.session);
    o->summary = {"hidraw", e->driver, "hidraw " + d.path, o->session.get()};
    mOpen.push_back(std::move(o));
  }
}

void HotplugMonitor::poll(double now, int timeoutMs) {
  mNow = now;
  mUsb.handleEvents(mOpen.empty() ? timeoutMs : 0);
  for (auto it = mPending.begin(); it != mPending.end();) {
    if (isOpen(it->device.id()) || openViaHidraw(it->device)) {
      it = mPending.erase(it);
    } else if (now - it->since >= mOptions.hidrawGraceSeconds) {
      if (mOptions.rawFallback) openViaLibusb(it->device);
      it = mPending.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& o : mOpen) o->session->poll(now);
}

std::vector<HotplugMonitor::Tracker> HotplugMonitor::trackers() const {
  std::vector<Tracker> out;
  for (const auto& o : mOpen) out.push_back(o->summary);
  return out;
}

}  // namespace cavern::usb
