// Frame timing on the steady clock.
#include "FrameTiming.h"

#include <algorithm>
#include <chrono>

namespace cavern::bench {

FrameTimes timeFrames(int warmup, int frames, const std::function<void()>& frame) {
  for (int i = 0; i < warmup; ++i) frame();
  FrameTimes t;
  t.ms.reserve(size_t(frames));
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    t.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (t.ms.empty()) return t;
  std::vector<double> sorted = t.ms;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  t.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  t.best = sorted.front();
  return t;
}

}  // namespace cavern::bench
