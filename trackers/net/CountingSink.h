// Private helper: a MeasurementSink that counts what passes to the real sink (driver statistics).
#pragma once

#include <atomic>
#include <cstdint>

#include "cavern/trackers/Measurement.h"

namespace cavern::net {

class CountingSink final : public MeasurementSink {
public:
  explicit CountingSink(MeasurementSink& inner) : mInner(inner) {}
  void push(const TrackerMeasurement& m) override {
    measurements.fetch_add(1, std::memory_order_relaxed);
    mInner.push(m);
  }
  void reject(const char* why) override {
    rejected.fetch_add(1, std::memory_order_relaxed);
    mInner.reject(why);
  }
  std::atomic<uint64_t> measurements{0};
  std::atomic<uint64_t> rejected{0};

private:
  MeasurementSink& mInner;
};

}  // namespace cavern::net
