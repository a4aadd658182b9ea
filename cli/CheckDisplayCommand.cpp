// `cavern check-display FILE`: the walls, the angles and seams between them, the residuals, and a PNG of the layout.
#include "CheckDisplayCommand.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "Args.h"
#include "cavern/base/Error.h"
#include "cavern/display/DisplayAnalysis.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/DisplayImport.h"
#include "cavern/present/ImageWriter.h"
#include "cavern/present/LayoutDrawing.h"

namespace cavern::cli {

namespace {

const char* HELP =
    "usage: cavern check-display FILE [--out PNG] [--tolerance MM] [--format F] [--units U]\n"
    "\n"
    "Checks that a display configuration is what the site built: prints every wall, how the walls\n"
    "meet, the calibration residuals and the default viewer, and draws the layout from above and in\n"
    "perspective. FILE is cavern's JSON or any imported site format (ParaView .pvx, VR Juggler\n"
    ".jconf, Vrui .cfg, SGCT .json, OpenCOVER .xml, MinVR .minvr, Equalizer .eqc).\n"
    "\n"
    "  --out PNG        where to write the drawing (default: <config name>_layout.png here)\n"
    "  --tolerance MM   edges this close count as a seam (default 50 mm)\n"
    "  --format F       the file's format, skipping detection (see cavern import --help)\n"
    "  --units U        read the file's lengths in U (m, cm, mm, in, ft), whatever it declares\n"
    "\n"
    "Output (lengths in the room frame, or the head frame for head-attached walls):\n"
    "  display NAME (FILE): format F, units U, up AXIS, N walls\n"
    "  one block per wall, in file order:\n"
    "    wall NAME -> output OUT\n"
    "      size        W x H m\n"
    "      resolution  PX x PY px            (\"not given\" when the file has none)\n"
    "      pitch       X x Y mm per pixel\n"
    "      centre      (x, y, z) m, normal (x, y, z)   (the normal points towards the viewer)\n"
    "      residuals   corner angle E deg = E mm at the far corner; fourth corner D mm / P px\n"
    "                  (or \"not given\"); planarity Q mm; repair: R (or \"none\")\n"
    "      attached to room | head\n"
    "  adjacent walls: one line per pair that meets:\n"
    "    A | B   edges EA | EB   kind edge|corner   angle DEG   gap MM   seam LEN m   [remarks]\n"
    "    angle is the interior angle through the side the walls face: 90 for a CAVE wall-wall or\n"
    "    wall-floor corner, 180 for a flat tiling, 160 for a concave curve of 20 degree steps, above\n"
    "    180 for walls seen from outside. gap > 0 is a gap, < 0 an overlap, in mm (at a corner: how\n"
    "    far a wall runs past the ideal corner; between tiles: the distance between facing edges).\n"
    "    Remarks: \"faces disagree\" when one wall faces away from the other; \"step S mm\" for tiles\n"
    "    whose planes are offset.\n"
    "  coplanar groups: the walls of each flat tiling, its planarity (largest corner distance from\n"
    "    the common plane, mm) and the spread of the normals (deg)\n"
    "  notes: what loading repaired or assumed\n"
    "  viewer: the default head position (m) and orientation (quaternion w x y z), the gaze, both\n"
    "    eye positions in the room frame (m), the IPD (mm) and stereo or mono\n"
    "  wrote PNG\n"
    "\n"
    "Exits non-zero, saying what to fix, when FILE cannot be read or is not a valid configuration,\n"
    "or when the PNG cannot be written.\n";

// printf of one number; a negative zero after rounding ("-0.0000") loses its sign.
std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, std::isfinite(v) ? v : 0.0);
  std::string s = b;
  if (s.size() > 1 && s[0] == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string vec(const Vec3d& v, const char* f = "%.4f") {
  return "(" + fmt(f, v.x) + ", " + fmt(f, v.y) + ", " + fmt(f, v.z) + ")";
}

// A file name from the config's name: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string safeStem(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '-' || c == '_';
    s += ok ? c : '_';
  }
  return s.empty() || s == "." || s == ".." ? std::string("display") : s;
}

