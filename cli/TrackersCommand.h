// `cavern trackers`: lists attached HID/USB tracker devices and which driver would take each; watches one.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

// args: the words after "trackers" ("list [--all]", "watch DEVICE [--seconds S]"). Returns the exit
// status; throws cavern::Error on bad input.
int trackersCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
