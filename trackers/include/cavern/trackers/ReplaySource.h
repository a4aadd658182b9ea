// A PoseSource that replays a recorded head track deterministically, sampled at any time.
#pragma once

#include <cstddef>
#include <utility>

#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/PoseSource.h"

namespace cavern {

class ReplaySource final : public PoseSource {
public:
  explicit ReplaySource(HeadTrack track) : mTrack(std::move(track)) {}
  // t is seconds from the start of the track (the first sample's time is t = 0). The pose is the
  // track's interpolated pose (clamped at the ends); valid unless the track has no samples or t is
  // NaN; age as PoseSample says. Sequential calls with increasing t cost O(1) each.
  PoseSample sample(double t) override;
  PoseSourceStats stats() const override;
  std::string describe() const override;
  const HeadTrack& track() const noexcept { return mTrack; }

private:
  HeadTrack mTrack;
  std::size_t mCursor = 0;  // index of the last located segment (hint for sequential access)
};

}  // namespace cavern
