// A PoseSource that replays a recorded head track deterministically, sampled at any time.
#pragma once

#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/PoseSource.h"

namespace cavern {

class ReplaySource final : public PoseSource {
public:
  explicit ReplaySource(HeadTrack track) : mTrack(std::move(track)) {}
  // t is seconds from the start of the track (the first sample's time is t = 0).
  PoseSample sample(double t) override;
  PoseSourceStats stats() const override;
  std::string describe() const override;
  const HeadTrack& track() const noexcept { return mTrack; }

private:
  HeadTrack mTrack;
};

}  // namespace cavern
