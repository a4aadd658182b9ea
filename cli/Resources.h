// Finds shipped resources (display configs, tracks) whatever the working directory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "cavern/display/DisplayConfig.h"

namespace cavern::cli {

// Looks for `relative` (e.g. "display_configs/cave4.json") next to the executable, in its
// parent folders, in ../share/cavern, and in the source tree the binary was built from.
std::optional<std::filesystem::path> findResource(const std::string& relative);

// The display config named by --display (cavern JSON or a site format, by extension or content),
// or the shipped cave4.json (from disk, else embedded).
DisplayConfig loadDisplayOrDefault(const std::optional<std::string>& file);

}  // namespace cavern::cli
