// `cavern check-display`: prints a display's walls, seams and residuals and draws its layout as a PNG.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

// args: the words after "check-display". Returns the exit status; throws cavern::Error on bad input.
int checkDisplayCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
