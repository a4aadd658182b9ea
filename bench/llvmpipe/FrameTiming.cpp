// Interleaved frame timing on the steady clock and the process CPU clock.
#include "FrameTiming.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace cavern::bench {

namespace {

double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<FrameTimes> timeInterleaved(int warmup, int frames, std::span<const std::function<void()>> renderers) {
  for (int i = 0; i < warmup; ++i)
    for (const auto& frame : renderers) frame();
  std::vector<FrameTimes> out(renderers.size());
  std::vector<std::vector<double>> cpu(renderers.size());
  for (int i = 0; i < frames; ++i)
    for (size_t r = 0; r < renderers.size(); ++r) {
      const double c0 = cpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      renderers[r]();
      out[r].ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      cpu[r].push_back(cpuMs() - c0);
    }
  for (size_t r = 0; r < renderers.size(); ++r) {
    out[r].median = median(out[r].ms);
    out[r].best = out[r].ms.empty() ? 0.0 : *std::min_element(out[r].ms.begin(), out[r].ms.end());
    out[r].cpuMedian = median(cpu[r]);
  }
  return out;
}

}  // namespace cavern::bench
