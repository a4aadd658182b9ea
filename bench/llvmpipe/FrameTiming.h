// Wall-clock timing of repeated frames: warm-up, then median and best.
#pragma once

#include <functional>
#include <vector>

namespace cavern::bench {

struct FrameTimes {
  std::vector<double> ms;  // one per timed frame
  double median = 0.0;
  double best = 0.0;
};

// Runs frame() `warmup` times untimed, then `frames` times, each timed on the steady clock.
FrameTimes timeFrames(int warmup, int frames, const std::function<void()>& frame);

}  // namespace cavern::bench
