// The cavern command: dispatches to the subcommands (frustum, replay, render).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "AlignCommand.h"
#include "CheckDisplayCommand.h"
#include "Commands.h"
#include "ImportCommand.h"
#include "RunCommand.h"
#include "RecordCommand.h"
#include "TrackersCommand.h"
#include "cavern/base/Error.h"

namespace {

void usage(std::FILE* out) {
  std::fprintf(out,
               "cavern: a stereoscopic, viewer-centred software renderer for CAVEs and tracked displays\n"
               "\n"
               "usage: cavern <command> [options]     (cavern <command> --help for its options)\n"
               "\n"
               "commands:\n"
               "  replay    render a recorded head track on every wall and eye (the main job)\n"
               "  run       the live frame loop: windows (or headless), tracker or simulated head, overlay\n"
               "  render    render one frame (colour, depth, id AOVs) for one head pose\n"
               "  frustum   print the per-wall, per-eye off-axis projection for one head pose\n"
               "  import    convert a site's display configuration (ParaView, VR Juggler, Vrui, SGCT,\n"
               "            OpenCOVER, MinVR, Equalizer) to cavern JSON\n"
               "  check-display  print a display's walls, seams and residuals and draw its layout (PNG)\n"
               "  align     alignment patterns on every output (grid across seams, labels, gaze); swap eyes, adjust IPD\n"
               "  trackers  list attached HID/USB tracker devices and the driver for each; watch one\n"
               "  record    record a live tracker (dtrack:, opentrack:, vrpn:) into a head-track file\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "frustum") return cavern::cli::frustumCommand(args);
    if (cmd == "replay") return cavern::cli::replayCommand(args);
    if (cmd == "run") return cavern::cli::runCommand(args);
    if (cmd == "render") return cavern::cli::renderCommand(args);
    if (cmd == "import") return cavern::cli::importCommand(args);
    if (cmd == "check-display") return cavern::cli::checkDisplayCommand(args);
    if (cmd == "align") return cavern::cli::alignCommand(args);
    if (cmd == "record") return cavern::cli::recordCommand(args);
    if (cmd == "trackers") return cavern::cli::trackersCommand(args);
    std::fprintf(stderr, "cavern: unknown command '%s'\n\n", cmd.c_str());
    usage(stderr);
    return 2;
  } catch (const cavern::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
