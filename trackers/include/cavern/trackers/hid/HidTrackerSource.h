// A PoseSource for `hid:` tracker specs: a LiveSource fed by a HID session (or by hotplug for "any") on its own thread.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/PoseSource.h"
#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {

// selector: "any" (every head tracker attached now or later: Android and Rift drivers, through
// USB hotplug and hidraw), "VVVV:PPPP[:SERIAL]", "/dev/hidrawN" or "path:/dev/hidrawN",
// "serial:SERIAL". options (the spec's keys): interval=MS (Android report interval, default 20),
// driver=NAME (use this driver instead of the table's choice). The returned source samples at
// host times; its driver thread runs until the source is destroyed. Throws cavern::Error when the
// selector or an option is bad, or when no attached device matches (with the hint to run
// `cavern trackers list`). `backend` null: hidapi.
std::unique_ptr<PoseSource> openHidTracker(const std::string& selector, const std::map<std::string, std::string>& options,
                                           LiveSourceOptions live, std::shared_ptr<HidBackend> backend = nullptr);

}  // namespace cavern::hid
