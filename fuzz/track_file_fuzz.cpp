// Fuzz target for head-track files (format recognition, cavern CSV, MMSys'18): a track or an InputError, never a NaN pose.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/TrackFormat.h"

namespace {

bool finite(const cavern::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) &&
         std::isfinite(p.orientation.z);
}

bool unit(const cavern::Quatd& q) { return std::fabs(glm::length(q) - 1.0) < 1e-9; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cavern::TrackLoadOptions options;
  options.neckLever = cavern::Vec3d(0.0, 0.1, -0.08);
  cavern::LoadedTrack loaded;
  try {
    loaded = cavern::parseAnyTrack(text, "fuzz.track", options);
  } catch (const cavern::InputError&) {
    return 0;  // the documented way to reject a file
  }
  const auto& samples = loaded.track.samples;
  if (samples.empty() || samples.size() != loaded.report.samplesKept) std::abort();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(samples[i].time) || !finite(samples[i].pose) || !unit(samples[i].pose.orientation)) std::abort();
    if (i > 0 && !(samples[i].time > samples[i - 1].time)) std::abort();
    if (i > 0 && glm::dot(samples[i].pose.orientation, samples[i - 1].pose.orientation) < 0.0) std::abort();
  }
  // Interpolated poses are finite, and so is what the live source's filter and prediction make of
  // the samples (times however large or close).
  const double t0 = samples.front().time, t1 = samples.back().time;
  for (double f : {0.0, 0.37, 0.5, 1.0})
    if (!finite(loaded.track.poseAt(t0 + f * (t1 - t0)))) std::abort();
  cavern::LiveSourceOptions lo;
  lo.clock = cavern::MeasurementClock::Host;
  lo.prediction.model = cavern::PredictionModel::ConstantAcceleration;
  cavern::LiveSource live(lo);
  const std::size_t n = samples.size() < 2000 ? samples.size() : 2000;
  for (std::size_t i = 0; i < n; ++i) {
    cavern::TrackerMeasurement m;
    m.hostTime = m.arrivalTime = samples[i].time;
    m.hasPosition = m.hasOrientation = true;
    m.trackerFromSensor = samples[i].pose;
    live.push(m);
    const cavern::LivePoseSample s = live.sampleLive(samples[i].time + 0.02);
    if (!s.sample.valid || !finite(s.sample.pose) || !unit(s.sample.pose.orientation)) std::abort();
  }
  (void)loaded.report.summary();
  return 0;
}
