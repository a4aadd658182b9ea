// The cavern subcommands; each returns the process exit status.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

int frustumCommand(const std::vector<std::string>& args);
int replayCommand(const std::vector<std::string>& args);
int renderCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
