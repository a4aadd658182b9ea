// A MeasurementSink for tests: keeps every measurement and every rejection reason.
#pragma once

#include <string>
#include <vector>

#include "cavern/trackers/Measurement.h"

namespace cavern::hid::test {

struct RecordingSink final : MeasurementSink {
  std::vector<TrackerMeasurement> got;
  std::vector<std::string> rejected;
  void push(const TrackerMeasurement& m) override { got.push_back(m); }
  void reject(const char* why) override { rejected.emplace_back(why); }
};

}  // namespace cavern::hid::test
