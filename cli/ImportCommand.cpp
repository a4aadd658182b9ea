// `cavern import`: reads a site's display configuration, prints what was assumed, writes cavern display JSON.
#include "ImportCommand.h"

#include <cstdio>
#include <fstream>

#include "Args.h"
#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/DisplayImport.h"

namespace cavern::cli {

namespace {

const char* HELP =
    "usage: cavern import FILE [--format F] [--units U] [--section NAME] [--corner-tolerance-mm MM]\n"
    "                          [-o|--output OUT.json]\n"
    "\n"
    "Reads the screen geometry (and, where the file has them, pixel sizes, eye separation and stereo\n"
    "mode) of a display configuration written for other CAVE software and writes it as cavern display\n"
    "JSON (metres, every wall by its four corners) to OUT.json or standard output. What the source\n"
    "does not state (its length unit, pixel sizes, the viewer's position) is assumed and listed on\n"
    "standard error. The source's axes are kept (only lengths become metres) and its up axis is\n"
    "recorded, so a head pose in the site's own frame means the same in cavern; `--display FILE`\n"
    "accepts these files directly too.\n"
    "\n"
    "  FILE                    .pvx (ParaView), .jconf (VR Juggler), .cfg (Vrui), .json (SGCT or\n"
    "                          cavern), .xml (OpenCOVER/COVISE COCONFIG), .minvr (MinVR), .eqc (Equalizer)\n"
    "  --format F              skip detection: paraview, vrjuggler, vrui, sgct, opencover, minvr, equalizer\n"
    "  --units U               read the file's lengths as U (m, cm, mm, in, ft) whatever it declares\n"
    "  --section NAME          Vrui: the root section to read when the file holds several environments\n"
    "  --corner-tolerance-mm MM  accept corners up to MM off a rectangle (default: 1 pixel)\n"
    "  -o, --output OUT.json   write here instead of standard output\n";

}  // namespace

int importCommand(const std::vector<std::string>& argv) {
  // Args reads "--name"; give the short forms their long names.
  std::vector<std::string> args;
  for (size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "-o") args.push_back("--output");
    else if (argv[i] == "-h") args.push_back("--help");
    else args.push_back(argv[i]);
  }
  Args a(args, {"format", "units", "output", "section", "corner-tolerance-mm"}, {"help"}, "import");
  if (a.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  if (a.positional().empty()) throw Error("cavern import: give the file to import (see cavern import --help)");
  if (a.positional().size() > 1)
    throw Error("cavern import: one file at a time; unexpected '" + a.positional()[1] + "' (see cavern import --help)");
  const std::string file = a.positional()[0];

  ImportOptions opts;
  if (auto f = a.value("format")) {
    opts.format = parseSiteFormat(*f);
    if (!opts.format)
      throw Error("cavern import: --format '" + *f +
                  "' is not a known format; use paraview, vrjuggler, vrui, sgct, opencover, minvr or equalizer");
  }
  if (auto u = a.value("units")) {
    if (!metresPerUnit(*u)) throw Error("cavern import: --units '" + *u + "' is not a length unit; use m, cm, mm, in or ft");
    opts.units = *u;
  }
  opts.section = a.value("section");
  if (a.has("corner-tolerance-mm")) {
    const double t = a.number("corner-tolerance-mm", 0);
    if (!(t > 0)) throw Error("cavern import: --corner-tolerance-mm must be a positive number of millimetres");
    opts.cornerToleranceMm = t;
  }

  const DisplayConfig cfg = importDisplayConfig(file, opts);
  std::fprintf(stderr, "imported %s: %s, %zu walls, source unit %s (now metres), up %s\n", file.c_str(),
               cfg.sourceFormat.c_str(), cfg.walls.size(), cfg.sourceUnits.c_str(), upAxisName(cfg.up).c_str());
  for (const std::string& n : cfg.notes) std::fprintf(stderr, "note: %s\n", n.c_str());

  const std::string json = writeDisplayConfigJson(cfg);
  if (auto out = a.value("output")) {
    std::ofstream o(*out, std::ios::binary);
    if (!o) throw Error("cavern import: cannot write '" + *out + "' (check the folder exists and is writable)");
    o << json;
    o.close();
    if (!o) throw Error("cavern import: writing '" + *out + "' failed (disk full?)");
    std::fprintf(stderr, "wrote %s\n", out->c_str());
  } else {
    std::fputs(json.c_str(), stdout);
  }
  return 0;
}

}  // namespace cavern::cli
