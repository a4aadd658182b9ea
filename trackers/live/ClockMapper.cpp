// Device-to-host clock mapping: unwrapped device times, per-bucket minimum delays, a line fitted through them.
#include "cavern/trackers/ClockMapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cavern {

void ClockMapper::reset() noexcept {
  mBuckets.clear();
  mHaveFit = false;
  mOffset = mDrift = mReference = 0.0;
  mOutliers = 0;
}

double ClockMapper::unwrap(double raw) const noexcept {
  if (!(mOptions.wrapPeriod > 0.0) || !mHaveLast) return raw + mWrapOffset;
  const double half = 0.5 * mOptions.wrapPeriod;
  if (raw < mLastRaw - half) return raw + mWrapOffset + mOptions.wrapPeriod;  // after a wrap
  if (raw > mLastRaw + half) return raw + mWrapOffset - mOptions.wrapPeriod;  // late, from before it
  return raw + mWrapOffset;
}

void ClockMapper::observe(double deviceRaw, double hostArrival, double deviceLatency) noexcept {
  if (!std::isfinite(deviceRaw) || !std::isfinite(hostArrival)) return;
  const double device = unwrap(deviceRaw);
  if (mOptions.wrapPeriod > 0.0 && mHaveLast) {
    const double half = 0.5 * mOptions.wrapPeriod;
    if (deviceRaw < mLastRaw - half) {
      mWrapOffset += mOptions.wrapPeriod;
      ++mWraps;
      mLastRaw = deviceRaw;
    } else if (deviceRaw >= mLastRaw - half && deviceRaw <= mLastRaw + half) {
      mLastRaw = std::max(mLastRaw, deviceRaw);
    }
  } else if (!mHaveLast || deviceRaw > mLastRaw) {
    mLastRaw = deviceRaw;
  }
  mHaveLast = true;
  const double latency = std::isfinite(deviceLatency) && deviceLatency >= 0.0 ? deviceLatency : 0.0;
  const double delay = hostArrival - device - latency;  // offset + transport delay (>= offset)

  if (mHaveFit && settled()) {
    const double predicted = mOffset + mDrift * (device - mReference);
    // A delay far below the fitted offset cannot be transport jitter: the device clock jumped.
    // Far above it repeatedly: the clock jumped the other way (or the link stalls for good).
    if (delay < predicted - mOptions.resyncJump) {
      reset();
      ++mResyncs;
    } else if (delay > predicted + mOptions.resyncJump) {
      if (++mOutliers >= 8) {
        reset();
        ++mResyncs;
      } else {
        mLastDelay = hostArrival - toHost(device);
        return;  // a stalled report: not used for the fit
      }
    } else {
      mOutliers = 0;
    }
  }

  const int64_t index = int64_t(std::floor(device / mOptions.bucketSeconds));
  if (!mBuckets.empty() && mBuckets.back().index == index) {
    if (delay < mBuckets.back().delay) mBuckets.back() = Bucket{device, delay, index};
  } else if (mBuckets.empty() || index > mBuckets.back().index) {
    mBuckets.push_back(Bucket{device, delay, index});
    while (mBuckets.size() > std::max<std::size_t>(mOptions.windowBuckets, 2)) mBuckets.pop_front();
  } else {
    // An older bucket (out-of-order report): lower its minimum if it is still in the window.
    for (Bucket& b : mBuckets)
      if (b.index == index && delay < b.delay) b = Bucket{device, delay, index};
  }
  fit();
  mLastDelay = hostArrival - toHost(device);
}

bool ClockMapper::settled() const noexcept {
  return mBuckets.size() >= 4 && mBuckets.back().device - mBuckets.front().device >= mOptions.minDriftSpan;
}

void ClockMapper::fit() noexcept {
  const Bucket& last = mBuckets.back();
  mReference = last.device;
  if (!settled()) {
    double best = std::numeric_limits<double>::infinity();
    for (const Bucket& b : mBuckets) best = std::min(best, b.delay);
    mOffset = best;
    mDrift = 0.0;
    mHaveFit = true;
    return;
  }
  // Least squares delay = offset + drift (device - reference) through the minima of the complete
  // buckets (the newest is still filling: its minimum is not yet a minimum), in coordinates
  // centred on their means.
  const std::size_t used = mBuckets.size() - 1;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < used; ++i) {
    mx += mBuckets[i].device - mReference;
    my += mBuckets[i].delay;
  }
  const double n = double(used);
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < used; ++i) {
    const Bucket& b = mBuckets[i];
    const double x = b.device - mReference - mx;
    sxx += x * x;
    sxy += x * (b.delay - my);
  }
  double drift = sxx > 0.0 ? sxy / sxx : 0.0;
  drift = std::clamp(drift, -mOptions.maxDrift, mOptions.maxDrift);
  mDrift = drift;
  mOffset = my - drift * mx;  // the line at device = reference
  mHaveFit = true;
}

double ClockMapper::toHost(double deviceRaw) const noexcept {
  if (!mHaveFit) return std::numeric_limits<double>::quiet_NaN();
  const double device = unwrap(deviceRaw);
  return device + mOffset + mDrift * (device - mReference);
}

}  // namespace cavern
