// LiveTracker::describe: the live source's description plus the driver's packet counters.
#include "cavern/trackers/net/LiveTracker.h"

namespace cavern {

std::string LiveTracker::describe() const {
  const TrackerDriverStats s = mDriver->stats();
  std::string d = mLive->describe() + "; " + mDriver->describe() + ": " + std::to_string(s.packetsReceived) +
                  " packets, " + std::to_string(s.packetsRejected) + " rejected, " + std::to_string(s.measurements) +
                  " measurements";
  if (!s.problem.empty()) d += " (" + s.problem + ")";
  return d;
}

}  // namespace cavern