void printWall(const WallConfig& w, const WallReport& r) {
  std::printf("wall %s -> output %s\n", w.name.c_str(), w.output.empty() ? w.name.c_str() : w.output.c_str());
  std::printf("  size        %.4f x %.4f m\n", r.widthM, r.heightM);
  if (w.pixelWidth > 0 && w.pixelHeight > 0) {
    std::printf("  resolution  %d x %d px\n", w.pixelWidth, w.pixelHeight);
    std::printf("  pitch       %.4f x %.4f mm per pixel\n", r.pitchXMm, r.pitchYMm);
  } else {
    std::printf("  resolution  not given\n  pitch       not given\n");
  }
  std::printf("  centre      %s m, normal %s\n", vec(r.centre).c_str(), vec(r.normal).c_str());
  const WallResiduals& res = w.residuals;
  std::string fourth = "not given";
  if (res.fourthCornerMm)
    fourth = fmt("%.3f", *res.fourthCornerMm) + " mm" + (res.fourthCornerPx ? " / " + fmt("%.3f", *res.fourthCornerPx) + " px" : "");
  std::printf("  residuals   corner angle %.4f deg = %.3f mm at the far corner; fourth corner %s; planarity %.3f mm; "
              "repair: %s\n",
              res.cornerAngleErrorDeg, res.cornerAngleErrorMm, fourth.c_str(), res.planarityMm,
              res.repair.empty() ? "none" : res.repair.c_str());
  std::printf("  attached to %s\n", w.headAttached ? "head" : "room");
}

void printPairs(const DisplayConfig& cfg, const DisplayAnalysis& a, double toleranceMm) {
  std::printf("adjacent walls (interior angle: 90 = CAVE corner, 180 = flat tiling; gap > 0, overlap < 0; "
              "tolerance %.1f mm)\n",
              toleranceMm);
  if (a.pairs.empty()) {
    std::printf("  none: no two walls come within the tolerance of each other\n");
    return;
  }
  std::vector<std::string> names, edges;
  size_t nw = 4, ew = 5;
  for (const WallPairReport& p : a.pairs) {
    names.push_back(cfg.walls[p.first].name + " | " + cfg.walls[p.second].name);
    edges.push_back(p.kind == ContactKind::Edge
                        ? std::string(wallEdgeName(p.firstEdge)) + " | " + std::string(wallEdgeName(p.secondEdge))
                        : std::string("-"));
    nw = std::max(nw, names.back().size());
    ew = std::max(ew, edges.back().size());
  }
  std::printf("  %-*s  %-*s  %-6s  %10s  %10s  %8s\n", static_cast<int>(nw), "pair", static_cast<int>(ew), "edges",
              "kind", "angle[deg]", "gap[mm]", "seam[m]");
  for (size_t i = 0; i < a.pairs.size(); ++i) {
    const WallPairReport& p = a.pairs[i];
    std::string remarks;
    if (!p.facingConsistent) remarks += "  faces disagree (one wall faces away: check its corner order)";
    if (p.coplanar && std::abs(p.stepMm) >= 0.05) remarks += "  step " + fmt("%.2f", p.stepMm) + " mm";
    std::printf("  %-*s  %-*s  %-6s  %10s  %10s  %8s%s\n", static_cast<int>(nw), names[i].c_str(),
                static_cast<int>(ew), edges[i].c_str(), p.kind == ContactKind::Edge ? "edge" : "corner",
                fmt("%.3f", p.interiorAngleDeg).c_str(), fmt("%.3f", p.gapMm).c_str(), fmt("%.3f", p.seamLengthM).c_str(),
                remarks.c_str());
  }
}

}  // namespace

