// End-to-end test helpers (see E2eSupport.h).
#include "E2eSupport.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace cavern::e2e {

CommandResult runCavern(const std::string& args) {
  CommandResult r;
  const std::string cmd = std::string(CAVERN_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string sourcePath(const std::string& relative) { return std::string(CAVERN_SOURCE_DIR) + "/" + relative; }

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path freshTempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("cavern_e2e_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<RawWall> rawWallsOfMetreConfig(const std::string& file) {
  const auto j = nlohmann::json::parse(readFile(file));
  if (j.at("units") != "m") throw std::runtime_error(file + ": this helper reads metre configs only");
  std::vector<RawWall> out;
  for (const auto& w : j.at("walls")) {
    RawWall r;
    r.name = w.at("name");
    r.output = w.value("output", r.name);
    const auto& c = w.at("corners");
    auto v3 = [](const nlohmann::json& a) { return gt::V3{a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}; };
    r.wall.lowerLeft = v3(c.at("lower_left"));
    r.wall.lowerRight = v3(c.at("lower_right"));
    r.wall.upperLeft = v3(c.at("upper_left"));
    r.wall.pixelsX = w.at("resolution")[0];
    r.wall.pixelsY = w.at("resolution")[1];
    out.push_back(r);
  }
  return out;
}

}  // namespace cavern::e2e
