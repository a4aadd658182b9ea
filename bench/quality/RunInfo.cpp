// RunInfo from git (popen), /proc/loadavg, /proc/cpuinfo and the clock.
#include "RunInfo.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

namespace cavern::bench {

namespace {

std::string run(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

std::string loadAverageNow() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

RunInfo readRunInfo(const std::string& sourceDir) {
  RunInfo info;
  info.commit = run("git -C '" + sourceDir + "' rev-parse HEAD 2>/dev/null");
  if (info.commit.empty()) info.commit = "unknown";
  std::string dirty = run("git -C '" + sourceDir + "' status --porcelain -- engine 2>/dev/null");
  for (char& c : dirty)
    if (c == '\n') c = ';';
  info.engineDirty = dirty;
  info.loadAverage = loadAverageNow();
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      info.cpu = line.substr(line.find(':') + 2);
      break;
    }
  info.cpus = static_cast<int>(std::thread::hardware_concurrency());
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  info.dateUtc = date;
  return info;
}

}  // namespace cavern::bench
