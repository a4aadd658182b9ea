// The live pose source: measurements queued from the driver thread, turned into predicted head poses on sample().
#include "cavern/trackers/LiveSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Pose& p) {
  return finite(p.position) && std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) &&
         std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z);
}

const char* modelName(PredictionModel m) {
  switch (m) {
    case PredictionModel::None: return "none";
    case PredictionModel::ConstantVelocity: return "constant velocity";
    case PredictionModel::ConstantAcceleration: return "constant acceleration";
  }
  return "?";
}

}  // namespace

LiveSource::LiveSource(LiveSourceOptions options)
    : mOptions(std::move(options)),
      mClock(mOptions.clockMapping),
      mPositionFilter(mOptions.filter.position),
      mOrientationFilter(mOptions.filter.orientation),
      mPredictor(mOptions.prediction) {}

double LiveSource::currentTime() const { return mOptions.now ? mOptions.now() : hostSeconds(); }

void LiveSource::push(const TrackerMeasurement& m) {
  std::lock_guard lock(mQueueMutex);
  if (mPending.size() >= mOptions.maxPending) {
    mPending.erase(mPending.begin());  // rare (nobody samples): drop the oldest
    ++mQueueDropped;
  }
  mPending.push_back(m);
}

void LiveSource::reject(const char* why) {
  std::lock_guard lock(mQueueMutex);
  ++mQueueRejected;
  mQueueLastReject = why ? why : "";
}

void LiveSource::drainPending() {  // called with mStateMutex held
  std::vector<TrackerMeasurement> batch;
  {
    std::lock_guard lock(mQueueMutex);
    batch.swap(mPending);
    mPending.reserve(batch.capacity());
  }
  for (const TrackerMeasurement& m : batch) accept(m);
}

void LiveSource::rejectHere(const char* why) {
  ++mStats.samplesRejected;
  mStats.lastReject = why;
}

void LiveSource::reanchor() {
  mPositionFilter.reset();
  mOrientationFilter.reset();
  mPredictor.reset();
  ++mStats.reanchors;
}

void LiveSource::accept(const TrackerMeasurement& m) {
  if (m.body != mOptions.body) {
    ++mStats.otherBodies;
    return;
  }
  if (!m.hasPosition && !m.hasOrientation) return rejectHere("neither position nor orientation");
  Pose trackerFromSensor;
  if (m.hasPosition) {
    if (!finite(m.trackerFromSensor.position)) return rejectHere("non-finite position");
    trackerFromSensor.position = m.trackerFromSensor.position;
  }
  if (m.hasOrientation) {
    const auto q = normalizedRotation(m.trackerFromSensor.orientation);
    if (!q) return rejectHere("non-finite or zero quaternion");
    trackerFromSensor.orientation = *q;
  }
  const bool gyro = m.hasAngularVelocity && finite(m.angularVelocity);

  // The time the measurement refers to, on the host clock.
  double t = m.hostTime;
  const bool device = std::isfinite(m.deviceTime);
  if (mOptions.clock == MeasurementClock::Device && !device) return rejectHere("no device time");
  bool mapped = false;
  if (mOptions.clock != MeasurementClock::Host && device) {
    if (mHave && m.deviceTime == mLastDeviceTime) return rejectHere("repeats the previous device time");
    const double arrival = m.arrivalTime != 0.0 ? m.arrivalTime : currentTime();
    mClock.observe(m.deviceTime, arrival, m.latency);
    t = mClock.toHost(m.deviceTime);
    mStats.clockOffset = mClock.offset();
    mStats.clockDrift = mClock.drift();
    mapped = true;
  }
  if (!std::isfinite(t)) return rejectHere("non-finite time");
  // The mapping moves when a report with a smaller delay lowers the fitted offset: a new device
  // time can then map a little before the previous one. Within MAPPING_SLACK that is the mapping,
  // not the device, going back: keep the order.
  constexpr double MAPPING_SLACK = 0.005;
  if (mHave && mapped && !(t > mLastTime) && t > mLastTime - MAPPING_SLACK) t = mLastTime + 1e-6;
  if (mHave && !(t > mLastTime)) return rejectHere("not after the previous measurement");
  if (m.arrivalTime != 0.0 && std::isfinite(m.arrivalTime)) {
    const double lat = m.arrivalTime - t;
    mStats.latency = mStats.samplesRead == 0 ? lat : mStats.latency + 0.05 * (lat - mStats.latency);
  }

  const TrackerCalibration& cal = mOptions.calibration;
  if (!m.hasOrientation && mHave) trackerFromSensor.orientation = mLastSensorOrientation;
  Pose head = cal.roomFromHead(trackerFromSensor);
  if (!m.hasPosition) head.position = mOptions.roomHeadPositionIfAbsent;
  if (!finite(head)) return rejectHere("calibrated pose not finite");
  if (m.hasOrientation) mLastSensorOrientation = trackerFromSensor.orientation;

  if (mHave) {
    const double gap = t - mLastTime;
    mStats.longestGap = std::max(mStats.longestGap, gap);
    const bool jumped = glm::length(head.position - mLastRaw.position) > mOptions.jumpDistance;
    if (gap > mOptions.staleAge && !mWasStale) ++mStats.staleGaps;
    if (m.discontinuity != mLastDiscontinuity || gap > mOptions.staleAge || jumped) reanchor();
  }
  mWasStale = false;
  mLastDiscontinuity = m.discontinuity;
  mLastRaw = head;

  Pose filtered = head;
  if (mOptions.filter.enabled) {
    filtered.position = mPositionFilter.filter(head.position, t);
    filtered.orientation = mOrientationFilter.filter(head.orientation, t);
    if (!finite(filtered)) {  // overflowing rates (absurd inputs): start again from this sample
      reanchor();
      filtered.position = mPositionFilter.filter(head.position, t);
      filtered.orientation = mOrientationFilter.filter(head.orientation, t);
    }
  }
  Vec3d headRate(0.0);
  if (gyro) headRate = cal.headAngularVelocity(m.angularVelocity);
  mPredictor.update(filtered, t, gyro ? &headRate : nullptr);
  mLastFiltered = filtered;
  mLastTime = t;
  if (mapped) mLastDeviceTime = m.deviceTime;
  mHave = true;
  ++mStats.samplesRead;
}

