// Private: what every site-format importer shares: the raw description it fills, units, and finishing it into a validated DisplayConfig.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/base/Xml.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/DisplayImport.h"
#include "cavern/math/Types.h"
#include "cavern/math/UpAxis.h"

namespace cavern::import {

// When the source gives no pixel size: this many pixels along the wall's longer side, the other
// side by its aspect ratio (square pixels). Noted per wall.
inline constexpr int DEFAULT_LONG_SIDE_PX = 1920;

// One wall as the source describes it: corners in the source's units and axes.
struct RawWall {
  std::string name;
  std::string output;                 // empty: the wall's name
  Vec3d lowerLeft{0.0}, lowerRight{0.0}, upperLeft{0.0};  // source units, source frame
  std::optional<Vec3d> upperRight;    // when the source gives all four corners (then checked)
  std::optional<int> pixelWidth, pixelHeight;  // when the source states them
  bool headAttached = false;          // corners in the head frame (HMD-style)
  int line = 0;                       // 1-based line of the wall's definition
  std::string path;                   // element or section path, for messages
};

// A length unit as the source declares or implies it.
struct SourceUnit {
  double metresPerUnit = 1.0;
  std::string name = "m";   // "m", "cm", "mm", "in", "ft", or e.g. "1/2.5 m" for odd scales
  std::string how;          // how it was found: "declared by inchScale 1.0", "the format's unit", ...
  bool assumed = false;     // true when the file says nothing and this is the format's convention
};

// The whole display as the source describes it.
struct RawDisplay {
  std::string name;
  UpAxis up = UpAxis::PosY;
  std::string upHow;                     // how the up axis was found (for the note)
  SourceUnit unit;
  std::optional<double> ipd;             // source units
  std::string ipdHow;                    // where the IPD came from
  std::optional<bool> stereo;
  std::string stereoHow;
  std::optional<Vec3d> headPosition;     // default head position, source units and frame
  std::string headHow;
  Quatd headOrientation{1, 0, 0, 0};     // default head orientation in the source frame
  std::vector<RawWall> walls;
  std::vector<std::string> notes;
};

// Converts and validates: walls (in source units) scaled to metres, checked and repaired like
// cavern's own reader (degenerate, collinear, facing away, not a rectangle), resolutions filled or
// defaulted, viewer filled; every assumption lands in notes. `units` from ImportOptions overrides.
DisplayConfig finishImport(RawDisplay raw, SiteFormat format, const std::string& file, const ImportOptions& opts);

// The unit named by --units, or the source's own.
SourceUnit standardUnit(std::string_view name, const std::string& how, bool assumed);
// A unit given as "this many source units per metre" (Vrui's meterScale): a standard name when
// it is one to 1e-9, else a descriptive one.
SourceUnit unitFromScale(double metresPerUnit, const std::string& how, bool assumed);

// --- parsing helpers shared by the importers (all throw InputError with file and line) ---

// A finite double from the whole of `s` (surrounding spaces allowed); `what` names it in messages.
double parseNumber(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what);
// A positive integer (pixels).
int parsePositiveInt(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what);
// Numbers separated by spaces, commas or both, e.g. "-1.5 -1 -1.5" or "1,0,0".
std::vector<double> parseNumberList(std::string_view s, const std::string& file, int line, const std::string& path,
                                    const std::string& what);
// Exactly three numbers.
Vec3d parseVec3(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what);
// "true/false/on/off/yes/no/1/0", case-insensitive.
std::optional<bool> parseBool(std::string_view s);

std::string lower(std::string_view s);
std::string trim(std::string_view s);
// Reads a whole file; InputError when it cannot be opened.
std::string readTextFile(const std::filesystem::path& file);

// A required attribute of an XML element, else InputError naming the element and what to add.
const XmlAttribute& requireAttribute(const XmlElement& e, std::string_view name, const std::string& file,
                                     const std::string& hint);

// The per-format readers (one file each). They fill RawDisplay; finishImport does the rest.
RawDisplay readParaView(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readVrJuggler(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readVrui(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readSgct(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readOpenCover(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readMinVr(const std::string& text, const std::string& file, const ImportOptions& opts);
RawDisplay readEqualizer(const std::string& text, const std::string& file, const ImportOptions& opts);

// Unit quaternion rotating by `deg` degrees about a unit axis, exact at multiples of 90 degrees.
Quatd rotationDeg(const Vec3d& axis, double deg);
// Unit direction -> the nearest axis; `exact` tells whether it was axis-aligned to 1e-9.
UpAxis nearestUpAxis(const Vec3d& dir, bool& exact);
// The head orientation that looks along `forward` with `up` up (head: x right, y up, -z forward).
Quatd headLookingAlong(const Vec3d& forward, const Vec3d& up);

}  // namespace cavern::import
