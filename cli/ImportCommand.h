// `cavern import`: converts a site's display configuration (ParaView, VR Juggler, Vrui, SGCT, OpenCOVER, MinVR, Equalizer) to cavern JSON.
#pragma once

#include <string>
#include <vector>

namespace cavern::cli {

// cavern import FILE [--format F] [--units U] [--section NAME] [-o out.json]; returns the exit status.
int importCommand(const std::vector<std::string>& args);

}  // namespace cavern::cli
