// Deterministic replay of a recorded head track as a PoseSource.
#include "cavern/trackers/ReplaySource.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace cavern {

namespace {

std::string shortNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : std::string("?");
}

}  // namespace

PoseSample ReplaySource::sample(double t) {
  PoseSample out;
  out.time = t;
  const auto& samples = mTrack.samples;
  if (samples.empty()) return out;  // valid = false, identity pose
  if (std::isnan(t)) {
    out.pose = samples.front().pose;
    return out;  // no time, no valid pose; never NaN
  }
  const double trackTime = mTrack.startTime() + t;
  const TrackLocation where = mTrack.locate(trackTime, mCursor);
  mCursor = where.index;
  out.pose = mTrack.poseAt(where);
  out.valid = true;
  const double t0 = samples[where.index].time;
  if (where.fraction > 0.0 && where.index + 1 < samples.size()) {
    const double t1 = samples[where.index + 1].time;
    out.age = std::min(trackTime - t0, t1 - trackTime);
  } else {
    out.age = std::abs(trackTime - t0);  // on a sample, or clamped before the start / after the end
  }
  if (!(out.age >= 0.0)) out.age = 0.0;  // rounding guard; never negative or NaN
  return out;
}

PoseSourceStats ReplaySource::stats() const {
  PoseSourceStats s;
  s.samplesRead = mTrack.samples.size();
  s.samplesRejected = mTrack.rejectedRows;
  return s;
}

std::string ReplaySource::describe() const {
  return "replay of " + (mTrack.file.empty() ? std::string("an unnamed track") : mTrack.file) + " (" +
         std::to_string(mTrack.samples.size()) + " samples over " + shortNumber(mTrack.duration()) +
         " s, up " + upAxisName(mTrack.up) + ", " + std::to_string(mTrack.rejectedRows) + " rows rejected)";
}

}  // namespace cavern
