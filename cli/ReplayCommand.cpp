// `cavern replay`: the main job. Replays a head track on every wall and eye, deterministically.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "Args.h"
#include "ClusterOptions.h"
#include "Commands.h"
#include "Embedded.h"
#include "Resources.h"
#include "SceneArgs.h"
#include "cavern/base/Error.h"
#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/base/Percentile.h"
#include "cavern/cluster/ClusterStatsLog.h"
#include "cavern/cluster/ViewManifest.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/frame/FrameScheduler.h"
#include "cavern/frame/FrameTimePlot.h"
#include "cavern/present/ContactSheet.h"
#include "cavern/present/ImageWriter.h"
#include "cavern/trackers/ReplaySource.h"
#include "cavern/trackers/TrackFormat.h"
#include "cavern/app/AppRuntime.h"
#include "cavern/app/TileCompositor.h"

namespace cavern::cli {

namespace fs = std::filesystem;

namespace {

const char* HELP_HEAD =
    "usage: cavern replay [--display FILE] [--scene FILE] [--track FILE] [--frames N | --seconds S]\n"
    "                     [--rate HZ] [--images all|every:K|none] [--out DIR] [--threads N]\n"
    "                     [--samples 1|4|16] [--degrade] [--plot] [--cluster ...]\n"
    "\n"
    "Replays a recorded head track: frame k uses the track at t = k / rate (a frame clock, not the\n"
    "wall clock), renders every wall and eye, and writes to DIR:\n"
    "  frame_NNNNN_<wall>_<eye>.png  the frames asked for by --images\n"
    "  contact_sheet.png             every wall and eye of one frame (--contact-frame), labelled\n"
    "  frames.csv                    per frame: render time per wall and eye, total, over budget\n"
    "  summary.json                  frame time p50/p95/p99/max (ms), share of frames over 1/rate\n"
    "  frame_times.png               with --plot: frame time per frame against the budget line, and\n"
    "                                their histogram\n"
    "Images are bit-identical between runs (timings naturally are not); --degrade gives that up.\n"
    "\n"
    "  --display FILE   display configuration (default: the shipped display_configs/cave4.json)\n";
const char* HELP_TAIL =
    "  --track FILE     head track (default: the shipped trackers/data/default_track.csv): cavern's\n"
    "                   CSV or an MMSys'18 orientation trace, told by content (the trace's head held\n"
    "                   at the display's default head position); what was repaired is printed\n"
    "  --navigation FILE  a navigation.csv (written by `cavern run` and applications): frame k's\n"
    "                   room-from-scene transform moves the scene (in a cluster: rank 0's, broadcast)\n"
    "  --frames N       number of frames (default: the whole track)\n"
    "  --seconds S      replay S seconds of the track instead\n"
    "  --rate HZ        frame rate of the frame clock (default: the display's rate_hz, 90)\n"
    "  --images MODE    all, every:K (every K-th frame) or none (default: every:<rate>, one per second)\n"
    "  --contact-frame K  frame shown in contact_sheet.png (default 0)\n"
    "  --out DIR        output folder (default: replay_out), created if missing\n"
    "  --threads N      rasterizer threads, the calling thread included (default 2; 0 or 1: one)\n"
    "  --samples N      anti-aliasing samples per pixel: 1 (default), 4 or 16\n"
    "  --degrade        lower the quality of frames that would miss 1/rate (AA samples, then\n"
    "                   resolution scale 0.75, 0.5; back up with headroom), as `cavern run` does:\n"
    "                   images then depend on this machine's speed (in a cluster: rank 0 decides,\n"
    "                   from its frame time including the swap barrier's wait, and every rank follows)\n"
    "  --quiet          no progress line\n";

HeadTrack loadTrack(const std::optional<std::string>& file, const DisplayConfig& display) {
  if (file) {
    TrackLoadOptions o;
    o.roomPosition = display.viewer.defaultHead.position;
    o.roomUp = display.up;
    LoadedTrack t = loadAnyTrack(*file, o);
    std::fprintf(stderr, "track: %s\n", t.report.summary().c_str());
    return std::move(t.track);
  }
  if (auto p = findResource("trackers/data/default_track.csv")) return loadHeadTrack(*p);
  const std::string_view text = embeddedDefaultTrack();
  if (text.empty()) throw Error("no default head track in this build; give one with --track FILE");
  return parseHeadTrack(std::string(text), "<embedded trackers/data/default_track.csv>");
}

std::string frameName(long k) {
  char b[32];
  std::snprintf(b, sizeof b, "frame_%05ld", k);
  return b;
}

}  // namespace

int replayCommand(const std::vector<std::string>& argv) {
  std::vector<std::string> values = {"display", "track", "navigation", "frames", "seconds", "rate",
                                     "images", "out", "threads", "contact-frame", "samples"};
  std::vector<std::string> flags = {"help", "quiet", "degrade", "plot"};
  values.insert(values.end(), CLUSTER_VALUE_OPTIONS.begin(), CLUSTER_VALUE_OPTIONS.end());
  flags.insert(flags.end(), CLUSTER_FLAG_OPTIONS.begin(), CLUSTER_FLAG_OPTIONS.end());
  const Args args = parseWithSceneOptions(argv, values, flags, "replay");
  if (args.flag("help")) {
    std::fputs(HELP_HEAD, stdout);
    std::fputs(SCENE_OPTIONS_HELP, stdout);
    std::fputs(HELP_TAIL, stdout);
    std::fputs(CLUSTER_OPTIONS_HELP, stdout);
    return 0;
  }
  if (args.has("frames") && args.has("seconds"))
    throw Error("cavern replay: give --frames or --seconds, not both");

  const DisplayConfig display = loadDisplayOrDefault(args.value("display"));
  for (const std::string& n : display.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  Scene scene = loadSceneFromArgs(args, display);
  // Navigation replay: instances placed at roomFromScene(frame) * their scene placement.
  std::function<std::optional<NavigationTransform>(uint64_t)> navigationTrack;
  if (auto f = args.value("navigation")) navigationTrack = readNavigationTrack(*f);
  std::vector<Mat4d> sceneFromModel;
  for (const Instance& in : scene.instances) sceneFromModel.push_back(in.roomFromModel);
  std::shared_ptr<ClusterNode> cluster = startCluster(args, display, "cavern replay");
  const bool writer = !cluster || cluster->root();  // rank 0 writes the run's files
  // In a cluster this process renders its own walls (or sort-first tiles) and writes the images of
  // the walls it shows.
  WallPlan plan(display, cluster.get(), cluster ? std::vector<WallSplitSpec>{} : splitFromArgs(args, display));
  const DisplayConfig& ownDisplay = plan.rendered();
  const DisplayConfig& shownDisplay = plan.shown();
  const Frame* shownFrame = nullptr;  // this frame's walls, as the scheduler's present put them together
  HeadTrack track = loadTrack(args.value("track"), display);
  for (const std::string& w : track.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (track.up != display.up) track = track.withUp(display.up);
  ReplaySource source(std::move(track));

  const double rate = args.number("rate", display.viewer.rateHz);
  if (!(rate > 0) || rate > 10000) throw Error("cavern replay: --rate must be between 0 and 10000 Hz");
  long frames = 0;
  if (args.has("frames")) {
    frames = args.integer("frames", 0);
    if (frames < 1) throw Error("cavern replay: --frames must be at least 1");
  } else {
    const double seconds = args.number("seconds", source.track().duration());
    if (!(seconds >= 0)) throw Error("cavern replay: --seconds must be >= 0");
    frames = static_cast<long>(std::floor(seconds * rate + 1e-9)) + 1;
  }
  long every = std::max(1L, std::lround(rate));
  bool allImages = false, noImages = false;
  const std::string imagesMode = args.valueOr("images", "every:" + std::to_string(every));
  if (imagesMode == "all") allImages = true;
  else if (imagesMode == "none") noImages = true;
  else if (imagesMode.rfind("every:", 0) == 0) {
    try {
      every = std::stol(imagesMode.substr(6));
    } catch (const std::exception&) { every = 0; }
    if (every < 1) throw Error("cavern replay: --images every:K needs a positive integer K, got '" + imagesMode + "'");
  } else {
    throw Error("cavern replay: --images must be all, every:K or none, got '" + imagesMode + "'");
  }
  const long contactFrame = args.integer("contact-frame", 0);
  if (contactFrame < 0 || contactFrame >= frames)
    throw Error("cavern replay: --contact-frame must be in [0, " + std::to_string(frames - 1) + "]");
  const int threads = static_cast<int>(args.integer("threads", 2));
  if (threads < 0 || threads > 64) throw Error("cavern replay: --threads must be in [0, 64]");
  const fs::path out = args.valueOr("out", "replay_out");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error("cannot create output folder " + out.string() + ": " + ec.message());

  const int samples = static_cast<int>(args.integer("samples", 1));
  if (samples != 1 && samples != 4 && samples != 16)
    throw Error("cavern replay: --samples must be 1, 4 or 16, got " + std::to_string(samples));
  // Replay writes colour images only: no depth or id buffers.
  FrameRendererOptions options;
  options.threads = threads;
  options.samples = samples;
  options.depth = false;
  options.ids = false;
  FrameRenderer renderer(ownDisplay, scene, options);
  // The frame clock: frame k at t = k / rate, every frame rendered (no re-presenting, so the
  // timings are the renderer's), degradation only when asked.
  FrameSchedulerOptions so;
  so.rateHz = rate;
  so.mode = FrameClockMode::FrameClock;
  so.staleAfterS = 0.0;  // a recorded track is never stale
  so.fallbackPose = display.viewer.defaultHead;
  so.reuseUnchanged = false;
  so.degradation.enabled = args.flag("degrade");
  ManualFrameClock frameClock;
  // Frame k's head (and navigation) are decided before the frame runs: from the track at
  // t = k / rate, or in a cluster from rank 0's broadcast.
  HeadSample frameHead;
  double syncMs = 0.0, barrierMs = 0.0;
  // The scheduler's present puts sort-first tiles together and waits at the swap barrier, so rank
  // 0's frame time (and with --degrade its quality decisions, which every rank follows) includes
  // waiting for the slowest rank.
  FrameScheduler::PresentFn beforePresent = [&](const Frame& rendered, uint64_t n) {
    shownFrame = &plan.compose(n, rendered);
    if (cluster) barrierMs = cluster->swapBarrier(static_cast<int64_t>(n));
  };
  if (cluster) {
    if (so.degradation.enabled)
      so.agree = [&](FrameAgreement& a) {
        ClusterFrameState s;
        s.frame = static_cast<int64_t>(a.index);
        s.level = a.level;
        syncMs += cluster->sync->broadcast(s);
        a.level = s.level;
      };
  }
  FrameScheduler scheduler(renderer, [&](double) { return frameHead; }, beforePresent, so, &frameClock);
  NavigationTransform appliedNavigation;
  appliedNavigation.up = upVector(display.up);
  ClusterStatsLog rankStats;  // rank 0: per frame, per rank
  const double budgetMs = 1000.0 / rate;
  std::vector<double> frameMs;
  frameMs.reserve(frames);
  std::vector<long> late;
  long imagesWritten = 0;
  const bool progress = !args.flag("quiet") && isatty(STDERR_FILENO);

  std::ofstream csv;
  if (writer) {
    csv.open(out / "frames.csv");
    if (!csv) throw Error("cannot write " + (out / "frames.csv").string());
  }
  csv << "frame,t_s";
  const std::vector<Eye> eyes = display.viewer.eyes.eyes();
  if (cluster) {
    ClusterStatsLog::csvHeader(csv, cluster->size());
  } else {
    for (const WallConfig& w : ownDisplay.walls)
      for (Eye e : eyes) csv << "," << w.output << "_" << eyeName(e) << "_ms";
  }
  csv << ",total_ms,over_budget\n";

  std::fprintf(stderr, "cavern replay: %s (%zu walls x %zu eyes), scene %s (%u triangles), track %s; %ld frames at %g Hz -> %s\n",
               display.name.c_str(), display.walls.size(), eyes.size(), scene.source.c_str(), scene.primitiveCount(),
               source.track().file.c_str(), frames, rate, out.string().c_str());
  for (long k = 0; k < frames; ++k) {
    syncMs = 0.0;
    const double frameTime = so.startTime + double(k) / rate;  // the scheduler's frame clock
    const PoseSample p = source.sample(frameTime);
    frameHead = HeadSample{p.pose, p.valid, p.age};
    NavigationTransform navigation = appliedNavigation;
    if (navigationTrack)
      if (auto t = navigationTrack(static_cast<uint64_t>(k))) navigation.translation = t->translation, navigation.yaw = t->yaw,
                                                             navigation.scale = t->scale;
    if (cluster) {
      // Rank 0's pose and navigation for every rank.
      const ClusterDecision d = broadcastFrame(*cluster, k, frameTime, p.valid ? p.pose : display.viewer.defaultHead,
                                               navigation, syncMs);
      frameHead = HeadSample{d.head, true, p.age};
      navigation = d.navigation;
    }
    if (navigation.translation != appliedNavigation.translation || navigation.yaw != appliedNavigation.yaw ||
        navigation.scale != appliedNavigation.scale) {
      const Mat4d roomFromScene = navigation.roomFromScene();
      for (std::size_t i = 0; i < scene.instances.size(); ++i)
        scene.instances[i].roomFromModel = roomFromScene * sceneFromModel[i];
      renderer.sceneChanged(SceneChange{});
      appliedNavigation = navigation;
    }
    const FrameRecord& rec = scheduler.runFrame();
    const Frame& frame = *shownFrame;
    const double t = rec.displayTime;
    const auto presentStart = std::chrono::steady_clock::now();
    if (!noImages && (allImages || k % every == 0)) {
      for (const WallEyeView& v : frame.views) {
        const std::string name =
            frameName(k) + "_" + shownDisplay.walls[v.wall].output + "_" + std::string(eyeName(v.eye));
        writeColourPng(out / (name + ".png"), v.target);
        if (args.flag("view-manifests")) std::ofstream(out / (name + ".view")) << viewManifest(v.view);
        ++imagesWritten;
      }
    }
    const double presentMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - presentStart).count();
    if (cluster) {
      RankFrameStats st;
      st.frame = k;
      st.renderMs = rec.renderMs;
      st.presentMs = presentMs;
      st.barrierWaitMs = barrierMs;
      st.syncMs = syncMs;
      st.viewsRendered = rec.viewsRasterized;
      st.viewsSkipped = rec.viewsCleared + rec.viewsCopied;
      st.level = rec.level;
      rankStats.gather(*cluster, st);
      barrierMs = 0.0;
    }
    frameMs.push_back(rec.totalMs);
    const bool over = rec.missed;
    if (over) late.push_back(k);
    csv << k << "," << jsonNumber(t);
    if (cluster && writer) {
      rankStats.csvCells(csv, rankStats.frames() - 1);
    } else {
      for (double ms : rec.viewMs) csv << "," << formatFixed(ms, 4);
    }
    csv << "," << formatFixed(rec.totalMs, 4) << "," << (over ? 1 : 0) << "\n";
    if (k == contactFrame && writer) {
      std::vector<ContactSheetTile> tiles;
      for (const WallEyeView& v : frame.views)
        tiles.push_back({&v.target, shownDisplay.walls[v.wall].output + " / " + std::string(eyeName(v.eye)) +
                                        (v.view.visible ? "" : " (not visible)")});
      char title[160];
      std::snprintf(title, sizeof title, "cavern replay  %s  frame %ld  t = %.3f s", display.name.c_str(), k, t);
      writePng(out / "contact_sheet.png", makeContactSheet(tiles, static_cast<int>(eyes.size()), 320, title));
    }
    if (progress && (k % 10 == 0 || k == frames - 1))
      std::fprintf(stderr, "\r  frame %ld/%ld  t = %.2f s  %.1f ms/frame  late %zu   ", k + 1, frames, t,
                   rec.totalMs, late.size());
  }
  if (progress) std::fprintf(stderr, "\n");
  csv.close();
  if (!writer) return 0;  // rank 0 writes the run's figures

  char plotTitle[200];
  std::snprintf(plotTitle, sizeof plotTitle, "CAVERN REPLAY  %s  %ld FRAMES AT %g HZ", display.name.c_str(), frames, rate);
  if (args.flag("plot")) writeColourPng(out / "frame_times.png", plotFrameTimes(frameMs, budgetMs, plotTitle));
  const DegradationController& dg = scheduler.degradation();
  uint64_t degradedFrames = 0;
  for (size_t i = 1; i < dg.levels().size(); ++i) degradedFrames += dg.stats().framesAtLevel[i];

  const double p50 = percentile(frameMs, 50), p95 = percentile(frameMs, 95), p99 = percentile(frameMs, 99);
  const double maxMs = frameMs.empty() ? 0.0 : *std::max_element(frameMs.begin(), frameMs.end());
  const double share = frames ? static_cast<double>(late.size()) / frames : 0.0;
  std::ofstream js(out / "summary.json");
  js << "{\n  \"frames\": " << frames << ",\n  \"walls\": " << display.walls.size() << ",\n  \"eyes\": " << eyes.size()
     << ",\n  \"rate_hz\": " << jsonNumber(rate) << ",\n  \"budget_ms\": " << jsonNumber(budgetMs)
     << ",\n  \"frame_ms\": {\"p50\": " << jsonNumber(p50) << ", \"p95\": " << jsonNumber(p95)
     << ", \"p99\": " << jsonNumber(p99) << ", \"max\": " << jsonNumber(maxMs) << "},\n"
     << "  \"frames_over_budget\": " << late.size() << ",\n  \"share_over_budget\": " << jsonNumber(share)
     << ",\n  \"degrade\": " << (so.degradation.enabled ? "true" : "false")
     << ",\n  \"frames_degraded\": " << degradedFrames << ",\n  \"threads\": " << threads << ",\n  \"samples\": " << samples << ",\n  \"images_written\": " << imagesWritten
     << ",\n  \"display\": " << jsonQuote(display.file) << ",\n  \"track\": " << jsonQuote(source.track().file)
     << ",\n  \"scene\": " << jsonQuote(scene.source);
  if (cluster) {
    js << ",\n  ";
    rankStats.writeJson(js, *cluster);
  }
  js << "\n}\n";
  js.close();
  std::printf("%ld frames, %zu views each: frame time p50 %.2f ms, p95 %.2f ms, p99 %.2f ms, max %.2f ms\n", frames,
              scheduler.renderedFrame().views.size(), p50, p95, p99, maxMs);
  if (so.degradation.enabled)
    std::printf("degraded %llu of %ld frames (%llu steps down, %llu up)\n", static_cast<unsigned long long>(degradedFrames),
                frames, static_cast<unsigned long long>(dg.stats().stepsDown),
                static_cast<unsigned long long>(dg.stats().stepsUp));
  std::printf("%zu of %ld frames (%.1f %%) missed the %.2f ms budget of %g Hz%s\n", late.size(), frames, 100.0 * share,
              budgetMs, rate, late.empty() ? "" : " (see frames.csv, column over_budget)");
  std::printf("wrote %ld images, contact_sheet.png, frames.csv, summary.json%s to %s\n", imagesWritten,
              args.flag("plot") ? ", frame_times.png" : "", out.string().c_str());
  return 0;
}

}  // namespace cavern::cli
