// `cavern run`: renders the display live at its rate with the freshest pose, presents it, and writes the run's figures.
#include "RunCommand.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Args.h"
#include "Resources.h"
#include "SceneArgs.h"
#include "cavern/base/Error.h"
#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/frame/FrameScheduler.h"
#include "cavern/frame/FrameTimePlot.h"
#include "cavern/frame/SimulatedHead.h"
#include "cavern/present/ImagePresenter.h"
#include "cavern/present/ImageWriter.h"
#include "cavern/present/WindowPresenter.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern::cli {

namespace fs = std::filesystem;

namespace {

const char* HELP_HEAD =
    "usage: cavern run [--display FILE] [--scene FILE] [--tracker SPEC] [--frames N | --seconds S]\n"
    "                  [--out DIR] [--headless] [--rate HZ] [--threads N] [--samples 1|4|16]\n"
    "                  [--no-degrade] [--overlay] [--save-frames]\n"
    "\n"
    "Runs the frame loop live: one frame per vsync of the display's rate (rate_hz, 90), the head\n"
    "pose sampled as late as the frame's predicted cost allows and predicted to the frame's display\n"
    "time, one pose for every wall, rendered and presented in a window per output (GLFW), or\n"
    "headless. When a frame would miss its deadline the quality steps down (AA samples, then\n"
    "resolution scale 0.75, 0.5) and comes back with headroom. Writes to DIR:\n"
    "  frames.csv       per frame: display time, pose status and age, render time per wall and eye,\n"
    "                   render, present and total ms, missed, dropped vsyncs, reuse, quality\n"
    "  summary.json     frame time p50/p95/p99/max (ms), misses, pose ages and holds, skipped work,\n"
    "                   degradation (time at each level)\n"
    "  frame_times.png  frame time per frame against the budget line, and their histogram\n"
    "\n"
    "Without --tracker the head is simulated: W/S walk, A/D strafe, Left/Right or Q/E turn,\n"
    "Up/Down look, mouse drag (left button) looks around, C crouch (held), Shift run, Space resets.\n"
    "O toggles the overlay (frame time, misses, pose age, degradation). Escape or closing a window\n"
    "ends the run.\n"
    "\n"
    "  --display FILE   display configuration (default: the shipped display_configs/cave4.json)\n";
const char* HELP_TAIL =
    "  --tracker SPEC   pose source (dtrack:PORT, opentrack:PORT, vrpn:DEV@HOST, natnet:PORT,\n"
    "                   replay:FILE, ...; see below); default: the simulated head\n"
    "  --frames N       run N frames\n"
    "  --seconds S      run S seconds (S x rate frames)\n"
    "                   (neither: until the window closes; headless: one second)\n"
    "  --out DIR        output folder (default: run_out), created if missing\n"
    "  --headless       no windows (also when DISPLAY is unset): frames go to an in-memory image\n"
    "                   presenter (--save-frames writes them to DIR/frames/)\n"
    "  --rate HZ        frame rate (default: the display's rate_hz)\n"
    "  --threads N      rasterizer threads, the calling thread included (default 2)\n"
    "  --samples N      anti-aliasing samples per pixel at full quality: 1 (default), 4 or 16\n"
    "  --no-degrade     never lower the quality (frames that do not fit miss)\n"
    "  --overlay        start with the overlay on\n"
    "  --quiet          no progress line\n";

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * v.size()));
  rank = std::clamp<size_t>(rank, 1, v.size());
  return v[rank - 1];
}

std::string stats4(const std::vector<double>& v) {
  const double maxV = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  return "{\"p50\": " + jsonNumber(percentile(v, 50)) + ", \"p95\": " + jsonNumber(percentile(v, 95)) +
         ", \"p99\": " + jsonNumber(percentile(v, 99)) + ", \"max\": " + jsonNumber(maxV) + "}";
}

bool keyHeld(const PresentInput& in, Key k) {
  return std::find(in.held.begin(), in.held.end(), k) != in.held.end();
}
bool keyPressed(const PresentInput& in, Key k) {
  return std::find(in.pressed.begin(), in.pressed.end(), k) != in.pressed.end();
}

