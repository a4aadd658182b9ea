// `cavern record`: records a live tracker's poses into a cavern CSV head track.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

int recordCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
