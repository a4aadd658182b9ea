// The host monotonic clock every measurement and pose is timed on.
#include <chrono>

#include "cavern/trackers/Measurement.h"

namespace cavern {

double hostSeconds() noexcept {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace cavern
