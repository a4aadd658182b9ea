// A recorded head track: head poses in the room frame, read from cavern's CSV track format.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cavern/math/Pose.h"
#include "cavern/math/UpAxis.h"

namespace cavern {

// File format (text, UTF-8, '\n' or "\r\n" line ends):
//   # comment lines start with '#'; one of them must be "# up: <axis>" (y, +y, z, +z, ...)
//   t,px,py,pz,qw,qx,qy,qz            <- column header line
//   0.000,0.0,0.0,0.0,1,0,0,0         <- seconds, metres, head pose in the room frame (w x y z)
// The "# up:" line must come before the column header; blank lines and further '#' lines are
// skipped anywhere. The head pose is roomFromHead: the head frame (x right ear, y up, z backwards,
// origin between the eyes) in the room frame (right-handed, metres, up axis as declared).
// Times must increase strictly. Rows with non-finite values or a zero quaternion are rejected
// (counted, reported with their line) and skipped; quaternions are normalized and their signs
// made continuous (each sample on the same hemisphere as the one before, the same rotations).
// A row that repeats the previous accepted row exactly (same time, same pose) is rejected the
// same way instead of failing the strict-time rule: real recordings repeat their first samples.
// Anything else wrong (missing up line or column header, wrong field count, a field that is not a
// number, a time not after the previous one, no valid sample at all) throws InputError.
struct TrackSample {
  double time = 0.0;  // seconds, on the track's own clock (as written in the file)
  Pose pose;          // roomFromHead
};

// Where a time falls in a track: between samples[index] and samples[index + 1], `fraction` of the
// way (in [0, 1)); fraction 0 means exactly samples[index] (also used when clamped at either end).
struct TrackLocation {
  std::size_t index = 0;
  double fraction = 0.0;
};

struct HeadTrack {
  std::string file;
  UpAxis up = UpAxis::PosY;
  std::string description;  // the header comments without their '#', one per line ("up:" line excluded)
  std::vector<TrackSample> samples;  // strictly increasing times, unit quaternions
  uint64_t rejectedRows = 0;
  std::vector<std::string> warnings;  // one per rejected row (file:line: why), at most MAX_WARNINGS + 1

  static constexpr std::size_t MAX_WARNINGS = 1000;  // later rejected rows are only counted

  double startTime() const noexcept { return samples.empty() ? 0.0 : samples.front().time; }
  double duration() const noexcept { return samples.empty() ? 0.0 : samples.back().time - samples.front().time; }

  // Locates track time t (seconds, the track's clock) by binary search, O(log n); clamped at the
  // ends; a NaN t gives the first sample.
  TrackLocation locate(double t) const noexcept;
  // The same, starting from `hint` (a previous result's index): O(1) when t has moved forward by
  // at most a sample or two since then (sequential replay), binary search otherwise.
  TrackLocation locate(double t, std::size_t hint) const noexcept;
  // The pose at a location: linear position, shortest-path slerp orientation. Identity if empty.
  Pose poseAt(TrackLocation where) const noexcept;
  // The pose at track time t: linear position, shortest-path slerp orientation; clamped at the ends.
  Pose poseAt(double t) const noexcept { return poseAt(locate(t)); }
  // The same track expressed with another up axis (rotating every pose by
  // R = rotationBetweenUpAxes(up, roomUp): position' = R position, orientation' = R orientation).
  HeadTrack withUp(UpAxis roomUp) const;
};

// Throws InputError (file:line, what is wrong, what would be right) when the file cannot be used.
HeadTrack loadHeadTrack(const std::filesystem::path& file);
HeadTrack parseHeadTrack(const std::string& text, const std::string& name);

// Writes a track in the format above: the description as '#' lines, "# up:", the column header,
// then one row per sample with the given number of decimals (locale-independent).
std::string formatHeadTrack(const HeadTrack& track, int timeDecimals = 6, int positionDecimals = 6,
                            int quaternionDecimals = 9);

}  // namespace cavern