int checkDisplayCommand(const std::vector<std::string>& argv) {
  Args args(argv, {"out", "tolerance", "format", "units"}, {"help"}, "check-display");
  if (args.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  if (args.positional().empty())
    throw Error("cavern check-display: which display configuration? usage: cavern check-display FILE [--out PNG] "
                "(e.g. display_configs/cave4.json; see cavern check-display --help)");
  if (args.positional().size() > 1)
    throw Error("cavern check-display: one FILE only, got also '" + args.positional()[1] +
                "' (see cavern check-display --help)");
  const std::filesystem::path file = args.positional()[0];
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error("cavern check-display: cannot read '" + file.string() +
                "': no such file (give the path of a display configuration, e.g. display_configs/cave4.json)");

  AnalysisOptions aopts;
  const double toleranceMm = args.number("tolerance", ADJACENCY_TOLERANCE_M * 1000.0);
  if (!(toleranceMm >= 0))
    throw Error("cavern check-display: --tolerance must be a distance in millimetres >= 0, got " + fmt("%g", toleranceMm));
  aopts.adjacencyToleranceM = toleranceMm / 1000.0;

  ImportOptions iopts;
  if (auto f = args.value("format")) {
    iopts.format = parseSiteFormat(*f);
    if (!iopts.format)
      throw Error("cavern check-display: unknown --format '" + *f +
                  "'; use cavern, paraview, vrjuggler, vrui, sgct, opencover, minvr or equalizer");
  }
  if (auto u = args.value("units")) iopts.units = *u;
  const DisplayConfig cfg = loadAnyDisplayConfig(file, iopts);

  const std::filesystem::path out =
      args.value("out") ? std::filesystem::path(*args.value("out")) : std::filesystem::path(safeStem(cfg.name) + "_layout.png");

  if (const auto dir = out.parent_path(); !dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw Error("cavern check-display: cannot write " + out.string() + ": the folder " + dir.string() +
                " does not exist (create it, or give --out a path in an existing folder)");

  const DisplayAnalysis a = analyzeDisplay(cfg, aopts);
  std::printf("display %s (%s): format %s, units %s, up %s, %zu %s\n\n", cfg.name.c_str(), cfg.file.c_str(),
              cfg.sourceFormat.c_str(), cfg.sourceUnits.c_str(), upAxisName(cfg.up).c_str(), cfg.walls.size(),
              cfg.walls.size() == 1 ? "wall" : "walls");
  for (size_t i = 0; i < cfg.walls.size(); ++i) {
    printWall(cfg.walls[i], a.walls[i]);
    std::printf("\n");
  }
  printPairs(cfg, a, toleranceMm);
  std::printf("\ncoplanar groups (planarity: largest corner distance from the common plane)\n");
  if (a.coplanarGroups.empty()) std::printf("  none\n");
  for (const CoplanarGroup& g : a.coplanarGroups) {
    std::string names;
    for (size_t i : g.walls) names += (names.empty() ? "" : ", ") + cfg.walls[i].name;
    std::printf("  %s: planarity %.3f mm, normals within %.4f deg\n", names.c_str(), g.planarityMm, g.normalSpreadDeg);
  }
  if (!cfg.notes.empty()) {
    std::printf("\nnotes (from loading)\n");
    for (const std::string& n : cfg.notes) std::printf("  %s\n", n.c_str());
  }

  const Pose& head = cfg.viewer.defaultHead;
  const Viewer viewer{head, cfg.viewer.eyes};
  std::printf("\nviewer (default head, room frame)\n");
  std::printf("  head       position %s m, orientation (%.6f, %.6f, %.6f, %.6f) (w x y z), looking along %s\n",
              vec(head.position).c_str(), head.orientation.w, head.orientation.x, head.orientation.y,
              head.orientation.z, vec(head.transformVector(Vec3d(0, 0, -1))).c_str());
  std::printf("  left eye   %s m\n", vec(viewer.eyeInRoom(Eye::Left)).c_str());
  std::printf("  right eye  %s m\n", vec(viewer.eyeInRoom(Eye::Right)).c_str());
  std::printf("  IPD %.1f mm, %s\n", cfg.viewer.eyes.ipd() * 1000.0, cfg.viewer.eyes.stereo ? "stereo" : "mono");

  writePng(out, drawDisplayLayout(cfg));
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}

}  // namespace cavern::cli
