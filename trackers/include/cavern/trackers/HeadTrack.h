// A recorded head track: head poses in the room frame, read from cavern's CSV track format.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cavern/math/Pose.h"
#include "cavern/math/UpAxis.h"

namespace cavern {

// File format (text, UTF-8):
//   # comment lines start with '#'; one of them must be "# up: <axis>" (y, +y, z, +z, ...)
//   t,px,py,pz,qw,qx,qy,qz            <- column header line
//   0.000,0.0,0.0,0.0,1,0,0,0         <- seconds, metres, head pose in the room frame (w x y z)
// Times must increase strictly. Rows with non-finite values or a zero quaternion are rejected
// (counted, reported with their line) and skipped; quaternions are normalized.
struct TrackSample {
  double time = 0.0;  // seconds
  Pose pose;          // roomFromHead
};

struct HeadTrack {
  std::string file;
  UpAxis up = UpAxis::PosY;
  std::string description;  // the header comments
  std::vector<TrackSample> samples;
  uint64_t rejectedRows = 0;
  std::vector<std::string> warnings;  // one per rejected row (file:line: why)

  double duration() const noexcept { return samples.empty() ? 0.0 : samples.back().time - samples.front().time; }
  // The pose at time t: linear position, shortest-path slerp orientation; clamped at the ends.
  Pose poseAt(double t) const noexcept;
  // The same track expressed with another up axis (rotating every pose).
  HeadTrack withUp(UpAxis roomUp) const;
};

// Throws InputError (file:line, what is wrong, what would be right) when the file cannot be used.
HeadTrack loadHeadTrack(const std::filesystem::path& file);
HeadTrack parseHeadTrack(const std::string& text, const std::string& name);

}  // namespace cavern
