// Prediction benchmark: real head traces through a simulated tracker and LiveSource, error against horizon.
//
//   prediction_bench [--data FILE_OR_DIR]... [--out DIR] [--noise-deg D] [--noise-mm M] [--name BASE]
//                    [--tune orientation|position|lag]   (writes OUT/BASE.csv and OUT/BASE.png)
//
// Each trace (an MMSys'18 head-orientation file; default: both users from ../shared/data, else
// the 60 s excerpt in trackers/data) is loaded with loadAnyTrack, its held repeats dropped, the
// head turned about a neck pivot (eyes 11 cm above and 9 cm in front of it). The simulated
// tracker measures the head at each of the trace's own (irregular) sample times, optionally adds
// Gaussian noise (orientation noise-deg per axis, position noise-mm per axis; default none: the
// traces as recorded; 0.05 deg and 0.2 mm is an optical tracker's jitter), and the pose is displayed `horizon` after the
// measurement: LiveSource predicts to t + horizon and the result is compared with the trace
// itself at t + horizon (slerp between its samples; points whose truth spans a gap over 50 ms
// are left out). Eye error: both eyes (IPD 64 mm), so orientation error moves them through the
// neck lever and half the IPD.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "LinePlot.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"
#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/TrackFormat.h"

namespace fs = std::filesystem;
using namespace cavern;

namespace {

const Vec3d NECK_PIVOT(0.0, 1.55, 0.0);     // room, metres
const Vec3d NECK_LEVER(0.0, 0.11, -0.09);   // head frame: eyes' centre above and in front of the pivot
const double HALF_IPD = 0.032;
const double MAX_TRUTH_SPAN = 0.05;

struct Trace {
  std::string name;
  HeadTrack track;
};

struct Config {
  std::string name;
  PredictionModel model = PredictionModel::ConstantVelocity;
  bool filter = true;
  PoseFilterOptions filterOptions;  // used when filter
  double velocityCutoff = PredictionOptions{}.angularVelocityCutoff;
  double linearVelocityCutoff = PredictionOptions{}.linearVelocityCutoff;
  double maxLagCompensation = PredictionOptions{}.maxLagCompensation;
  double accelerationCutoff = PredictionOptions{}.accelerationCutoff;
};

struct Errors {
  double orientMean = 0, orientRms = 0, orientP95 = 0, eyeMean = 0, eyeRms = 0, eyeP95 = 0;
  // Shimmer: rms change of the error from one sample to the next (deg, mm): what noise and noisy
  // velocities add frame to frame, which a steady lag does not.
  double orientJitter = 0, eyeJitter = 0;
  std::size_t n = 0;
};

double angleBetween(const Quatd& a, const Quatd& b) {
  const Quatd d = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(Vec3d(d.x, d.y, d.z)), std::fabs(d.w));
}

double p95(std::vector<double>& v) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, std::size_t(0.95 * double(v.size())));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

