// `cavern align`: shows alignment patterns on every output, takes keys to swap eyes and adjust the IPD, and prints the adjusted values as config JSON.
#include "AlignCommand.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Args.h"
#include "Resources.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/present/AlignmentPattern.h"
#include "cavern/present/ImageWriter.h"
#include "cavern/present/LensDistortion.h"
#include "cavern/present/WindowPresenter.h"
#include "cavern/trackers/HeadTrack.h"

namespace cavern::cli {

namespace fs = std::filesystem;

namespace {

const char* HELP =
    "usage: cavern align [--display FILE] [--head POSE | --track FILE] [--out DIR] [--frames N]\n"
    "                    [--keys LIST] [--ipd-step MM] [--grid M] [--packing NAME]\n"
    "\n"
    "Shows a test pattern on every wall and eye: a metric grid drawn in room coordinates (lines of\n"
    "constant x red, y green, z blue, every 0.5 m thick), so a line crossing a seam must meet itself\n"
    "there; each wall's outline; the wall and eye as a label; a magenta cross where the head's gaze\n"
    "meets the wall; and a ring per eye (left cyan, right orange) where each eye sees a point 1 m\n"
    "along the gaze: with the right IPD and eye order the two rings fuse at that depth.\n"
    "Head-attached walls with a \"lens\" get their lens pre-warp, so their grid looks straight\n"
    "through the lens.\n"
    "\n"
    "Keys (in the windows, or scripted with --keys):\n"
    "  Tab        swap the eyes            (--keys name: tab)\n"
    "  + / -      IPD up / down one step   (plus, minus)\n"
    "  Up / Down  IPD up / down 0.1 mm     (up, down)\n"
    "  P          print the adjusted values as config JSON   (p)\n"
    "  Escape     quit                     (escape)\n"
    "On exit the adjusted values are printed as config JSON (stdout): \"viewer\" with \"ipd\" and the\n"
    "eye positions, and, when the eyes were swapped, \"outputs\" windows with \"swap_eyes\".\n"
    "\n"
    "  --display FILE  display configuration (default: the shipped display_configs/cave4.json)\n"
    "  --head POSE     head pose in the room, \"px py pz qw qx qy qz\" (default: the config's)\n"
    "  --track FILE    head track CSV: frame k uses the track at its start + k / rate\n"
    "  --out DIR       write images instead of opening windows: DIR/<output>_<eye>_<frame>.png, one\n"
    "                  per wall and eye, as each eye's output receives it (swapped: the left file\n"
    "                  shows the right eye's pattern); without --out, windows open, or images go to\n"
    "                  align_out when there is no window system\n"
    "  --frames N      frames to show (default: images 1 + the scripted keys; windows until Escape)\n"
    "  --keys LIST     comma-separated keys, one pressed after each frame (e.g. tab,plus,plus,p)\n"
    "  --ipd-step MM   the +/- step (default 1 mm)\n"
    "  --grid M        grid spacing in metres (default 0.1)\n"
    "  --packing NAME  windows: the stereo packing of every output (default: the config's)\n";

constexpr double MIN_IPD = 0.03, MAX_IPD = 0.09;  // metres: what +/- may reach

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec(const Vec3d& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

std::optional<Key> keyFromName(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (s == "tab") return Key::Tab;
  if (s == "plus" || s == "+") return Key::Plus;
  if (s == "minus" || s == "-") return Key::Minus;
  if (s == "up") return Key::Up;
  if (s == "down") return Key::Down;
  if (s == "p") return Key::P;
  if (s == "escape" || s == "esc") return Key::Escape;
  return std::nullopt;
}

std::vector<Key> parseKeys(const std::string& list) {
  std::vector<Key> keys;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) continue;
    const auto k = keyFromName(item);
    if (!k) throw Error("cavern align: unknown key '" + item + "' in --keys; use tab, plus, minus, up, down, p, escape");
    keys.push_back(*k);
  }
  return keys;
}

struct AlignState {
  EyeModel eyes;        // the eyes with the adjusted IPD
  bool swapEyes = false;
  double ipdStep = 0.001;
  bool quit = false;
  int prints = 0;
};

// The adjusted values in config JSON form.
std::string adjustedJson(const DisplayConfig& d, const AlignState& s) {
  std::string j = "{\n  \"viewer\": {\n    \"ipd\": " + num(s.eyes.ipd()) + ",\n    \"eyes\": {\"left\": " +
                  vec(s.eyes.leftEyeInHead) + ", \"right\": " + vec(s.eyes.rightEyeInHead) + "}\n  }";
  if (s.swapEyes) {
    const OutputsConfig outs = resolvedOutputs(d);
    j += ",\n  \"outputs\": {\n    \"windows\": [";
    for (size_t i = 0; i < outs.windows.size(); ++i)
      j += std::string(i ? "," : "") + "\n      {\"name\": " + jsonQuote(outs.windows[i].name) + ", \"swap_eyes\": " +
           (outs.windows[i].swapEyes ? "false" : "true") + "}";
    j += "\n    ]\n  }";
  }
  return j + "\n}\n";
}

void press(Key k, const DisplayConfig& d, AlignState& s, Presenter* presenter) {
  auto setIpd = [&](double ipd) {
    const double clamped = std::clamp(ipd, MIN_IPD, MAX_IPD);
    if (clamped != ipd)
      std::fprintf(stderr, "cavern align: IPD kept within %g..%g m\n", MIN_IPD, MAX_IPD);
    // Rounded to 0.01 mm so repeated steps print cleanly.
    s.eyes = s.eyes.withIpd(std::round(clamped * 1e5) / 1e5);
    std::fprintf(stderr, "cavern align: IPD %.2f mm\n", s.eyes.ipd() * 1000);
  };
  switch (k) {
    case Key::Tab:
      s.swapEyes = !s.swapEyes;
      if (presenter) presenter->setSwapEyes(s.swapEyes);
      std::fprintf(stderr, "cavern align: eyes %s\n", s.swapEyes ? "swapped" : "as configured");
      break;
    case Key::Plus: setIpd(s.eyes.ipd() + s.ipdStep); break;
    case Key::Minus: setIpd(s.eyes.ipd() - s.ipdStep); break;
    case Key::Up: setIpd(s.eyes.ipd() + 0.0001); break;
    case Key::Down: setIpd(s.eyes.ipd() - 0.0001); break;
    case Key::P:
      std::fputs(adjustedJson(d, s).c_str(), stdout);
      std::fflush(stdout);
      ++s.prints;
      break;
    case Key::Escape: s.quit = true; break;
    default: break;
  }
}

// Headless: one PNG per wall and eye, as that eye's output receives it (swapped: the other's).
void writeFrame(const DisplayConfig& d, const Frame& frame, bool swapEyes, const fs::path& out, long k) {
  for (const WallEyeView& v : frame.views) {
    const WallEyeView* shown = &v;
    if (swapEyes && v.eye != Eye::Mono)
      for (const WallEyeView& o : frame.views)
        if (o.wall == v.wall && o.eye != v.eye && o.eye != Eye::Mono) shown = &o;
    char name[32];
    std::snprintf(name, sizeof name, "_%06ld.png", k);
    writeColourPng(out / (d.walls[v.wall].output + "_" + std::string(eyeName(v.eye)) + name), shown->target);
  }
}

}  // namespace

