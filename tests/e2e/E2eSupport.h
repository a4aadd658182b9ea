// Helpers for end-to-end tests: running the cavern CLI, reading shipped files, raw wall corners.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "GroundTruth.h"

namespace cavern::e2e {

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// Runs `cavern <args>` (the built CLI) through the shell and captures its output.
CommandResult runCavern(const std::string& args);

std::string sourcePath(const std::string& relative);  // CAVERN_SOURCE_DIR/relative
std::string readFile(const std::filesystem::path& p);
std::filesystem::path freshTempDir(const std::string& name);

// Raw corners (metres) of every wall of a cavern JSON config in metres, read with nlohmann::json
// independently of the engine's reader; upper_right ignored.
struct RawWall {
  std::string name, output;
  gt::Wall wall;
};
std::vector<RawWall> rawWallsOfMetreConfig(const std::string& file);

}  // namespace cavern::e2e
