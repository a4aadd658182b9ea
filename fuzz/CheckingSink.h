// The measurement sink of the network tracker fuzz targets: every pose pushed must be finite with a unit quaternion, every rejection must say why; abort() otherwise.
#pragma once

#include <cmath>
#include <cstdlib>

#include "cavern/trackers/Measurement.h"

namespace fuzzcheck {

struct CheckingSink : cavern::MeasurementSink {
  int pushed = 0, rejected = 0;
  void push(const cavern::TrackerMeasurement& m) override {
    const auto& p = m.trackerFromSensor;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z)) std::abort();
    const auto& q = p.orientation;
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) std::abort();
    if (!(std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) <= 1e-9)) std::abort();
    check(m);
    ++pushed;
  }
  void reject(const char* why) override {
    if (!why || !*why) std::abort();
    ++rejected;
  }
  // A target's own invariants of a pushed measurement (abort() when one breaks).
  virtual void check(const cavern::TrackerMeasurement&) {}
};

}  // namespace fuzzcheck
