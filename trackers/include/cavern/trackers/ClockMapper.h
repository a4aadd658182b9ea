// Maps a device's clock to the host monotonic clock: a tracked offset and drift, robust to delay jitter and counter wrap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

namespace cavern {

struct ClockMapperOptions {
  // The device clock's wrap period in seconds (0: it never wraps). A 32-bit microsecond counter
  // (the Rift's) wraps every 2^32 us = 4294.967296 s; DTrack's `ts` (seconds since midnight)
  // every 86400 s. Device times are unwrapped before fitting (a backward step of more than half
  // the period is a wrap).
  double wrapPeriod = 0.0;
  // Arrival-minus-device delays are reduced to their minimum per bucket (the least-delayed
  // report is nearest the true offset); a line is fitted through the bucket minima of the window
  // (offset + drift * device time). Drift is fitted only once the window spans minDriftSpan.
  double bucketSeconds = 1.0;
  std::size_t windowBuckets = 32;     // 32 s of history by default
  double minDriftSpan = 4.0;          // seconds of device time before the drift is trusted
  double maxDrift = 1e-3;             // |drift| clamp (1000 ppm); real crystals drift < 100 ppm
  // Seconds: once settled, a report delayed this much less than the fit says restarts the mapping
  // at once (the device clock jumped); 8 in a row delayed this much more restart it too (single
  // late reports are left out of the fit). Before that, the minimum filter absorbs both.
  double resyncJump = 0.5;
};

// One device clock. observe() for each report (device time, host arrival time, the device's own
// measured latency if it reports one); toHost() maps a device time to host seconds.
class ClockMapper {
public:
  explicit ClockMapper(ClockMapperOptions o = {}) : mOptions(o) {}
  // deviceLatency: seconds from the measurement to the report leaving the device (DTrack ts2,
  // NaN if unknown); it is subtracted so the mapping lands on the measurement's time.
  void observe(double deviceTime, double hostArrival, double deviceLatency) noexcept;
  // Host seconds of a device time (unwrapped against the latest observation). NaN before the
  // first observation.
  double toHost(double deviceTime) const noexcept;
  bool synced() const noexcept { return mHaveFit; }
  double offset() const noexcept { return mOffset; }  // host - device at device time `reference()`
  double drift() const noexcept { return mDrift; }    // d(host - device) / d(device), dimensionless
  double reference() const noexcept { return mReference; }
  // Arrival minus mapped measurement time of the latest report (transport + reported latency): s.
  double lastDelay() const noexcept { return mLastDelay; }
  uint64_t resyncs() const noexcept { return mResyncs; }  // mappings restarted after a clock jump
  uint64_t wraps() const noexcept { return mWraps; }
  void reset() noexcept;

private:
  double unwrap(double deviceTime) const noexcept;
  bool settled() const noexcept;  // enough history for the drift fit and for jump detection
  void fit() noexcept;

  struct Bucket {
    double device = 0.0;   // device time of the minimum
    double delay = 0.0;    // min(arrival - device) in the bucket
    int64_t index = 0;
  };
  ClockMapperOptions mOptions;
  std::deque<Bucket> mBuckets;
  bool mHaveFit = false;
  bool mHaveLast = false;
  double mLastRaw = 0.0;      // last raw device time (for wrap detection)
  double mWrapOffset = 0.0;   // added to raw device times
  double mOffset = 0.0, mDrift = 0.0, mReference = 0.0;
  double mLastDelay = 0.0;
  uint64_t mResyncs = 0, mWraps = 0;
  int mOutliers = 0;          // consecutive reports far above the fitted delay
};

}  // namespace cavern
