// `cavern run`: the live frame loop on the display's outputs (windows, or headless), tracked or with a simulated head.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

int runCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