int alignCommand(const std::vector<std::string>& argv) {
  const Args args(argv, {"display", "head", "track", "out", "frames", "keys", "ipd-step", "grid", "packing"}, {"help"}, "align");
  if (args.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  if (!args.positional().empty()) throw Error("cavern align: unexpected argument '" + args.positional()[0] + "' (see --help)");
  if (args.has("head") && args.has("track")) throw Error("cavern align: give --head or --track, not both");
  const DisplayConfig display = loadDisplayOrDefault(args.value("display"));
  for (const std::string& n : display.notes) std::fprintf(stderr, "note: %s\n", n.c_str());

  AlignState state;
  state.eyes = display.viewer.eyes;
  state.ipdStep = args.number("ipd-step", 1.0) / 1000.0;
  if (!(state.ipdStep > 0 && state.ipdStep <= 0.01)) throw Error("cavern align: --ipd-step must be in (0, 10] mm");
  AlignmentOptions pattern;
  pattern.gridSpacing = args.number("grid", 0.1);
  if (!(pattern.gridSpacing >= 0.01 && pattern.gridSpacing <= 10)) throw Error("cavern align: --grid must be 0.01..10 m");
  const std::vector<Key> keys = parseKeys(args.valueOr("keys", ""));
  std::optional<StereoPacking> packing;
  if (auto p = args.value("packing")) {
    packing = findPacking(*p);
    if (!packing) throw Error("cavern align: unknown packing '" + *p + "'");
  }

  std::optional<HeadTrack> track;
  if (auto t = args.value("track")) {
    track = loadHeadTrack(*t);
    if (track->up != display.up) track = track->withUp(display.up);
  }
  const Pose fixedHead = args.value("head") ? parseHeadPose(*args.value("head")) : display.viewer.defaultHead;

  // Windows unless --out; images where there is no window system.
  std::unique_ptr<Presenter> presenter;
  bool windows = false;
  if (!args.has("out")) {
    try {
      WindowPresenterOptions wo;
      wo.packing = packing;
      presenter = makeWindowPresenter(display, wo);
      windows = true;
    } catch (const Error& e) {
      std::fprintf(stderr, "cavern align: no windows (%s); writing images to align_out instead\n", e.what());
    }
  }
  fs::path out;
  if (!windows) {
    out = args.valueOr("out", "align_out");
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw Error("cannot create output folder " + out.string() + ": " + ec.message());
  }
  const long frames = args.integer("frames", windows ? -1 : long(keys.size()) + 1);
  if (frames == 0 || frames < -1) throw Error("cavern align: --frames must be at least 1");

  // Lenses of head-attached walls: the pattern goes through the pre-warp of the eye that sees it.
  std::vector<std::optional<LensWarp>> lenses(display.walls.size());
  for (size_t w = 0; w < display.walls.size(); ++w)
    if (display.walls[w].lens) lenses[w] = LensWarp::forWall(display.walls[w]);

  std::fprintf(stderr, "cavern align: %s (%zu walls), %s; IPD %.2f mm; Tab swaps the eyes, +/- and Up/Down adjust the IPD, P prints, Escape quits\n",
               display.name.c_str(), display.walls.size(),
               windows ? presenter->describe().c_str() : ("images in " + out.string()).c_str(), state.eyes.ipd() * 1000);
  Frame frame;
  raster::Target warped;
  Pose drawnHead;
  EyeModel drawnEyes;
  size_t nextKey = 0;
  for (long k = 0; frames < 0 || k < frames; ++k) {
    const Pose head = track ? track->poseAt(track->startTime() + double(k) / display.viewer.rateHz) : fixedHead;
    // Redrawn only when the head or the eyes changed (the swap is the presenter's, or writeFrame's).
    const bool same = k > 0 && head.position == drawnHead.position && head.orientation == drawnHead.orientation &&
                      state.eyes.leftEyeInHead == drawnEyes.leftEyeInHead && state.eyes.rightEyeInHead == drawnEyes.rightEyeInHead;
    if (!same) {
      drawAlignmentFrame(display, state.eyes, head, pattern, frame);
      for (WallEyeView& v : frame.views)
        if (lenses[v.wall] && v.eye == lenses[v.wall]->lens().eye) {
          lenses[v.wall]->apply(v.target, warped);
          std::swap(v.target.colour, warped.colour);
        }
      drawnHead = head;
      drawnEyes = state.eyes;
    }
    PresentInput in;
    if (windows) {
      presenter->present(frame, uint64_t(k));
      in = presenter->poll();
    } else {
      writeFrame(display, frame, state.swapEyes, out, k);
    }
    for (Key key : in.pressed) press(key, display, state, presenter.get());
    if (nextKey < keys.size()) press(keys[nextKey++], display, state, presenter.get());
    if (state.quit || in.closeRequested) break;
  }
  if (!windows) std::fprintf(stderr, "cavern align: images in %s\n", out.string().c_str());
  std::fputs(adjustedJson(display, state).c_str(), stdout);
  return 0;
}

}  // namespace cavern::cli
