// The host clock for frame loops (steady_clock seconds) and its waiting.
#include "cavern/frame/FrameClock.h"

#include <chrono>
#include <thread>

namespace cavern {

double SteadyFrameClock::now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void SteadyFrameClock::waitUntil(double t) {
  // Sleep to within half a millisecond (the scheduler's wake-up slack), then yield-spin.
  constexpr double SPIN_S = 0.0005;
  const double left = t - now();
  if (left > SPIN_S) std::this_thread::sleep_for(std::chrono::duration<double>(left - SPIN_S));
  while (now() < t) std::this_thread::yield();
}

}  // namespace cavern
