// Test helper: a MeasurementSink that keeps every measurement and rejection (thread-safe) and can wait for them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "cavern/trackers/Measurement.h"

namespace cavern::test {

class CollectingSink final : public MeasurementSink {
public:
  void push(const TrackerMeasurement& m) override {
    std::lock_guard<std::mutex> lock(mMutex);
    mMeasurements.push_back(m);
    mChanged.notify_all();
  }
  void reject(const char* why) override {
    std::lock_guard<std::mutex> lock(mMutex);
    mRejects.emplace_back(why);
    mChanged.notify_all();
  }
  std::vector<TrackerMeasurement> measurements() const {
    std::lock_guard<std::mutex> lock(mMutex);
    return mMeasurements;
  }
  std::vector<std::string> rejects() const {
    std::lock_guard<std::mutex> lock(mMutex);
    return mRejects;
  }
  // Waits (at most 5 s: a safety net, not a timing assertion) until `total` events arrived.
  bool waitFor(std::size_t total) {
    std::unique_lock<std::mutex> lock(mMutex);
    return mChanged.wait_for(lock, std::chrono::seconds(5),
                             [&] { return mMeasurements.size() + mRejects.size() >= total; });
  }

private:
  mutable std::mutex mMutex;
  std::condition_variable mChanged;
  std::vector<TrackerMeasurement> mMeasurements;
  std::vector<std::string> mRejects;
};

}  // namespace cavern::test
