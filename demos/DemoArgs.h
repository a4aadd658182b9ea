// Command-line options shared by the application demos (public API only): scene, tracker, wand, frames, output.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "cavern/app/AppRuntime.h"
#include "cavern/app/KeyScript.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/GltfLoader.h"
#include "cavern/trackers/LiveSourceFromConfig.h"
#include "cavern/trackers/TrackerSpec.h"

namespace demo {

inline const char* OPTIONS_HELP =
    "  --display FILE    display configuration (default: the demo's shipped one)\n"
    "  --scene FILE      a glTF scene (default: the demo's own content)\n"
    "  --tracker SPEC    head tracker (default: the simulated head; see `cavern run --help`)\n"
    "  --wand SPEC       wand body, e.g. dtrack:5000?body=2 (default: the head's gaze; G grabs)\n"
    "  --frames N        run N frames (default: until the window closes; headless: 1 s)\n"
    "  --headless        no windows; --save-frames writes the images to OUT/frames/\n"
    "  --out DIR         where frames.csv, summary.json, navigation.csv go\n"
    "  --keys SCRIPT     scripted keys for headless runs, e.g. \"I:0-20,G:5-9\"\n"
    "  --navigation FILE replay a navigation.csv instead of navigating\n"
    "  --frame-clock     frame k at t = k / rate (deterministic)\n"
    "  --cluster         spread the walls over `mpirun -np N` ranks (rank 0 owns the devices; see\n"
    "                    `cavern run --help`)\n";

// What the options name besides AppOptions' own fields.
struct Choices {
  std::string display, scene;
  std::optional<cavern::TrackerSpec> head;
  bool cluster = false;
};

// Fills `o` from argv; returns false (after printing why) on a bad option.
inline bool parse(int argc, char** argv, cavern::AppOptions& o, Choices& c, const char* usage) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf("%s%s", usage, OPTIONS_HELP);
      std::exit(0);
    } else if (a == "--display") {
      c.display = value();
    } else if (a == "--scene") {
      c.scene = value();
    } else if (a == "--tracker") {
      c.head = cavern::parseTrackerSpec(value());
    } else if (a == "--wand") {
      o.wand = cavern::parseTrackerSpec(value());
    } else if (a == "--frames") {
      o.frames = std::atol(value().c_str());
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--save-frames") {
      o.saveFrames = true;
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--keys") {
      o.script = cavern::parseKeyScript(value());
    } else if (a == "--navigation") {
      o.navigationTrack = cavern::readNavigationTrack(value());
    } else if (a == "--frame-clock") {
      o.frameClock = true;
    } else if (a == "--cluster") {
      c.cluster = true;
    } else {
      std::fprintf(stderr, "unknown option %s\n%s%s", a.c_str(), usage, OPTIONS_HELP);
      return false;
    }
  }
  return true;
}

// Loads the display, starts the cluster (--cluster) and opens the head tracker (on rank 0 only)
// with the display's tracking calibration and filters ("tracking").
inline void start(cavern::AppOptions& o, const Choices& c) {
  o.display = cavern::loadDisplayConfig(c.display);
  if (c.cluster) o.cluster = cavern::startClusterNode(o.display, cavern::ClusterNodeOptions{});
  if (!c.head || (o.cluster && !o.cluster->root())) return;
  cavern::TrackerOpenOptions to;
  to.live = cavern::liveSourceOptionsFrom(o.display.tracking, o.display.viewer.tracking, o.display.file, &o.display.notes);
  o.head = cavern::openTracker(*c.head, to);
  o.headTimesFromStart = c.head->kind == cavern::TrackerKind::Replay;
}

}  // namespace demo
