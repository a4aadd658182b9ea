// Listing attached tracker devices: HID interfaces through the driver table, USB devices through both tables.
#include "cavern/trackers/usb/TrackerDeviceList.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "cavern/trackers/hid/HidDriverTable.h"
#include "cavern/trackers/usb/UsbDeviceTable.h"

namespace cavern::usb {
namespace {

std::string hex4(uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v);
  return b;
}

std::string ids(uint16_t vid, uint16_t pid) { return hex4(vid) + ":" + hex4(pid); }

}  // namespace

TrackerDeviceList listTrackerDevices(hid::HidBackend& hid, UsbBackend& usb, bool all) {
  TrackerDeviceList list;
  std::set<std::string> coveredIds;  // vid:pid pairs shown through hidraw
  const auto hidDevices = hid.enumerate();
  list.hidInterfacesSeen = hidDevices.size();
  for (const auto& d : hidDevices) {
    const hid::HidDriverEntry* e = hid::matchHidDriver(d);
    if (!e && !all) continue;
    TrackerDeviceRow r;
    r.ids = ids(d.vendorId, d.productId);
    r.name = !d.product.empty() ? d.product : e ? e->device : "";
    r.via = "hidraw " + d.path + " (" + (d.bus.empty() ? "unknown" : d.bus) +
            (d.interfaceNumber >= 0 ? ", interface " + std::to_string(d.interfaceNumber) : "") + ")";
    r.driver = e && e->make ? e->driver : "-";
    r.note = !e ? "no driver" : !e->make ? e->device : std::string(e->driver) == "android-head-tracker"
                                                           ? "if its sensor description reads #AndroidHeadTracker#1.0"
                                                           : "";
    coveredIds.insert(r.ids);
    list.rows.push_back(std::move(r));
  }
  list.usbAvailable = usb.available();
  list.usbUnavailableReason = usb.unavailableReason();
  if (list.usbAvailable) {
    const auto usbDevices = usb.enumerate();
    list.usbDevicesSeen = usbDevices.size();
    for (const auto& d : usbDevices) {
      const std::string id = ids(d.vendorId, d.productId);
      if (coveredIds.count(id)) continue;
      const hid::HidDriverEntry* e = hid::matchHidDriverByIds(d.vendorId, d.productId);
      const UsbDeviceEntry* u = matchUsbDevice(d.vendorId, d.productId);
      if (!e && !u && !all) continue;
      TrackerDeviceRow r;
      r.ids = id;
      if (e) {
        const UsbInterfaceInfo* itf = e->interfaceNumber >= 0 ? d.interface(e->interfaceNumber) : d.firstHidInterface();
        r.name = e->device;
        r.driver = e->driver;
        r.via = "libusb " + d.id() + (itf ? " interface " + std::to_string(itf->number) : "");
        r.note = "no hidraw node: raw interrupt transfers";
      } else if (u) {
        r.name = u->device;
        r.driver = "-";
        r.via = "usb " + d.id();
        r.note = u->note;
      } else {
        r.driver = "-";
        r.via = "usb " + d.id();
        r.note = "no driver";
      }
      list.rows.push_back(std::move(r));
    }
  }
  return list;
}

std::string formatTrackerDeviceList(const TrackerDeviceList& list) {
  std::string out;
  if (list.rows.empty()) {
    out = "No tracker devices found (" + std::to_string(list.hidInterfacesSeen) + " HID interfaces, ";
    out += list.usbAvailable ? std::to_string(list.usbDevicesSeen) + " USB devices" : "no USB file system";
    out += ").\n";
    return out;
  }
  std::size_t w[4] = {3, 6, 3, 4};
  for (const auto& r : list.rows) {
    w[0] = std::max(w[0], r.ids.size());
    w[1] = std::max(w[1], r.driver.size());
    w[2] = std::max(w[2], r.via.size());
    w[3] = std::max(w[3], r.name.size());
  }
  auto pad = [](const std::string& s, std::size_t n) { return s + std::string(n > s.size() ? n - s.size() : 0, ' '); };
  out += pad("ids", w[0]) + "  " + pad("driver", w[1]) + "  " + pad("via", w[2]) + "  " + pad("name", w[3]) + "  note\n";
  for (const auto& r : list.rows)
    out += pad(r.ids, w[0]) + "  " + pad(r.driver, w[1]) + "  " + pad(r.via, w[2]) + "  " + pad(r.name, w[3]) + "  " +
           r.note + "\n";
  if (!list.usbAvailable) out += "(USB not searched: " + list.usbUnavailableReason + ")\n";
  return out;
}

}  // namespace cavern::usb
