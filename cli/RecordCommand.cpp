// `cavern record --tracker SPEC --out FILE`: a live tracker's raw poses as a timestamped cavern CSV track.
#include "RecordCommand.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <utility>

#include "Args.h"
#include "cavern/base/Error.h"
#include "cavern/math/UpAxis.h"
#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern::cli {
namespace {

const char* HELP =
    "usage: cavern record --tracker SPEC --out FILE [--seconds S | --samples N] [options]\n"
    "\n"
    "Records the poses a live tracker sends, as it sends them (metres, the tracker's own frame; no\n"
    "calibration, filtering or prediction), into cavern's CSV head-track format, times in seconds\n"
    "from the first sample. Play it back with: cavern replay --track FILE\n"
    "\n"
    "  --tracker SPEC   the tracker (see below)\n"
    "  --out FILE       the track file to write\n"
    "  --seconds S      stop S seconds after the first sample (default 10)\n"
    "  --samples N      stop after N samples instead\n"
    "  --wait S         give up when no sample arrives within S seconds (default 5)\n"
    "  --up AXIS        the tracker's up axis written into the file: y or z (default y)\n"
    "  --clock C        sample times from: auto (the device clock when every sample has one and it\n"
    "                   increases, else the host clock), device, or host (default auto)\n"
    "  --quiet          print nothing but errors\n"
    "Without body= in the spec, the first body seen is recorded. Ctrl-C stops early and keeps what\n"
    "was recorded.\n\n";

std::string secondsText(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

// Collects the followed body's measurements from the driver thread.
class RecordingSink final : public MeasurementSink {
public:
  explicit RecordingSink(std::optional<uint32_t> body) : mBody(body) {}
  void push(const TrackerMeasurement& m) override {
    std::lock_guard<std::mutex> lock(mMutex);
    if (!mBody) mBody = m.body;
    if (m.body != *mBody) {
      ++mOtherBodies;
      return;
    }
    if (mSamples.empty()) mFirstArrival = m.arrivalTime;
    mSamples.push_back(m);
    mChanged.notify_all();
  }
  void reject(const char* why) override {
    std::lock_guard<std::mutex> lock(mMutex);
    ++mRejected;
    mLastReject = why ? why : "";
  }
  // Waits until `done(count, firstArrival)` holds or `timeout` seconds pass.
  template <class Done>
  void waitUntil(double timeout, Done done) {
    std::unique_lock<std::mutex> lock(mMutex);
    mChanged.wait_for(lock, std::chrono::duration<double>(timeout),
                      [&] { return done(mSamples.size(), mFirstArrival); });
  }
  std::pair<std::size_t, double> progress() {
    std::lock_guard<std::mutex> lock(mMutex);
    return {mSamples.size(), mFirstArrival};
  }
  std::vector<TrackerMeasurement> samples;  // filled by finish()
  std::optional<uint32_t> body;
  uint64_t rejected = 0, otherBodies = 0;
  std::string lastReject;
  void finish() {
    std::lock_guard<std::mutex> lock(mMutex);
    samples = mSamples;
    body = mBody;
    rejected = mRejected;
    otherBodies = mOtherBodies;
    lastReject = mLastReject;
  }

private:
  std::mutex mMutex;
  std::condition_variable mChanged;
  std::optional<uint32_t> mBody;
  std::vector<TrackerMeasurement> mSamples;
  double mFirstArrival = 0.0;
  uint64_t mRejected = 0, mOtherBodies = 0;
  std::string mLastReject;
};

}  // namespace

int recordCommand(const std::vector<std::string>& argv) {
  const Args args(argv, {"tracker", "out", "seconds", "samples", "wait", "up", "clock"}, {"help", "quiet"}, "record");
  if (args.flag("help")) {
    std::fputs(HELP, stdout);
    std::fputs(trackerSpecHelp().c_str(), stdout);
    return 0;
  }
  if (!args.positional().empty()) throw Error("cavern record: unexpected argument '" + args.positional()[0] + "'");
  const auto specText = args.value("tracker");
  const auto out = args.value("out");
  if (!specText) throw Error("cavern record: --tracker SPEC is required (e.g. --tracker dtrack:5000?body=1)");
  if (!out) throw Error("cavern record: --out FILE is required");
  if (args.has("seconds") && args.has("samples")) throw Error("cavern record: give --seconds or --samples, not both");
  const double seconds = args.number("seconds", 10.0);
  if (!(seconds > 0.0) || seconds > 86400.0) throw Error("cavern record: --seconds must be in (0, 86400]");
  const long maxSamples = args.integer("samples", 0);
  if (args.has("samples") && (maxSamples < 1 || maxSamples > 100000000))
    throw Error("cavern record: --samples must be at least 1");
  const double wait = args.number("wait", 5.0);
  if (!(wait > 0.0) || wait > 3600.0) throw Error("cavern record: --wait must be in (0, 3600] seconds");
  const std::string upText = args.valueOr("up", "y");
  const std::optional<UpAxis> up = parseUpAxis(upText);
  if (!up) throw Error("cavern record: --up must be y or z (or +y, -z, ...), got '" + upText + "'");
  const std::string clock = args.valueOr("clock", "auto");
  if (clock != "auto" && clock != "device" && clock != "host")
    throw Error("cavern record: --clock must be auto, device or host, got '" + clock + "'");
  const bool quiet = args.flag("quiet");

  const TrackerSpec spec = parseTrackerSpec(*specText);
  if (spec.kind == TrackerKind::Replay || spec.kind == TrackerKind::Hid)
    throw Error("cavern record: " + std::string(trackerKindName(spec.kind)) +
                ": trackers cannot be recorded yet; record a network tracker (dtrack:, opentrack:, vrpn:, natnet:)");

  RecordingSink sink(spec.body);
  gInterrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  TrackerDriverStats driverStats;
  std::string driverName;
  {
    auto driver = openTrackerDriver(spec, sink);
    driverName = driver->describe();
    if (!quiet) std::printf("cavern record: listening on %s\n", driverName.c_str());
    std::fflush(stdout);
    const double start = hostSeconds();
    const auto finished = [&](std::size_t n, double first) {
      if (gInterrupted.load()) return true;
      if (n == 0) return hostSeconds() - start > wait;
      return maxSamples > 0 ? n >= static_cast<std::size_t>(maxSamples) : hostSeconds() - first >= seconds;
    };
    for (;;) {
      sink.waitUntil(0.05, finished);
      const auto [n, first] = sink.progress();
      if (finished(n, first)) break;
    }
    driverStats = driver->stats();
  }  // the driver thread is joined here: nothing arrives after this
  std::signal(SIGINT, previous);
  sink.finish();
  if (sink.samples.empty()) {
    std::string why = "cavern record: no sample from " + driverName + " within " + secondsText(wait) + " s (" +
                      std::to_string(driverStats.packetsReceived) + " packets, " +
                      std::to_string(sink.rejected) + " rejected";
    if (!sink.lastReject.empty()) why += ", last: " + sink.lastReject;
    if (sink.otherBodies) why += ", " + std::to_string(sink.otherBodies) + " of other bodies";
    if (!driverStats.problem.empty()) why += ", " + driverStats.problem;
    throw Error(why + ")");
  }
  std::vector<TrackerMeasurement> samples = std::move(sink.samples);
  if (maxSamples > 0 && samples.size() > static_cast<std::size_t>(maxSamples)) samples.resize(maxSamples);

  // Which clock: the device's when every sample has one and it increases (DTrack's `ts` restarts
  // at midnight), else the host's.
  bool deviceOk = true;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!std::isfinite(samples[i].deviceTime) || (i > 0 && !(samples[i].deviceTime > samples[i - 1].deviceTime)))
      deviceOk = false;
  if (clock == "device" && !deviceOk)
    throw Error("cavern record: --clock device: the tracker's samples have no increasing device time; use --clock host");
  const bool useDevice = clock == "device" || (clock == "auto" && deviceOk);

