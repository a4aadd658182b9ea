// The typed description of a display: walls, viewer and tracking calibration, parsed at the edge.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cavern/display/ClusterConfig.h"
#include "cavern/display/LensConfig.h"
#include "cavern/display/OutputConfig.h"
#include "cavern/display/Screen.h"
#include "cavern/display/TrackingConfig.h"
#include "cavern/display/Viewer.h"
#include "cavern/math/UpAxis.h"

namespace cavern {

// Where a value came from, for messages: file, 1-based line, JSON pointer (or element path).
struct SourceRef {
  std::string file;
  int line = 0;
  std::string path;
};

// What validation measured on one wall (all lengths in millimetres, pixels at the wall's pitch).
struct WallResiduals {
  double cornerAngleErrorDeg = 0;   // |90 - angle at lower-left|
  double cornerAngleErrorMm = 0;    // that angle error as displacement of the far corner
  std::optional<double> fourthCornerMm;  // |given upper-right - (lr + ul - ll)| when given
  std::optional<double> fourthCornerPx;
  double planarityMm = 0;           // distance of the given upper-right from the plane (0 if none)
  std::string repair;               // what repair was applied (e.g. "orthonormalized: up re-derived")
};

struct WallConfig {
  std::string name;         // unique within the config
  std::string output;       // output name (image file stem, window or node output)
  Screen screen;            // metres; room frame, or head frame when headAttached
  bool headAttached = false;  // HMD-style: screen fixed to the head, given in head coordinates
  int pixelWidth = 0;       // pixels across (along screen.right)
  int pixelHeight = 0;      // pixels up (along screen.up)
  std::optional<LensConfig> lens;  // HMD-style lens pre-warp ("lens"; head-attached walls)
  WallResiduals residuals;
  SourceRef source;

  double pixelPitchX() const noexcept { return screen.width / pixelWidth; }   // metres per pixel
  double pixelPitchY() const noexcept { return screen.height / pixelHeight; }
};

struct ViewerConfig {
  EyeModel eyes;                 // eye positions in head coordinates (metres), IPD applied
  TrackingCalibration tracking;  // tracker-to-room, sensor-to-head
  double nearCap = 0.05;         // n0, metres
  double rateHz = 90.0;          // display rate for this process
  Pose defaultHead;              // head pose used when none is given (room frame)
};

struct DisplayConfig {
  std::string file;              // the file it was read from ("<embedded>" for built-ins)
  std::string name;              // display name
  std::string sourceFormat = "cavern";  // "cavern", or the importer's format name
  std::string sourceUnits = "m"; // the units the source declared (or was assumed to have)
  UpAxis up = UpAxis::PosY;      // the room frame's up axis
  ViewerConfig viewer;
  std::vector<WallConfig> walls; // in file order
  OutputsConfig outputs;         // windows and stereo packing ("outputs"; absent: headless images)
  TrackingConfig tracking;       // filtering, prediction, staleness ("tracking"; absent: defaults)
  ClusterConfig cluster;         // which MPI rank renders which wall ("cluster"; absent: even spread)
  std::vector<std::string> notes;  // repairs and assumptions made while loading, for logs
  std::string description;       // the config's optional free-text description

  // The wall's screen in the room frame for the given head pose (head-attached walls move).
  Screen screenInRoom(const WallConfig& w, const Pose& roomFromHead) const noexcept {
    return w.headAttached ? w.screen.transformed(roomFromHead) : w.screen;
  }
};

struct LoadOptions {
  // Accept a fourth-corner residual up to this many millimetres; default: 1 pixel at the
  // wall's pitch, at most 1.5625 mm (1 px at the reference pitch of 1920 px across 3 m).
  std::optional<double> cornerToleranceMm;
};

// Reads cavern's own JSON display configuration. Throws InputError (file, line, JSON path,
// problem, residual and what would be right) on any error; nothing is rendered from a bad config.
DisplayConfig loadDisplayConfig(const std::filesystem::path& file, const LoadOptions& opts = {});
// The same from text already in memory; `name` is used as the file name in messages.
DisplayConfig parseDisplayConfig(const std::string& text, const std::string& name, const LoadOptions& opts = {});

// Writes `cfg` as cavern display JSON version 1: units "m", every wall by all four corners
// (upper_right = lower_right + upper_left - lower_left), eyes as positions (no "ipd"), numbers
// with 17 significant digits. parseDisplayConfig(writeDisplayConfigJson(c)) reproduces c's name,
// description, up axis, viewer and walls (names, outputs, pixels, attachment, screens) bit for
// bit; what describes the reading (file, notes, residuals, source, sourceUnits) is the new read's.
std::string writeDisplayConfigJson(const DisplayConfig& cfg);

}  // namespace cavern