Errors run(const std::vector<Trace>& traces, const Config& c, double horizon, double noiseDeg, double noiseMm) {
  std::vector<double> orient, eye;
  double jitterO = 0, jitterE = 0;
  std::size_t jitterN = 0;
  for (const Trace& tr : traces) {
    LiveSourceOptions o;
    o.name = "bench";
    o.clock = MeasurementClock::Host;
    o.filter = c.filterOptions;
    o.filter.enabled = c.filter;
    o.prediction.model = c.model;
    o.prediction.angularVelocityCutoff = c.velocityCutoff;
    o.prediction.linearVelocityCutoff = c.linearVelocityCutoff;
    o.prediction.maxLagCompensation = c.maxLagCompensation;
    o.prediction.accelerationCutoff = c.accelerationCutoff;
    o.staleAge = 0.1;
    LiveSource live(o);
    std::mt19937_64 rng(12345);  // the same noise for every configuration
    std::normal_distribution<double> n01(0.0, 1.0);
    const auto& s = tr.track.samples;
    const double start = s.front().time + 1.0;  // let the filters settle
    std::size_t hint = 0;
    bool havePrev = false;
    Vec3d prevErrO(0.0), prevErrE(0.0);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double t = s[k].time;
      TrackerMeasurement m;
      m.hostTime = m.arrivalTime = t;
      m.hasPosition = m.hasOrientation = true;
      const Vec3d dRot = n01(rng) * noiseDeg * std::numbers::pi / 180.0 * Vec3d(1, 0, 0) +
                         n01(rng) * noiseDeg * std::numbers::pi / 180.0 * Vec3d(0, 1, 0) +
                         n01(rng) * noiseDeg * std::numbers::pi / 180.0 * Vec3d(0, 0, 1);
      const Vec3d dPos = 1e-3 * noiseMm * Vec3d(n01(rng), n01(rng), n01(rng));
      m.trackerFromSensor.orientation = glm::normalize(s[k].pose.orientation * quatFromRotationVector(dRot));
      m.trackerFromSensor.position = s[k].pose.position + dPos;
      live.push(m);
      const double at = t + horizon;
      havePrev = havePrev && k > 0 && t - s[k - 1].time <= MAX_TRUTH_SPAN;
      if (t < start || at > s.back().time) {
        havePrev = false;
        continue;
      }
      const TrackLocation where = tr.track.locate(at, hint);
      hint = where.index;
      if (where.index + 1 < s.size() && s[where.index + 1].time - s[where.index].time > MAX_TRUTH_SPAN) {
        havePrev = false;
        continue;
      }
      const Quatd truth = tr.track.poseAt(where).orientation;
      const PoseSample got = live.sample(at);
      if (!got.valid) {
        havePrev = false;
        continue;
      }
      orient.push_back(angleBetween(got.pose.orientation, truth) * 180.0 / std::numbers::pi);
      double e = 0;
      Vec3d errE(0.0);
      for (double side : {-1.0, 1.0}) {
        const Vec3d off(side * HALF_IPD, 0, 0);
        const Vec3d want = NECK_PIVOT + truth * (NECK_LEVER + off);
        e += 0.5 * glm::length(got.pose.transformPoint(off) - want);
        errE += 0.5 * (got.pose.transformPoint(off) - want);
      }
      eye.push_back(e * 1e3);
      const Vec3d errO = truth * rotationVectorOf(glm::conjugate(truth) * got.pose.orientation);  // room frame
      if (havePrev) {
        jitterO += glm::dot(errO - prevErrO, errO - prevErrO);
        jitterE += glm::dot(errE - prevErrE, errE - prevErrE);
        ++jitterN;
      }
      prevErrO = errO;
      prevErrE = errE;
      havePrev = true;
    }
  }
  Errors r;
  r.n = orient.size();
  if (!r.n) return r;
  for (std::size_t i = 0; i < r.n; ++i) {
    r.orientMean += orient[i];
    r.orientRms += orient[i] * orient[i];
    r.eyeMean += eye[i];
    r.eyeRms += eye[i] * eye[i];
  }
  r.orientMean /= double(r.n);
  r.eyeMean /= double(r.n);
  r.orientRms = std::sqrt(r.orientRms / double(r.n));
  r.eyeRms = std::sqrt(r.eyeRms / double(r.n));
  r.orientP95 = p95(orient);
  r.eyeP95 = p95(eye);
  if (jitterN) {
    r.orientJitter = std::sqrt(jitterO / double(jitterN)) * 180.0 / std::numbers::pi;
    r.eyeJitter = std::sqrt(jitterE / double(jitterN)) * 1e3;
  }
  return r;
}

