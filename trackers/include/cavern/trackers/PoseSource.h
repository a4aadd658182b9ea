// The pose-source interface: anything that yields a timestamped head pose (replay, devices, network).
#pragma once

#include <cstdint>
#include <string>

#include "cavern/math/Pose.h"

namespace cavern {

struct PoseSample {
  double time = 0.0;  // seconds on the source's clock at which the pose is wanted
  Pose pose;          // the source's pose (head pose in the room frame for head tracks)
  bool valid = false; // false: no good pose yet (nothing received, or all samples rejected)
  // Seconds between `time` and the measurement the pose is built from (>= 0). Live sources: the
  // newest measurement. Replay: the nearest of the recorded samples interpolated (0 exactly on a
  // sample, time - last sample beyond the end).
  double age = 0.0;
};

struct PoseSourceStats {
  uint64_t samplesRead = 0;      // measurements accepted
  uint64_t samplesRejected = 0;  // measurements dropped (NaN/Inf, zero quaternion, bad packet)
};

// Cold-boundary interface (one virtual call per frame, never in a hot loop).
class PoseSource {
public:
  virtual ~PoseSource() = default;
  virtual PoseSample sample(double time) = 0;
  virtual PoseSourceStats stats() const = 0;
  virtual std::string describe() const = 0;
};

}  // namespace cavern
