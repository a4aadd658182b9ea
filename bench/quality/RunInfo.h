// Where and when a benchmark ran: commit, uncommitted engine changes, machine load, CPU, date.
// (Also compiled into bench/scaling/.)
#pragma once

#include <string>

namespace cavern::bench {

struct RunInfo {
  std::string commit;       // git HEAD of the source tree at run time ("unknown" without git)
  std::string engineDirty;  // `git status --porcelain -- engine` in one line; empty: clean
  std::string loadAverage;  // /proc/loadavg's 1, 5 and 15 minute averages
  std::string cpu;          // /proc/cpuinfo's first model name
  int cpus = 0;             // online CPUs
  std::string dateUtc;      // ISO 8601

  // The commit plus "+dirty" when engine/ has uncommitted changes (the binary may include them).
  std::string commitLabel() const { return engineDirty.empty() ? commit : commit + "+dirty"; }
};

// Reads the above; sourceDir is the repository root (for git).
RunInfo readRunInfo(const std::string& sourceDir);
// The current 1, 5 and 15 minute load averages.
std::string loadAverageNow();

}  // namespace cavern::bench
