// `cavern align`: alignment test patterns on the display's outputs, with eye swap and IPD adjusted at run time.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

// args: the words after "align". Returns the exit status; throws cavern::Error on bad input.
int alignCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
