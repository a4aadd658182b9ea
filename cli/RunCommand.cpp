// `cavern run`: renders the display live at its rate with the freshest pose, presents it, and writes the run's figures.
#include "RunCommand.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Args.h"
#include "ClusterOptions.h"
#include "Resources.h"
#include "SceneArgs.h"
#include "cavern/app/AppRuntime.h"
#include "cavern/app/KeyScript.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/LiveSourceFromConfig.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern::cli {

namespace {

const char* HELP_HEAD =
    "usage: cavern run [--display FILE] [--scene FILE] [--tracker SPEC] [--frames N | --seconds S]\n"
    "                  [--out DIR] [--headless] [--rate HZ] [--threads N] [--samples 1|4|16]\n"
    "                  [--no-degrade] [--overlay] [--save-frames] [--wand SPEC|gaze] [--keys SCRIPT]\n"
    "                  [--navigation FILE] [--frame-clock] [--cluster ...]\n"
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
    "O toggles the overlay (frame time, misses, pose age, degradation), F2 the alignment patterns\n"
    "(cavern align's grid, labels and gaze marker), P the next stereo packing on every output, F3\n"
    "swaps the eyes. Navigation moves the scene:\n"
    "I/K fly forward/back, right-drag turns (x) and travels (y), Minus/Plus zoom, Tab cycles fly /\n"
    "walk (gravity on the floor) / orbit; a DTrack flystick (--wand) steers with its joystick.\n"
    "Escape or closing a window ends the run. Also writes navigation.csv (the navigation per frame;\n"
    "`cavern replay --navigation` and --navigation here replay it).\n"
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
    "  --wand SPEC      a tracked wand (e.g. dtrack:5000?body=2) drawn as a ray, picking what it\n"
    "                   points at; gaze: the head's gaze is the wand (G is its button)\n"
    "  --keys SCRIPT    scripted keys (headless tests): KEY:FROM-TO[,...], e.g. \"I:0-30,Tab:31\"\n"
    "  --navigation FILE  replay a navigation.csv instead of navigating\n"
    "  --navigator HID  a 3Dconnexion SpaceMouse for 6-DoF navigation (HID selector: 046d:c626,\n"
    "                   path:/dev/hidraw3, serial:S; see cavern trackers list): push to travel,\n"
    "                   twist to turn\n"
    "  --frame-clock    frame k at t = k / rate, nothing waits (deterministic headless runs, tests)\n"
    "  --quiet          no progress line\n";

// `cavern run` is the application runtime with no application of its own.
class NoApplication final : public Application {};

}  // namespace

int runCommand(const std::vector<std::string>& argv) {
  std::vector<std::string> values = {"display", "tracker", "frames", "seconds", "out", "rate", "threads",
                                     "samples", "wand", "keys", "navigation", "navigator"};
  std::vector<std::string> flags = {"help", "headless", "no-degrade", "overlay", "save-frames", "quiet", "frame-clock"};
  values.insert(values.end(), CLUSTER_VALUE_OPTIONS.begin(), CLUSTER_VALUE_OPTIONS.end());
  flags.insert(flags.end(), CLUSTER_FLAG_OPTIONS.begin(), CLUSTER_FLAG_OPTIONS.end());
  const Args args = parseWithSceneOptions(argv, values, flags, "run");
  if (args.flag("help")) {
    std::fputs(HELP_HEAD, stdout);
    std::fputs(SCENE_OPTIONS_HELP, stdout);
    std::fputs(HELP_TAIL, stdout);
    std::fputs(CLUSTER_OPTIONS_HELP, stdout);
    std::printf("\ntracker SPEC syntax:\n%s", trackerSpecHelp().c_str());
    return 0;
  }
  if (args.has("frames") && args.has("seconds")) throw Error("cavern run: give --frames or --seconds, not both");
  AppOptions o;
  o.threads = static_cast<int>(args.integer("threads", 2));
  if (o.threads < 0 || o.threads > 64) throw Error("cavern run: --threads must be in [0, 64]");
  o.samples = static_cast<int>(args.integer("samples", 1));
  if (o.samples != 1 && o.samples != 4 && o.samples != 16)
    throw Error("cavern run: --samples must be 1, 4 or 16, got " + std::to_string(o.samples));
  double seconds = 0.0;
  if (args.has("frames")) {
    o.frames = args.integer("frames", 0);
    if (o.frames < 1) throw Error("cavern run: --frames must be at least 1");
  } else if (args.has("seconds")) {
    seconds = args.number("seconds", 0.0);
    if (!(seconds > 0) || seconds > 86400) throw Error("cavern run: --seconds must be in (0, 86400]");
  }
  std::optional<TrackerSpec> trackerSpec;
  if (auto spec = args.value("tracker")) trackerSpec = parseTrackerSpec(*spec);
  if (auto wand = args.value("wand")) {
    if (*wand == "gaze") o.desktopWand = true;
    else o.wand = parseTrackerSpec(*wand);
  } else {
    o.desktopWand = false;  // no wand ray unless asked for
  }
  if (auto keys = args.value("keys")) o.script = parseKeyScript(*keys);
  if (auto nav = args.value("navigator")) o.navigator = *nav;
  if (auto nav = args.value("navigation")) o.navigationTrack = readNavigationTrack(*nav);

  // Arguments checked: load what the run needs.
  o.display = loadDisplayOrDefault(args.value("display"));
  for (const std::string& n : o.display.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  o.scene = loadSceneFromArgs(args, o.display);
  for (const std::string& n : o.scene.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  o.rateHz = args.number("rate", o.display.viewer.rateHz);
  if (!(o.rateHz > 0) || o.rateHz > 10000) throw Error("cavern run: --rate must be between 0 and 10000 Hz");
  if (seconds > 0) o.frames = std::max(1L, std::lround(seconds * o.rateHz));
  o.out = args.valueOr("out", "run_out");
  o.headless = args.flag("headless");
  o.saveFrames = args.flag("save-frames");
  o.overlay = args.flag("overlay");
  o.degrade = !args.flag("no-degrade");
  o.quiet = args.flag("quiet");
  o.frameClock = args.flag("frame-clock");
  o.viewManifests = args.flag("view-manifests");
  if (o.viewManifests && !(o.headless && o.saveFrames))
    throw Error("cavern run: --view-manifests needs --headless and --save-frames");
  // On a cluster, rank 0 alone opens the tracker (and the wand and navigator, in runApplication).
  o.cluster = startCluster(args, o.display, "cavern run");
  if (!o.cluster) o.split = splitFromArgs(args, o.display);
  if (trackerSpec && (!o.cluster || o.cluster->root())) {
    // The display's tracking calibration, filters and prediction ("tracking", viewer poses).
    TrackerOpenOptions to;
    to.live = liveSourceOptionsFrom(o.display.tracking, o.display.viewer.tracking, o.display.file, &o.display.notes);
    o.head = openTracker(*trackerSpec, to);
    o.headTimesFromStart = trackerSpec->kind == TrackerKind::Replay;
  }
  NoApplication none;
  return runApplication(none, std::move(o));
}

}  // namespace cavern::cli