std::vector<Trace> loadTraces(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in))
        if (e.path().extension() == ".txt") found.push_back(e.path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);
    }
  }
  std::vector<Trace> out;
  TrackLoadOptions o;
  o.roomPosition = NECK_PIVOT;
  o.neckLever = NECK_LEVER;
  for (const std::string& f : files) {
    LoadedTrack t = loadAnyTrack(f, o);
    std::cout << f << ": " << t.report.summary() << "\n";
    out.push_back({fs::path(f).filename().string(), std::move(t.track)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> inputs;
    fs::path out = fs::path(CAVERN_SOURCE_DIR) / "docs/bench/prediction";
    double noiseDeg = 0.0, noiseMm = 0.0;
    std::string base = "prediction";
    bool tune = false;
    std::string tuneStage = "orientation";
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw Error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--data") inputs.push_back(value());
      else if (a == "--out") out = value();
      else if (a == "--noise-deg") noiseDeg = std::stod(value());
      else if (a == "--noise-mm") noiseMm = std::stod(value());
      else if (a == "--name") base = value();
      else if (a == "--tune") {
        tune = true;
        tuneStage = value();
        if (tuneStage != "orientation" && tuneStage != "position" && tuneStage != "lag")
          throw Error("--tune orientation|position|lag");
      }
      else throw Error("unknown argument " + a + " (see the comment at the top of prediction_bench.cpp)");
    }
    if (inputs.empty()) {
      const fs::path shared = fs::path(CAVERN_SOURCE_DIR) / "../shared/data/head-orientation-mmsys18";
      inputs.push_back(fs::exists(shared) ? shared.string()
                                          : (fs::path(CAVERN_SOURCE_DIR) / "trackers/data/mmsys18/user1_first60s.txt").string());
    }
    const std::vector<Trace> traces = loadTraces(inputs);
    std::printf("tracker noise: %.3f deg and %.2f mm per axis (1 sigma)\n", noiseDeg, noiseMm);

    if (tune) {
      // Grid search at a 20 ms horizon, constant velocity, on mean eye error.
      struct Best {
        double err = 1e300;
        Config c;
      } best;
      // Orientation (angular velocity cutoff, One Euro) first, then position (linear velocity
      // cutoff, One Euro) with the orientation defaults: mean error at 20 ms, constant velocity.
      const std::string stage = tuneStage;
      for (double vc : {16.0, 25.0, 40.0}) {
        Config off;
        off.filter = false;
        off.velocityCutoff = off.linearVelocityCutoff = vc;
        const Errors e = run(traces, off, 0.02, noiseDeg, noiseMm);
        std::printf("vel %4.0f Hz  unfiltered: %.3f deg, eye %.3f mm, jitter %.4f deg %.3f mm\n", vc, e.orientMean,
                    e.eyeMean, e.orientJitter, e.eyeJitter);
      }
      if (stage == "lag") {
        for (double lag : {0.0, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1})
          for (double beta : {10.0, 20.0, 40.0}) {
            Config c;
            c.maxLagCompensation = lag;
            c.filterOptions.orientation.beta = beta;
            c.filterOptions.position.beta = 10 * beta;
            const Errors e = run(traces, c, 0.02, noiseDeg, noiseMm);
            std::printf("lag compensation <= %3.0f ms, beta %4.0f / %4.0f: %.3f deg, eye %.3f mm, jitter %.4f deg %.3f mm\n",
                        lag * 1e3, beta, 10 * beta, e.orientMean, e.eyeMean, e.orientJitter, e.eyeJitter);
          }
      } else if (stage == "orientation") {
        for (double vc : {16.0, 25.0, 40.0})
          for (double omin : {0.25, 0.5, 1.0, 2.0, 4.0})
            for (double obeta : {5.0, 10.0, 20.0, 40.0}) {
              Config c;
              c.filterOptions.orientation = {omin, obeta, 4.0};
              c.velocityCutoff = vc;
              const Errors e = run(traces, c, 0.02, noiseDeg, noiseMm);
              std::printf("angular vel %4.0f Hz  orientation 1e(%5.2f Hz, %5.1f, 4 Hz): %.3f deg, jitter %.4f deg\n",
                          vc, omin, obeta, e.orientMean, e.orientJitter);
            }
      } else {
        for (double vc : {4.0, 8.0, 12.0, 25.0})
          for (double pmin : {0.25, 1.0, 4.0})
            for (double pbeta : {20.0, 50.0, 100.0, 200.0}) {
              Config c;
              c.filterOptions.position = {pmin, pbeta, 4.0};
              c.linearVelocityCutoff = vc;
              const Errors e = run(traces, c, 0.02, noiseDeg, noiseMm);
              std::printf("linear vel %4.0f Hz  position 1e(%5.2f Hz, %5.1f, 4 Hz): eye %.3f mm, jitter %.3f mm\n", vc,
                          pmin, pbeta, e.eyeMean, e.eyeJitter);
            }
      }
      return 0;
    }

    const std::vector<double> horizonsMs = {0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50};
    PoseFilterOptions published;
    published.position = published.orientation = {1.0, 0.0, 1.0};
    std::vector<Config> configs = {
        {"none, unfiltered", PredictionModel::None, false, {}},
        {"constant velocity, unfiltered", PredictionModel::ConstantVelocity, false, {}},
        {"constant acceleration, unfiltered", PredictionModel::ConstantAcceleration, false, {}},
        {"none, filtered", PredictionModel::None, true, {}},
        {"constant velocity, filtered (default)", PredictionModel::ConstantVelocity, true, {}},
        {"constant acceleration, filtered", PredictionModel::ConstantAcceleration, true, {}},
        {"constant velocity, published 1e defaults (1 Hz, 0, 1 Hz)", PredictionModel::ConstantVelocity, true, published},
    };
    fs::create_directories(out);
    std::ofstream csv(out / (base + ".csv"));
    csv << "config,model,filter,horizon_ms,orientation_mean_deg,orientation_rms_deg,orientation_p95_deg,"
           "eye_mean_mm,eye_rms_mm,eye_p95_mm,orientation_jitter_deg,eye_jitter_mm,points\n";
    std::vector<std::vector<Errors>> all(configs.size());
    std::printf("\n%-58s %6s %10s %10s %10s %10s %10s %10s %10s %10s\n", "config", "h ms", "deg mean", "deg rms",
                "deg p95", "mm mean", "mm rms", "mm p95", "jit deg", "jit mm");
    for (std::size_t c = 0; c < configs.size(); ++c) {
      for (double h : horizonsMs) {
        const Errors e = run(traces, configs[c], h * 1e-3, noiseDeg, noiseMm);
        all[c].push_back(e);
        const char* model = configs[c].model == PredictionModel::None ? "none"
                            : configs[c].model == PredictionModel::ConstantVelocity ? "cv" : "ca";
        char line[512];
        std::snprintf(line, sizeof line, "\"%s\",%s,%s,%g,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%.4f,%zu\n",
                      configs[c].name.c_str(), model, configs[c].filter ? (c == 6 ? "published" : "default") : "off", h,
                      e.orientMean, e.orientRms, e.orientP95, e.eyeMean, e.eyeRms, e.eyeP95, e.orientJitter, e.eyeJitter,
                      e.n);
        csv << line;
        std::printf("%-58s %6g %10.3f %10.3f %10.3f %10.2f %10.2f %10.2f %10.4f %10.3f\n", configs[c].name.c_str(), h,
                    e.orientMean, e.orientRms, e.orientP95, e.eyeMean, e.eyeRms, e.eyeP95, e.orientJitter, e.eyeJitter);
      }
    }
    if (!csv) throw Error("cannot write " + (out / (base + ".csv")).string());
    const std::size_t h20 = 4;
    const double cut = all[4][h20].orientMean / all[0][h20].orientMean, cutEye = all[4][h20].eyeMean / all[0][h20].eyeMean;
    std::printf("\nat 20 ms the default (constant velocity, filtered) has %.1f %% of the orientation error and %.1f %% of "
                "the eye error of no prediction (unfiltered): %s\n",
                100 * cut, 100 * cutEye, cut <= 0.5 && cutEye <= 0.5 ? "cut by at least half" : "NOT cut by half");

    const unsigned colours[3] = {0x7F7F7F, 0x1F77B4, 0xD62728};
    bench::LinePanel po{"orientation error (mean)", "prediction horizon, ms", "degrees", {}};
    bench::LinePanel pe{"eye-position error (mean, both eyes)", "prediction horizon, ms", "mm", {}};
    for (std::size_t c = 0; c < 6; ++c) {
      bench::PlotSeries so{configs[c].name, colours[c % 3], !configs[c].filter, horizonsMs, {}};
      bench::PlotSeries se = so;
      for (const Errors& e : all[c]) {
        so.y.push_back(e.orientMean);
        se.y.push_back(e.eyeMean);
      }
      po.series.push_back(so);
      pe.series.push_back(se);
    }
    char title[256];
    std::snprintf(title, sizeof title,
                  "prediction_bench: MMSys'18 head traces (%zu), tracker noise %.2f deg / %.1f mm; dashed: unfiltered",
                  traces.size(), noiseDeg, noiseMm);
    bench::writeLinePlotPng(out / (base + ".png"), title, {po, pe});
    std::printf("wrote %s and %s\n", (out / (base + ".csv")).c_str(), (out / (base + ".png")).c_str());
    return cut <= 0.5 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "prediction_bench: " << e.what() << "\n";
    return 1;
  }
}