  HeadTrack track;
  track.up = *up;
  track.description = " recorded by cavern record from " + spec.text + "\n" + " driver: " + driverName + "\n" +
                      " body " + std::to_string(*sink.body) + ", times from the " + (useDevice ? "device" : "host") +
                      " clock, poses as the tracker sent them (tracker frame, metres)";
  uint64_t dropped = 0, noOrientation = 0;
  const double t0 = useDevice ? samples[0].deviceTime : samples[0].hostTime;
  for (const TrackerMeasurement& m : samples) {
    if (!m.hasOrientation) {
      ++noOrientation;
      continue;
    }
    const double t = (useDevice ? m.deviceTime : m.hostTime) - t0;
    if (!track.samples.empty() && !(t > track.samples.back().time)) {
      ++dropped;  // host times of two packets can coincide or step back with the latency
      continue;
    }
    TrackSample s;
    s.time = t;
    s.pose = m.trackerFromSensor;
    if (!m.hasPosition) s.pose.position = Vec3d(0.0);
    track.samples.push_back(s);
  }
  if (track.samples.empty())
    throw Error("cavern record: body " + std::to_string(*sink.body) +
                " sends no orientation (a single marker?); choose a 6-DoF body with ?body=ID");
  std::ofstream file(*out, std::ios::binary);
  if (!file) throw Error("cavern record: cannot write " + *out);
  file << formatHeadTrack(track);
  file.close();
  if (!file) throw Error("cavern record: writing " + *out + " failed");
  if (!quiet) {
    std::printf("cavern record: %zu samples over %.3f s of body %u (%s clock) -> %s\n", track.samples.size(),
                track.duration(), *sink.body, useDevice ? "device" : "host", out->c_str());
    std::printf("  %llu packets, %llu rejected, %llu of other bodies, %llu out of order, %llu without orientation\n",
                static_cast<unsigned long long>(driverStats.packetsReceived),
                static_cast<unsigned long long>(sink.rejected), static_cast<unsigned long long>(sink.otherBodies),
                static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(noOrientation));
  }
  return 0;
}

}  // namespace cavern::cli