LivePoseSample LiveSource::sampleLive(double hostTime) {
  std::lock_guard lock(mStateMutex);
  drainPending();
  LivePoseSample out;
  out.sample.time = hostTime;
  if (!mHave || !std::isfinite(hostTime)) {
    out.sample.pose.position = mOptions.roomHeadPositionIfAbsent;
    return out;
  }
  const double gap = hostTime - mLastTime;
  out.gap = std::max(gap, 0.0);
  out.sample.age = out.gap;
  out.sample.valid = true;
  mStats.currentGap = out.gap;
  mStats.longestGap = std::max(mStats.longestGap, out.gap);
  if (gap > mOptions.staleAge) {
    out.stale = true;
    out.sample.pose = mLastFiltered;  // hold the last good pose, no extrapolation into the gap
    if (!mWasStale) ++mStats.staleGaps;
    mWasStale = true;
    return out;
  }
  out.horizon = std::clamp(out.gap + mOptions.prediction.extraHorizon, 0.0, mOptions.prediction.maxHorizon);
  double positionHorizon = out.horizon, orientationHorizon = out.horizon;
  if (mOptions.filter.enabled && mOptions.prediction.compensateFilterLag) {
    positionHorizon += std::min(mPositionFilter.lag(), mOptions.prediction.maxLagCompensation);
    orientationHorizon += std::min(mOrientationFilter.lag(), mOptions.prediction.maxLagCompensation);
  }
  out.sample.pose = mPredictor.predict(mLastFiltered, positionHorizon, orientationHorizon);
  if (!finite(out.sample.pose)) {  // an overflowing rate estimate: no prediction this time
    out.sample.pose = mLastFiltered;
    out.horizon = 0.0;
  }
  return out;
}

LiveSourceStats LiveSource::liveStats() const {
  LiveSourceStats s;
  {
    std::lock_guard lock(mStateMutex);
    s = mStats;
  }
  std::lock_guard lock(mQueueMutex);
  s.samplesRejected += mQueueRejected;
  s.dropped += mQueueDropped;
  if (mQueueRejected && s.lastReject[0] == '\0') s.lastReject = mQueueLastReject;
  return s;
}

PoseSourceStats LiveSource::stats() const {
  const LiveSourceStats s = liveStats();
  return PoseSourceStats{s.samplesRead, s.samplesRejected};
}

std::string LiveSource::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s, body %u, %s, prediction %s (+%.1f ms), stale after %.0f ms",
                mOptions.name.c_str(), unsigned(mOptions.body),
                mOptions.filter.enabled ? "One Euro filter" : "unfiltered", modelName(mOptions.prediction.model),
                mOptions.prediction.extraHorizon * 1e3, mOptions.staleAge * 1e3);
  return buf;
}

}  // namespace cavern
