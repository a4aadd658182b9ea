// Timing of repeated frames: warm-up, then median and best, wall clock and process CPU time.
#pragma once

#include <functional>
#include <span>
#include <vector>

namespace cavern::bench {

struct FrameTimes {
  std::vector<double> ms;  // wall clock, one per timed frame
  double median = 0.0;     // wall clock, ms
  double best = 0.0;       // wall clock, ms
  double cpuMedian = 0.0;  // process CPU time (user + system, all threads) per frame, median, ms
};

// Runs every renderer's frame() `warmup` times untimed, then `frames` rounds in which each
// renderer renders one timed frame in turn (A B A B ...), so that all of them see the same
// machine load over the run (the machine is shared); returns one FrameTimes per renderer.
std::vector<FrameTimes> timeInterleaved(int warmup, int frames, std::span<const std::function<void()>> renderers);

}  // namespace cavern::bench
