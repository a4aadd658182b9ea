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
    "  --frame-clock     frame k at t = k / rate (deterministic)\n";

// Fills `o` from argv; returns false (after printing why) on a bad option.
inline bool parse(int argc, char** argv, cavern::AppOptions& o, std::string& display, std::string& scene,
                  std::optional<cavern::TrackerSpec>& head, const char* usage) {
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
      display = value();
    } else if (a == "--scene") {
      scene = value();
    } else if (a == "--tracker") {
      head = cavern::parseTrackerSpec(value());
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
    } else {
      std::fprintf(stderr, "unknown option %s\n%s%s", a.c_str(), usage, OPTIONS_HELP);
      return false;
    }
  }
  return true;
}

// Opens the head tracker with the display's tracking calibration and filters ("tracking").
inline void openHead(cavern::AppOptions& o, const std::optional<cavern::TrackerSpec>& spec) {
  if (!spec) return;
  cavern::TrackerOpenOptions to;
  to.live = cavern::liveSourceOptionsFrom(o.display.tracking, o.display.viewer.tracking, o.display.file, &o.display.notes);
  o.head = cavern::openTracker(*spec, to);
  o.headTimesFromStart = spec->kind == cavern::TrackerKind::Replay;
}

}  // namespace demo
