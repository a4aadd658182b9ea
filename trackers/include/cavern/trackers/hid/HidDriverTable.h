// Which driver takes which HID device: vendor/product ids, usage pages, and the factory for each driver.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "cavern/trackers/hid/HidTrackerDriver.h"

namespace cavern::hid {

struct HidDriverEntry {
  const char* driver;        // driver name ("android-head-tracker", "rift-dk2-cv1", "spacemouse")
  const char* device;        // what the entry is (model names)
  uint16_t vendorId;         // 0 = any
  uint16_t productId;        // 0 = any
  uint16_t usagePage;        // 0 = any
  uint16_t usage;            // 0 = any
  int interfaceNumber;       // -1 = any
  std::unique_ptr<HidTrackerDriver> (*make)();  // null: recognised, no driver (reason in `device`)
};

// Every entry, most specific first (id matches before the usage-page match of the Android tracker).
std::span<const HidDriverEntry> hidDriverTable() noexcept;
// The first entry matching the interface, or null.
const HidDriverEntry* matchHidDriver(const HidDeviceInfo& device) noexcept;
// The first entry for a USB vendor/product pair (for hotplug before any HID node exists), or null.
const HidDriverEntry* matchHidDriverByIds(uint16_t vendorId, uint16_t productId) noexcept;

}  // namespace cavern::hid
