// A network tracker opened from a spec: its driver feeding a LiveSource, one PoseSource owning both.
#pragma once

#include <memory>
#include <string>

#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/PoseSource.h"
#include "cavern/trackers/net/TrackerDriver.h"

namespace cavern {

// What openTracker returns for dtrack:, opentrack:, vrpn: (and natnet:): sample() is the live
// source's (host time); describe() adds the driver's counters. The driver is stopped (its thread
// joined) before the live source goes away. Reach the live statistics with
// dynamic_cast<LiveTracker*>(source.get())->live().liveStats().
class LiveTracker final : public PoseSource {
public:
  LiveTracker(std::unique_ptr<LiveSource> live, std::unique_ptr<TrackerDriver> driver)
      : mLive(std::move(live)), mDriver(std::move(driver)) {}
  ~LiveTracker() override { mDriver.reset(); }

  PoseSample sample(double hostTime) override { return mLive->sample(hostTime); }
  PoseSourceStats stats() const override { return mLive->stats(); }
  std::string describe() const override;
  LiveSource& live() noexcept { return *mLive; }
  const TrackerDriver& driver() const noexcept { return *mDriver; }

private:
  std::unique_ptr<LiveSource> mLive;
  std::unique_ptr<TrackerDriver> mDriver;
};

}  // namespace cavern
