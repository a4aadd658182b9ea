// `cavern frustum`: prints the off-axis projection of every wall and eye for one head pose.
#include <cstdio>
#include <string>
#include <vector>

#include "Args.h"
#include "Commands.h"
#include "Resources.h"
#include "cavern/base/Error.h"
#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/display/Projection.h"

namespace cavern::cli {

namespace {

const char* HELP =
    "usage: cavern frustum [--display FILE] [--head \"px py pz qw qx qy qz\"] [--json]\n"
    "\n"
    "Prints, for every wall in file order and every eye, the generalized-perspective (Kooima)\n"
    "projection: eye position (room frame, metres), eyeFromRoom and clipFromEye (column-major),\n"
    "the frustum extents l r b t at the near plane, the near plane, and whether the wall is visible.\n"
    "Depth is reversed-Z in [0,1] with an infinite far plane.\n"
    "\n"
    "  --display FILE   display configuration (default: the shipped display_configs/cave4.json)\n"
    "  --head POSE      head pose in the room frame: position in metres, quaternion w x y z\n"
    "                   (default: the config's default head pose)\n"
    "  --json           machine-readable output, numbers with 17 significant digits\n";

std::string jsonArray(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (i) s += ", ";
    s += jsonNumber(v[i]);
  }
  return s + "]";
}

std::string jsonMatrix(const Mat4d& m) {
  double v[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) v[c * 4 + r] = m[c][r];
  return jsonArray(v, 16);
}

}  // namespace

int frustumCommand(const std::vector<std::string>& argv) {
  Args args(argv, {"display", "head"}, {"json", "help"}, "frustum");
  if (args.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  if (!args.positional().empty())
    throw Error("cavern frustum: unexpected argument '" + args.positional()[0] + "' (see cavern frustum --help)");
  const DisplayConfig cfg = loadDisplayOrDefault(args.value("display"));
  const Pose head = args.value("head") ? parseHeadPose(*args.value("head")) : cfg.viewer.defaultHead;
  const Viewer viewer{head, cfg.viewer.eyes};

  if (args.flag("json")) {
    std::string out = "{\"depth\": \"reversed-z, infinite far, [0,1]\", \"walls\": [";
    for (size_t w = 0; w < cfg.walls.size(); ++w) {
      const WallConfig& wall = cfg.walls[w];
      const Screen screen = cfg.screenInRoom(wall, head);
      out += (w ? ", " : "") + std::string("{\"name\": ") + jsonQuote(wall.name) + ", \"eyes\": [";
      bool first = true;
      for (Eye e : viewer.eyes.eyes()) {
        const Vec3d eye = viewer.eyeInRoom(e);
        const ViewSpec v = computeViewSpec(screen, eye, e, cfg.viewer.nearCap);
        const double pos[3] = {eye.x, eye.y, eye.z};
        out += first ? "" : ", ";
        first = false;
        out += "{\"eye\": \"" + std::string(eyeName(e)) + "\", \"position\": " + jsonArray(pos, 3) +
               ", \"eyeFromRoom\": " + jsonMatrix(v.eyeFromRoom) + ", \"clipFromEye\": " + jsonMatrix(v.clipFromEye) +
               ", \"l\": " + jsonNumber(v.left) + ", \"r\": " + jsonNumber(v.right) +
               ", \"b\": " + jsonNumber(v.bottom) + ", \"t\": " + jsonNumber(v.top) +
               ", \"near\": " + jsonNumber(v.nearPlane) + ", \"visible\": " + (v.visible ? "true" : "false") + "}";
      }
      out += "]}";
    }
    out += "]}\n";
    std::fputs(out.c_str(), stdout);
    return 0;
  }

  std::printf("display %s (%s), up %s, %zu walls; head at (%.4f, %.4f, %.4f) m, q = (%.5f, %.5f, %.5f, %.5f)\n",
              cfg.name.c_str(), cfg.file.c_str(), upAxisName(cfg.up).c_str(), cfg.walls.size(), head.position.x,
              head.position.y, head.position.z, head.orientation.w, head.orientation.x, head.orientation.y,
              head.orientation.z);
  std::printf("depth: reversed-z, infinite far, [0,1]; extents l r b t at the near plane (metres)\n\n");
  std::printf("%-14s %-5s %-7s %9s %10s %10s %10s %10s %9s   %s\n", "wall", "eye", "visible", "dist[m]", "l", "r", "b",
              "t", "near", "eye position [m]");
  for (const WallConfig& wall : cfg.walls) {
    const Screen screen = cfg.screenInRoom(wall, head);
    for (Eye e : viewer.eyes.eyes()) {
      const Vec3d eye = viewer.eyeInRoom(e);
      const ViewSpec v = computeViewSpec(screen, eye, e, cfg.viewer.nearCap);
      std::printf("%-14s %-5s %-7s %9.4f %10.6f %10.6f %10.6f %10.6f %9.6f   (%.4f, %.4f, %.4f)\n", wall.name.c_str(),
                  std::string(eyeName(e)).c_str(), v.visible ? "yes" : "no", v.distance, v.left, v.right, v.bottom,
                  v.top, v.nearPlane, eye.x, eye.y, eye.z);
    }
  }
  return 0;
}

}  // namespace cavern::cli
