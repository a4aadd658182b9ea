// A PoseSource fed by a live tracker driver: clock mapping, calibration, One Euro filtering, prediction, staleness.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "cavern/trackers/ClockMapper.h"
#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/PoseSource.h"
#include "cavern/trackers/calibration/TrackerCalibration.h"
#include "cavern/trackers/filter/OneEuroFilter.h"
#include "cavern/trackers/filter/PosePredictor.h"

namespace cavern {

// Where a measurement's time comes from.
enum class MeasurementClock {
  Auto,    // the device clock through the ClockMapper when deviceTime is finite, else hostTime
  Host,    // the driver's hostTime as given
  Device,  // always the mapped device clock (measurements without deviceTime are rejected)
};

struct LiveSourceOptions {
  std::string name = "live";          // for describe() ("dtrack udp:5000 body 0", ...)
  uint32_t body = 0;                  // the body / sensor id to follow; others are counted and ignored
  TrackerCalibration calibration;
  // Orientation-only sources (hasPosition false): the head's room position (metres).
  Vec3d roomHeadPositionIfAbsent{0.0, 1.7, 0.0};
  PoseFilterOptions filter;           // tuned defaults (docs/bench/prediction/README.md has their error)
  PredictionOptions prediction;
  double staleAge = 0.1;              // seconds: a newest measurement older than this is stale
  double jumpDistance = 0.5;          // metres: a position step this large re-anchors the filter
  MeasurementClock clock = MeasurementClock::Auto;
  ClockMapperOptions clockMapping;
  std::function<double()> now;        // host clock (seconds); empty: hostSeconds(). Tests inject one.
  std::size_t maxPending = 4096;      // measurements queued between two samples; older ones are dropped
};

struct LiveSourceStats {
  uint64_t samplesRead = 0;       // measurements of the followed body accepted
  uint64_t samplesRejected = 0;   // reject() calls and unusable measurements (NaN, out of order, ...)
  uint64_t otherBodies = 0;       // measurements of bodies not followed (not rejected)
  uint64_t dropped = 0;           // pending queue overflow
  uint64_t staleGaps = 0;         // times the source went stale (newest measurement older than staleAge)
  double longestGap = 0.0;        // seconds, longest interval between two accepted measurements or until now
  double currentGap = 0.0;        // seconds since the newest accepted measurement, at the last sample()
  uint64_t reanchors = 0;         // filter restarts (discontinuity counter, jump, gap)
  double clockOffset = 0.0;       // host - device (s), when a device clock is mapped
  double clockDrift = 0.0;        // dimensionless
  double latency = 0.0;           // s: arrival - measurement time, smoothed (transport + device)
  const char* lastReject = "";    // the last rejection's reason
};

struct LivePoseSample {
  PoseSample sample;      // time = the host time asked for; valid once a pose was received
  bool stale = false;     // newest measurement older than staleAge: the last good pose held, unpredicted
  double horizon = 0.0;   // seconds predicted forward from the newest measurement (0 when stale)
  double gap = 0.0;       // seconds since the newest measurement (= sample.age)
};

// Per measurement (on the render thread, at the next sample()): the followed body only; finite
// pose and unit quaternion or rejected; its host time from the device clock (ClockMapper: the
// device's own latency taken out, so the time is the measurement's, not the report's) or the
// driver's hostTime; later than the previous one or rejected (a device mapping that moved back
// by at most 5 ms keeps the order); calibrated to roomFromHead; a changed discontinuity counter,
// a gap over staleAge or a jump over jumpDistance restarts filter and predictor; One Euro; the
// predictor's velocity estimates updated. Per sample(hostTime): the horizon is hostTime minus the
// newest measurement's time (so transport and device latency are predicted over) plus
// extraHorizon, and, with a filter, its lag up to maxLagCompensation; stale beyond staleAge.
class LiveSource final : public PoseSource, public MeasurementSink {
public:
  explicit LiveSource(LiveSourceOptions options = {});

  // Driver thread: queued under a mutex, processed at the next sample() (cheap, never blocks long).
  void push(const TrackerMeasurement& m) override;
  void reject(const char* why) override;

  // Render thread: the head pose (roomFromHead) at host time `hostTime`, predicted to it from the
  // newest measurement (plus prediction.extraHorizon); age = hostTime - newest measurement time.
  PoseSample sample(double hostTime) override { return sampleLive(hostTime).sample; }
  LivePoseSample sampleLive(double hostTime);
  LivePoseSample sampleNow() { return sampleLive(currentTime()); }
  PoseSourceStats stats() const override;
  LiveSourceStats liveStats() const;
  std::string describe() const override;
  const LiveSourceOptions& options() const noexcept { return mOptions; }

private:
  double currentTime() const;
  void drainPending();                       // render thread, takes mQueueMutex briefly
  void accept(const TrackerMeasurement& m);  // one measurement through clock, calibration, filter
  void rejectHere(const char* why);
  void reanchor();

  LiveSourceOptions mOptions;
  mutable std::mutex mQueueMutex;            // guards the four below
  std::vector<TrackerMeasurement> mPending;
  uint64_t mQueueRejected = 0;
  const char* mQueueLastReject = "";
  uint64_t mQueueDropped = 0;

  mutable std::mutex mStateMutex;            // guards everything below (sample() vs stats())
  ClockMapper mClock;
  OneEuroVec3 mPositionFilter;
  OneEuroQuat mOrientationFilter;
  PosePredictor mPredictor;
  bool mHave = false;
  bool mWasStale = false;
  double mLastTime = 0.0;                    // host time of the newest accepted measurement
  double mLastDeviceTime = TrackerMeasurement::NONE;  // its device time, when mapped
  uint32_t mLastDiscontinuity = 0;
  Pose mLastRaw;                             // calibrated, unfiltered
  Quatd mLastSensorOrientation{1.0, 0.0, 0.0, 0.0};  // for position-only measurements
  Pose mLastFiltered;
  LiveSourceStats mStats;
};

}  // namespace cavern
