// Importers that read the display configurations existing CAVE software uses into cavern's display model.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "cavern/display/DisplayConfig.h"

namespace cavern {

// The configuration formats cavern reads. Every import keeps the source's axes (all seven are
// right-handed, so nothing is mirrored), converts lengths to metres only, and records the source's
// up axis, format and units in the DisplayConfig, so a head pose given in the site's own frame
// means the same thing in cavern.
enum class SiteFormat {
  Cavern,     // cavern's own JSON ("cavern_display" key)
  ParaView,   // .pvx: Machine LowerLeft / LowerRight / UpperRight
  VrJuggler,  // .jconf: surface_viewport corners
  Vrui,       // .cfg: screen sections (origin, horizontalAxis, verticalAxis, width, height)
  Sgct,       // .json: ProjectionPlane and PlanarProjection viewports
  OpenCover,  // .xml (COCONFIG): ScreenConfig Screen centre, size, h p r in mm
  MinVr,      // .minvr: TopLeft / TopRight / BottomLeft / BottomRight
  Equalizer,  // .eqc: wall bottom_left / bottom_right / top_left
};

struct ImportOptions {
  std::optional<SiteFormat> format;  // skip detection
  // Override the source's length unit ("m", "cm", "mm", "in", "ft"): corners, IPD and positions
  // are read as numbers in this unit, whatever the file declares or the format assumes.
  std::optional<std::string> units;
  // Which part of a file that holds several setups: the Vrui root section (default: the only
  // root section that has screens).
  std::optional<std::string> section;
  // Fourth-corner / right-angle tolerance in millimetres; default: 1 pixel at the wall's pitch.
  std::optional<double> cornerToleranceMm;
};

// "cavern", "paraview", "vrjuggler", "vrui", "sgct", "opencover", "minvr", "equalizer".
std::string siteFormatName(SiteFormat f);
// Accepts the names above and common aliases (pvx, jconf, cfg, covise, eqc), case-insensitive.
std::optional<SiteFormat> parseSiteFormat(std::string_view name);

// By extension first (.pvx .jconf .cfg .minvr .eqc), then by content (.json: "cavern_display"
// key = cavern, "nodes"/"masteraddress" = SGCT; .xml: root element COCONFIG / MinVR / pvx /
// configuration). Empty when neither tells.
std::optional<SiteFormat> detectSiteFormat(const std::filesystem::path& file, const std::string& text);

// Reads any of the seven site formats (or cavern's own JSON) into a validated DisplayConfig.
// Assumptions (units the format does not state, default resolutions, skipped parts) are listed
// in DisplayConfig::notes. Throws InputError naming the file, the line or element and the problem.
DisplayConfig importDisplayConfig(const std::filesystem::path& file, const ImportOptions& opts = {});
// The same from text in memory; `file` names it in messages and picks the format by extension.
DisplayConfig importDisplayConfigText(const std::string& text, const std::filesystem::path& file,
                                      const ImportOptions& opts = {});

// What --display uses: cavern's own JSON through loadDisplayConfig, anything else through the
// importers.
DisplayConfig loadAnyDisplayConfig(const std::filesystem::path& file, const ImportOptions& opts = {});

// Metres per unit for "m", "cm", "mm", "in", "ft" (and their long names); empty otherwise.
std::optional<double> metresPerUnit(std::string_view unit);

}  // namespace cavern
