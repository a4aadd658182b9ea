// `cavern render`: one frame for every wall and eye, with colour, depth and id AOVs.
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "Args.h"
#include "Commands.h"
#include "Resources.h"
#include "SceneArgs.h"
#include "cavern/base/Error.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/present/Aov.h"
#include "cavern/present/ImageWriter.h"

namespace cavern::cli {

namespace fs = std::filesystem;

namespace {

const char* HELP_HEAD =
    "usage: cavern render [--display FILE] [--scene FILE] [--head \"px py pz qw qx qy qz\"] [--out DIR]\n"
    "                     [--aov color,depth,id]\n"
    "\n"
    "Renders one frame for every wall and eye and writes, per wall and eye, to DIR:\n"
    "  <wall>_<eye>_color.png   8-bit sRGB colour\n"
    "  <wall>_<eye>_depth.exr   float32 channel Z: Euclidean distance from the eye in metres, +inf background\n"
    "  <wall>_<eye>_id.exr      uint32 channel id: primitive id (depth-first node order, then primitive,\n"
    "                           then triangle), 0xFFFFFFFF background\n"
    "Pixel (0,0) is the top-left pixel of the wall's image; pixel centres are at +0.5.\n"
    "\n"
    "  --display FILE   display configuration (default: the shipped display_configs/cave4.json)\n"
    "  --head POSE      head pose in the room frame, metres and quaternion w x y z (default: the config's)\n";
const char* HELP_TAIL =
    "  --out DIR        output folder (default: render_out), created if missing\n"
    "  --aov LIST       comma-separated subset of color,depth,id (default: all three)\n";

}  // namespace

int renderCommand(const std::vector<std::string>& argv) {
  const Args args = parseWithSceneOptions(argv, {"display", "head", "out", "aov"}, {"help"}, "render");
  if (args.flag("help")) {
    std::fputs(HELP_HEAD, stdout);
    std::fputs(SCENE_OPTIONS_HELP, stdout);
    std::fputs(HELP_TAIL, stdout);
    return 0;
  }

  std::set<std::string> aovs;
  {
    std::stringstream in(args.valueOr("aov", "color,depth,id"));
    std::string item;
    while (std::getline(in, item, ',')) {
      if (item != "color" && item != "depth" && item != "id")
        throw Error("cavern render: unknown AOV '" + item + "'; choose from color, depth, id");
      aovs.insert(item);
    }
    if (aovs.empty()) throw Error("cavern render: --aov needs at least one of color, depth, id");
  }
  const DisplayConfig display = loadDisplayOrDefault(args.value("display"));
  for (const std::string& n : display.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  const Scene scene = loadSceneFromArgs(args, display);
  const Pose head = args.value("head") ? parseHeadPose(*args.value("head")) : display.viewer.defaultHead;
  const fs::path out = args.valueOr("out", "render_out");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error("cannot create output folder " + out.string() + ": " + ec.message());

  FrameRenderer renderer(display, scene, FrameRendererOptions{2});
  Frame frame;
  renderer.render(head, frame);
  int files = 0;
  for (const WallEyeView& v : frame.views) {
    const WallConfig& w = display.walls[v.wall];
    const std::string stem = w.output + "_" + std::string(eyeName(v.eye));
    if (aovs.count("color")) {
      writeColourPng(out / (stem + "_color.png"), v.target);
      ++files;
    }
    if (aovs.count("depth")) {
      writeFloatExr(out / (stem + "_depth.exr"), v.target.width, v.target.height, eyeDistanceAov(v.view, v.target), "Z");
      ++files;
    }
    if (aovs.count("id")) {
      writeUintExr(out / (stem + "_id.exr"), v.target.width, v.target.height, v.target.id, "id");
      ++files;
    }
    std::printf("%-10s %-5s %s  %.2f ms  %llu triangles drawn\n", w.output.c_str(), std::string(eyeName(v.eye)).c_str(),
                v.view.visible ? "visible    " : "not visible", v.renderMs,
                static_cast<unsigned long long>(v.stats.trianglesRasterized));
  }
  std::printf("wrote %d files to %s (frame %.2f ms)\n", files, out.string().c_str(), frame.renderMs);
  return 0;
}

}  // namespace cavern::cli
