// Runs an Application: the frame loop, windows or headless images, tracker or simulated head, navigation, wand and the run's figures.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cavern/app/Application.h"
#include "cavern/cluster/ClusterNode.h"
#include "cavern/trackers/PoseSource.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern {

struct AppOptions {
  DisplayConfig display;               // loaded by the caller
  Scene scene;                         // loaded by the caller (placed in the room)
  std::unique_ptr<PoseSource> head;    // head tracker; null: the simulated head (keys, mouse)
  bool headTimesFromStart = false;     // the head source counts seconds from the run's start (replay)
  std::optional<TrackerSpec> wand;     // wand body (e.g. dtrack:5000?body=2); none: the head's gaze
  bool desktopWand = true;             // without a wand body: the head's gaze is the wand (ray drawn)
  std::string navigator;               // a SpaceMouse for 6-DoF navigation: a HID selector ("046d:c626",
                                       // "path:/dev/hidraw3"); empty: none
  long frames = -1;                    // < 0: until the windows close (headless: one second)
  double rateHz = 0.0;                 // 0: the display's rate
  bool headless = false;               // no windows (also when DISPLAY is unset)
  std::filesystem::path out = "run_out";
  bool saveFrames = false;             // headless: write the presented images to out/frames/
  bool writeReport = true;             // frames.csv, summary.json, frame_times.png in out
  int threads = 2;
  int samples = 1;
  bool degrade = true;
  bool overlay = false;
  bool quiet = false;
  bool frameClock = false;             // frame k at t = k / rate (deterministic; headless tests)
  std::string title = "cavern run";
  // Headless scripted input (tests, demos): keys held during frame k (empty: none).
  std::function<PresentInput(uint64_t frame)> script;
  // Navigation replay: when set, the transform of frame k comes from here instead of input.
  std::function<std::optional<NavigationTransform>(uint64_t frame)> navigationTrack;
  // Headless with saveFrames: also write <output>_<eye>_NNNNNN.view beside the images (the view's
  // eye and clip-from-room matrix in hexadecimal floats; the cluster determinism tests).
  bool viewManifests = false;
  // A cluster run (startClusterNode; null: one process). Rank 0 owns the head tracker (only its
  // `head` is used), wand, navigator device, keyboard and mouse, navigation and frame clock, and
  // writes the figures with every rank's; every rank renders and presents its own walls (its
  // windows only), runs the application on rank 0's inputs, and waits at a swap barrier before
  // each present. Quality levels are rank 0's (its frame time includes the barrier wait, so the
  // slowest rank degrades the cluster).
  std::shared_ptr<ClusterNode> cluster;
  // Walls rendered as sort-first tiles (one process; on a cluster the node's split applies): the
  // same images a cluster with this split shows, for any number of ranks.
  std::vector<WallSplitSpec> split;
};

// Keys: the simulated head as `cavern run --help` says (W/S/A/D, arrows, Q/E, C, Shift, Space,
// left-drag looks); navigation: I/K forward/back, right-drag turns (x) and travels (y),
// Minus/Plus zoom, Tab cycles fly / walk / orbit; G is the desktop wand's button; O toggles the
// overlay; F2 toggles the alignment patterns (as `cavern align` draws them); P cycles the stereo
// packing of every output, F3 swaps the eyes; Escape ends. Writes out/navigation.csv (the navigation transform per frame), which
// readNavigationTrack turns back into a navigationTrack. Returns the process exit status.
int runApplication(Application& app, AppOptions options);

// Reads a navigation.csv written by runApplication (throws InputError naming file and line).
std::function<std::optional<NavigationTransform>(uint64_t frame)> readNavigationTrack(const std::filesystem::path& file);

}  // namespace cavern
