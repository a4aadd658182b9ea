// Shipped defaults compiled into the binary, so `cavern` works from any directory.
#pragma once

#include <string_view>

namespace cavern::cli {

std::string_view embeddedCave4Json();     // display_configs/cave4.json
std::string_view embeddedDefaultTrack();  // trackers/data/default_track.csv

}  // namespace cavern::cli