// The simulated head's input from the window's keys and mouse.
SimulatedHeadInput headInput(const PresentInput& in) {
  SimulatedHeadInput h;
  h.forward = (keyHeld(in, Key::W) ? 1.0 : 0.0) - (keyHeld(in, Key::S) ? 1.0 : 0.0);
  h.strafe = (keyHeld(in, Key::D) ? 1.0 : 0.0) - (keyHeld(in, Key::A) ? 1.0 : 0.0);
  h.turn = (keyHeld(in, Key::Right) || keyHeld(in, Key::E) ? 1.0 : 0.0) -
           (keyHeld(in, Key::Left) || keyHeld(in, Key::Q) ? 1.0 : 0.0);
  h.look = (keyHeld(in, Key::Up) ? 1.0 : 0.0) - (keyHeld(in, Key::Down) ? 1.0 : 0.0);
  if (in.mouseLeft) {
    h.mouseDx = in.mouseDx;
    h.mouseDy = in.mouseDy;
  }
  h.crouch = keyHeld(in, Key::C);
  h.run = keyHeld(in, Key::Shift);
  h.reset = keyPressed(in, Key::Space);
  return h;
}

}  // namespace

int runCommand(const std::vector<std::string>& argv) {
  const Args args = parseWithSceneOptions(
      argv, {"display", "tracker", "frames", "seconds", "out", "rate", "threads", "samples"},
      {"help", "headless", "no-degrade", "overlay", "save-frames", "quiet"}, "run");
  if (args.flag("help")) {
    std::fputs(HELP_HEAD, stdout);
    std::fputs(SCENE_OPTIONS_HELP, stdout);
    std::fputs(HELP_TAIL, stdout);
    std::printf("\ntracker SPEC syntax:\n%s", trackerSpecHelp().c_str());
    return 0;
  }
  if (args.has("frames") && args.has("seconds")) throw Error("cavern run: give --frames or --seconds, not both");

  const int threads = static_cast<int>(args.integer("threads", 2));
  if (threads < 0 || threads > 64) throw Error("cavern run: --threads must be in [0, 64]");
  const int samples = static_cast<int>(args.integer("samples", 1));
  if (samples != 1 && samples != 4 && samples != 16)
    throw Error("cavern run: --samples must be 1, 4 or 16, got " + std::to_string(samples));
  long frames = -1;  // < 0: until the windows close
  double seconds = 0.0;
  if (args.has("frames")) {
    frames = args.integer("frames", 0);
    if (frames < 1) throw Error("cavern run: --frames must be at least 1");
  } else if (args.has("seconds")) {
    seconds = args.number("seconds", 0.0);
    if (!(seconds > 0) || seconds > 86400) throw Error("cavern run: --seconds must be in (0, 86400]");
  }
  std::optional<TrackerSpec> trackerSpec;
  if (auto spec = args.value("tracker")) trackerSpec = parseTrackerSpec(*spec);

  // Arguments checked: load what the run needs.
  const DisplayConfig display = loadDisplayOrDefault(args.value("display"));
  for (const std::string& n : display.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  const Scene scene = loadSceneFromArgs(args, display);
  for (const std::string& n : scene.notes) std::fprintf(stderr, "note: %s\n", n.c_str());

  const double rate = args.number("rate", display.viewer.rateHz);
  if (!(rate > 0) || rate > 10000) throw Error("cavern run: --rate must be between 0 and 10000 Hz");
  if (seconds > 0) frames = std::max(1L, std::lround(seconds * rate));
  const fs::path out = args.valueOr("out", "run_out");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error("cannot create output folder " + out.string() + ": " + ec.message());

  // The pose source: a tracker, or the simulated head.
  std::unique_ptr<PoseSource> tracker;
  bool trackerFromStart = false;  // replay: seconds from the track's start, not host time
  if (trackerSpec) {
    tracker = openTracker(*trackerSpec);
    trackerFromStart = trackerSpec->kind == TrackerKind::Replay;
  }
  SimulatedHead simulated(display.viewer.defaultHead, display.up);

  // The presenter: windows when a window system is there and not --headless.
  const char* displayEnv = std::getenv("DISPLAY");
  const bool headless = args.flag("headless") || !displayEnv || !*displayEnv;
  if (!args.flag("headless") && headless)
    std::fprintf(stderr, "note: DISPLAY is not set: running headless (no windows)\n");
  std::unique_ptr<Presenter> presenter;
  if (headless) {
    ImagePresenterOptions po;
    if (args.flag("save-frames")) {
      po.directory = out / "frames";
      fs::create_directories(po.directory, ec);
      if (ec) throw Error("cannot create " + po.directory.string() + ": " + ec.message());
    }
    presenter = std::make_unique<ImagePresenter>(display, po);
    if (frames < 0) frames = std::max(1L, std::lround(rate));
  } else {
    presenter = makeWindowPresenter(display);
  }

  FrameRendererOptions ro;
  ro.threads = threads;
  ro.samples = samples;
  ro.depth = false;
  ro.ids = false;
  FrameRenderer renderer(display, scene, ro);

  FrameSchedulerOptions so;
  so.rateHz = rate;
  so.mode = FrameClockMode::Realtime;
  so.fallbackPose = display.viewer.defaultHead;
  so.overlay = args.flag("overlay");
  so.degradation.enabled = !args.flag("no-degrade");
  if (!tracker) so.staleAfterS = 0.0;  // the simulated head is never stale (its age is the input's)
  SteadyFrameClock clock;
  double trackStart = -1.0;  // host time of the first display time (replay trackers)
  double lastPoll = clock.now();  // host time of the newest input poll (simulated head)
  FrameScheduler::HeadAt headAt;
  if (tracker) {
    headAt = [&](double displayTime) {
      double t = displayTime;
      if (trackerFromStart) {
        if (trackStart < 0) trackStart = displayTime;
        t = displayTime - trackStart;
      }
      const PoseSample s = tracker->sample(t);
      return HeadSample{s.pose, s.valid, s.age};
    };
  } else {
    // The simulated head is as old as the input it was moved by (polled after the previous frame).
    headAt = [&](double displayTime) {
      return HeadSample{simulated.roomFromHead(), true, std::max(0.0, displayTime - lastPoll)};
    };
  }
  Presenter* shown = presenter.get();
  FrameScheduler scheduler(
      renderer, headAt, [shown](const Frame& f, uint64_t n) { shown->present(f, n); }, so, &clock);

  const std::vector<Eye> eyes = display.viewer.eyes.eyes();
  const std::string source = tracker ? tracker->describe() : std::string("simulated head (keyboard and mouse)");
  std::fprintf(stderr, "cavern run: %s (%zu walls x %zu eyes), scene %s (%u triangles), %s; %g Hz, %s -> %s\n",
               display.name.c_str(), display.walls.size(), eyes.size(), scene.source.c_str(), scene.primitiveCount(),
               source.c_str(), rate, presenter->describe().c_str(), out.string().c_str());
  const bool progress = !args.flag("quiet") && isatty(STDERR_FILENO);
  const double wall0 = clock.now();
  double lastDisplay = -1.0;
  bool closed = false;
  for (long k = 0; frames < 0 || k < frames; ++k) {
    const FrameRecord& r = scheduler.runFrame();
    const PresentInput in = presenter->poll();
    lastPoll = clock.now();
    if (keyPressed(in, Key::O)) scheduler.setOverlay(!scheduler.overlay());
    if (in.closeRequested) closed = true;
    if (!tracker) {
      const double dt = lastDisplay < 0 ? 0.0 : r.displayTime - lastDisplay;
      simulated.update(headInput(in), dt);
    }
    lastDisplay = r.displayTime;
    if (progress && (k % 30 == 0))
      std::fprintf(stderr, "\r  frame %ld  %.1f ms  missed %llu  level %d   ", k + 1, r.totalMs,
                   static_cast<unsigned long long>(scheduler.stats().missed), r.level);
    if (closed) break;
  }
  const double wallSeconds = clock.now() - wall0;
  if (progress) std::fprintf(stderr, "\n");

  // frames.csv
  const std::vector<FrameRecord>& recs = scheduler.records();
  const double t0 = recs.empty() ? 0.0 : recs.front().displayTime;
  std::ofstream csv(out / "frames.csv");
  if (!csv) throw Error("cannot write " + (out / "frames.csv").string());
  csv << "frame,display_s,interval_ms,pose,pose_age_ms,prediction_ms";
  for (const WallConfig& w : display.walls)
    for (Eye e : eyes) csv << "," << w.output << "_" << eyeName(e) << "_ms";
  csv << ",render_ms,present_ms,total_ms,missed,vsyncs_dropped,reused,level,samples,scale,views_rasterized,"
         "views_cleared,views_copied\n";
  std::vector<double> totalMs, renderMs, presentMs, ageMs;
  for (const FrameRecord& r : recs) {
    csv << r.index << "," << formatFixed(r.displayTime - t0, 6) << "," << formatFixed(r.intervalMs, 4) << ","
        << poseStatusName(r.pose) << "," << formatFixed(r.poseAgeMs, 4) << "," << formatFixed(r.predictionMs, 4);
    for (double v : r.viewMs) csv << "," << formatFixed(v, 4);
    csv << "," << formatFixed(r.renderMs, 4) << "," << formatFixed(r.presentMs, 4) << "," << formatFixed(r.totalMs, 4)
        << "," << (r.missed ? 1 : 0) << "," << r.vsyncsDropped << "," << (r.reused ? 1 : 0) << "," << r.level << ","
        << r.samples << "," << jsonNumber(r.scale) << "," << r.viewsRasterized << "," << r.viewsCleared << ","
        << r.viewsCopied << "\n";
    totalMs.push_back(r.totalMs);
    if (!r.reused) renderMs.push_back(r.renderMs);
    presentMs.push_back(r.presentMs);
    ageMs.push_back(r.poseAgeMs);
  }
  csv.close();

  // frame_times.png
  const double budgetMs = 1000.0 / rate;
  char title[200];
  std::snprintf(title, sizeof title, "CAVERN RUN  %s  %zu FRAMES AT %g HZ", display.name.c_str(), recs.size(), rate);
  writeColourPng(out / "frame_times.png", plotFrameTimes(totalMs, budgetMs, title));

  // summary.json
  const FrameLoopStats& st = scheduler.stats();
  const DegradationController& dg = scheduler.degradation();
  const size_t n = recs.size();
  std::ofstream js(out / "summary.json");
  js << "{\n  \"frames\": " << n << ",\n  \"walls\": " << display.walls.size() << ",\n  \"eyes\": " << eyes.size()
     << ",\n  \"rate_hz\": " << jsonNumber(rate) << ",\n  \"budget_ms\": " << jsonNumber(budgetMs)
     << ",\n  \"wall_seconds\": " << jsonNumber(wallSeconds) << ",\n  \"frame_ms\": " << stats4(totalMs)
     << ",\n  \"render_ms\": " << stats4(renderMs) << ",\n  \"present_ms\": " << stats4(presentMs)
     << ",\n  \"pose_age_ms\": " << stats4(ageMs) << ",\n  \"frames_missed\": " << st.missed
     << ",\n  \"share_missed\": " << jsonNumber(n ? double(st.missed) / double(n) : 0.0)
     << ",\n  \"vsyncs_dropped\": " << st.vsyncsDropped << ",\n  \"frames_reused\": " << st.reused
     << ",\n  \"poses\": {\"fresh\": " << st.posesHeld[0] << ", \"held_missing\": " << st.posesHeld[1]
     << ", \"held_invalid\": " << st.posesHeld[2] << ", \"held_stale\": " << st.posesHeld[3] << "}"
     << ",\n  \"views\": {\"rasterized\": " << st.viewsRasterized << ", \"cleared_empty\": " << st.viewsCleared
     << ", \"copied_identical\": " << st.viewsCopied << "}"
     << ",\n  \"degradation\": {\"enabled\": " << (so.degradation.enabled ? "true" : "false")
     << ", \"steps_down\": " << dg.stats().stepsDown << ", \"steps_up\": " << dg.stats().stepsUp << ", \"levels\": [";
  uint64_t degradedFrames = 0;
  double degradedSeconds = 0.0;
  for (size_t i = 0; i < dg.levels().size(); ++i) {
    const QualityLevel& q = dg.levels()[i];
    js << (i ? ", " : "") << "{\"samples\": " << q.samples << ", \"scale\": " << jsonNumber(q.scale)
       << ", \"what\": " << jsonQuote(describeLevel(q, dg.levels()[0])) << ", \"frames\": " << dg.stats().framesAtLevel[i]
       << ", \"seconds\": " << jsonNumber(dg.stats().secondsAtLevel[i]) << "}";
    if (i > 0) {
      degradedFrames += dg.stats().framesAtLevel[i];
      degradedSeconds += dg.stats().secondsAtLevel[i];
    }
  }
  js << "], \"frames_degraded\": " << degradedFrames << ", \"seconds_degraded\": " << jsonNumber(degradedSeconds)
     << "},\n  \"threads\": " << threads << ",\n  \"samples\": " << samples
     << ",\n  \"presenter\": " << jsonQuote(presenter->describe()) << ",\n  \"pose_source\": " << jsonQuote(source)
     << ",\n  \"display\": " << jsonQuote(display.file) << ",\n  \"scene\": " << jsonQuote(scene.source) << "\n}\n";
  js.close();

  std::printf("%zu frames at %g Hz in %.2f s: frame time p50 %.2f ms, p99 %.2f ms; %llu missed the %.2f ms budget, "
              "%llu re-presented unchanged\n",
              n, rate, wallSeconds, percentile(totalMs, 50), percentile(totalMs, 99),
              static_cast<unsigned long long>(st.missed), budgetMs, static_cast<unsigned long long>(st.reused));
  std::printf("pose age p50 %.2f ms; poses held: %llu missing, %llu invalid, %llu stale; degraded %llu frames\n",
              percentile(ageMs, 50), static_cast<unsigned long long>(st.posesHeld[1]),
              static_cast<unsigned long long>(st.posesHeld[2]), static_cast<unsigned long long>(st.posesHeld[3]),
              static_cast<unsigned long long>(degradedFrames));
  std::printf("wrote frames.csv, summary.json, frame_times.png to %s\n", out.string().c_str());
  return 0;
}

}  // namespace cavern::cli
