// Choosing a HID interface: usage filtering, selectors (path, serial, vendor:product) and opening by them.
#include <cstdlib>

#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {

std::vector<HidDeviceInfo> filterByUsage(const std::vector<HidDeviceInfo>& devices, uint16_t usagePage,
                                         uint16_t usage) {
  std::vector<HidDeviceInfo> out;
  for (const auto& d : devices)
    if (d.usagePage == usagePage && (usage == 0 || d.usage == usage)) out.push_back(d);
  return out;
}

bool HidSelector::matches(const HidDeviceInfo& d) const noexcept {
  if (vendorId != 0 && d.vendorId != vendorId) return false;
  if (productId != 0 && d.productId != productId) return false;
  if (!serial.empty() && d.serial != serial) return false;
  if (interfaceNumber >= 0 && d.interfaceNumber != interfaceNumber) return false;
  if (usagePage != 0 && d.usagePage != usagePage) return false;
  return true;
}

HidSelector HidSelector::sameDevice(const HidDeviceInfo& d) {
  HidSelector s;
  s.vendorId = d.vendorId;
  s.productId = d.productId;
  s.serial = d.serial;
  s.interfaceNumber = d.interfaceNumber;
  s.usagePage = d.usagePage;
  return s;
}

namespace {

bool parseHex16(const std::string& s, uint16_t& out) {
  if (s.empty() || s.size() > 4) return false;
  unsigned v = 0;
  for (char c : s) {
    v <<= 4;
    if (c >= '0' && c <= '9') v |= unsigned(c - '0');
    else if (c >= 'a' && c <= 'f') v |= unsigned(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F') v |= unsigned(c - 'A' + 10);
    else return false;
  }
  out = uint16_t(v);
  return true;
}

}  // namespace

HidSelectorParse parseHidSelector(const std::string& text) {
  HidSelectorParse r;
  if (text.rfind("path:", 0) == 0) {
    r.selector.path = text.substr(5);
    r.ok = !r.selector.path.empty();
  } else if (text.rfind("serial:", 0) == 0) {
    r.selector.serial = text.substr(7);
    r.ok = !r.selector.serial.empty();
  } else {
    const auto c1 = text.find(':');
    if (c1 != std::string::npos) {
      const auto c2 = text.find(':', c1 + 1);
      const std::string pid = text.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
      r.ok = parseHex16(text.substr(0, c1), r.selector.vendorId) && parseHex16(pid, r.selector.productId);
      if (r.ok && c2 != std::string::npos) {
        r.selector.serial = text.substr(c2 + 1);
        r.ok = !r.selector.serial.empty();
      }
    }
  }
  if (!r.ok) {
    r.selector = HidSelector{};
    r.error = "HID device '" + text +
              "': expected path:/dev/hidrawN, serial:SERIAL or VVVV:PPPP[:SERIAL] (hex vendor and product ids)";
  }
  return r;
}

std::unique_ptr<HidDevice> openHidDevice(HidBackend& backend, const HidSelector& selector) {
  if (!selector.path.empty()) return backend.openPath(selector.path);
  for (const auto& d : backend.enumerate(selector.vendorId, selector.productId))
    if (selector.matches(d))
      if (auto dev = backend.openPath(d.path)) return dev;
  return nullptr;
}

}  // namespace cavern::hid
