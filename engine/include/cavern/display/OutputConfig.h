// The display's outputs: which windows (or monitors) show which walls, and how each is packed for stereo.
//
// THE "outputs" SECTION (optional, at the root of a cavern display file; absent: one window per
// wall, or one image per wall and eye when headless). Every field is optional unless it says so.
//
//   "outputs": {
//     "packing": "mono",              default stereo packing of every window (names below)
//     "fallback": "side_by_side_half",  default packing shown where a window's packing is not
//                                     offered by the driver (quad_buffer without a stereo visual);
//                                     any packing but quad_buffer
//     "vsync": true,                  default for every window: swap on vertical sync where the
//                                     driver offers it
//     "first_eye": "left",            default for every window: the eye on even screen rows
//                                     (row_interleaved), even screen columns (column_interleaved),
//                                     even x + y (checkerboard) and even frames (frame_sequential)
//     "windows": [                    required, at least one
//       {"name": "front",             required, unique, [A-Za-z0-9_-]+ (window title, image stem)
//        "walls": ["front"],          required, at least one: wall names, or objects
//                                     {"wall": "front", "viewport": [x, y, width, height]}:
//                                     where the wall's packed image goes in the window's canvas
//                                     (pixels, origin top-left, before flip and rotation). Without a
//                                     viewport, walls are laid out left to right, top-aligned, each
//                                     at its packed size (wall resolution; twice its width for
//                                     side_by_side, twice its height for top_bottom). Viewports
//                                     lie inside the canvas and do not overlap.
//        "fullscreen": false,         true: fullscreen on "monitor" (a missing monitor is an error
//                                     naming the monitors connected)
//        "monitor": "DP-1",           the monitor's name as the window system gives it (GLFW's
//                                     glfwGetMonitorName); fullscreen only; default: the primary
//        "position": [0, 0],          windowed: the window's top-left on the virtual screen
//                                     (screen pixels; default: where the window system puts it,
//                                     its actual position is what interleave parity counts from)
//        "size": [1024, 768],         the window's size on the screen (pixels, 1..16384); default:
//                                     the viewports' bounding box, turned by "rotation". The canvas
//                                     is this size, width and height exchanged for 90 and 270.
//        "flip_x": false,             mirror the canvas left-right (rear projection)
//        "flip_y": false,             mirror the canvas top-bottom (ceiling-mounted projectors)
//        "rotation": 0,               0, 90, 180 or 270 degrees clockwise, after the flips
//                                     (portrait panels: the canvas's top goes to the right at 90)
//        "packing": "...",            this window's packing (default: the section's)
//        "fallback": "...",           this window's fallback (default: the section's)
//        "first_eye": "left",         "left" or "right" (default: the section's)
//        "swap_eyes": false,          exchange the eyes (a reversed polarizer or emitter)
//        "vsync": true                (default: the section's)
//       }]
//   }
//
// Packings: "mono" (the wall's mono view; the left eye where the frame is stereo), "left",
// "right", "side_by_side" and "side_by_side_half" (left eye in the left half), "top_bottom" and
// "top_bottom_half" (left eye on top), "row_interleaved", "column_interleaved" (polarized
// panels; parity counted on the screen, not the window), "checkerboard" (DLP), "anaglyph_red_cyan",
// "anaglyph_dubois" (least-squares colour-optimized red-cyan), "frame_sequential" (one eye per
// frame, alternating: frame n shows first_eye for even n, so run the display rate at the panel's
// refresh, e.g. 120 Hz for 60 Hz per eye), "quad_buffer" (left and right back buffers where the
// driver offers a stereo visual; elsewhere the window's "fallback" is shown, with a note).
// Full and half differ in the default viewport only: each eye is resampled (nearest pixel) to its
// part of the viewport, so a half packing keeps every other column (row) of each eye.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cavern/display/ConfigSection.h"
#include "cavern/display/Eye.h"

namespace cavern {

struct DisplayConfig;

// A closed set of stereo packings (engine/present/StereoPacking.cpp implements each).
enum class StereoPacking : uint8_t {
  Mono, LeftOnly, RightOnly, SideBySide, SideBySideHalf, TopBottom, TopBottomHalf,
  RowInterleaved, ColumnInterleaved, Checkerboard, AnaglyphRedCyan, AnaglyphDubois,
  FrameSequential, QuadBuffer, Count
};

// The config name of a packing ("side_by_side_half") and back (nullopt for an unknown name).
std::string_view packingName(StereoPacking p) noexcept;
std::optional<StereoPacking> findPacking(std::string_view name) noexcept;
// Every packing's config name, in enum order (for messages and "did you mean").
const std::vector<std::string_view>& packingNames();

// One wall shown in a window: where its packed image goes in the window's canvas.
struct OutputViewport {
  std::string wall;        // the wall's name, as in the config
  int wallIndex = -1;      // index into DisplayConfig::walls (-1 until resolveOutputs)
  int x = 0, y = 0;        // canvas pixels, origin top-left
  int width = 0, height = 0;  // 0 until resolved: the wall's packed size
  bool viewportGiven = false;
  int line = 0;            // where the wall was named, for messages
};

// One window (or fullscreen monitor).
struct WindowOutput {
  std::string name;
  std::vector<OutputViewport> walls;
  bool fullscreen = false;
  std::string monitor;      // fullscreen: the monitor's name; empty: the primary monitor
  std::optional<std::pair<int, int>> position;  // windowed: top-left on the virtual screen, pixels
  int width = 0, height = 0;  // on the screen, pixels (0 until resolved)
  bool sizeGiven = false;
  bool flipX = false, flipY = false;
  int rotationDeg = 0;        // 0, 90, 180, 270, clockwise, applied after the flips
  StereoPacking packing = StereoPacking::Mono;
  StereoPacking fallback = StereoPacking::SideBySideHalf;
  Eye firstEye = Eye::Left;   // eye on even screen rows / columns / checker squares / frames
  bool swapEyes = false;
  bool vsync = true;
  int line = 0;               // where the window's object starts
  std::string path;           // its JSON pointer ("/outputs/windows/0")

  // The canvas: what the walls are drawn into, before flip and rotation.
  int canvasWidth() const noexcept { return rotationDeg % 180 == 0 ? width : height; }
  int canvasHeight() const noexcept { return rotationDeg % 180 == 0 ? height : width; }
};

// The root "outputs" section of a display config (absent: resolveOutputs gives one window, or one
// headless image, per wall).
struct OutputsConfig {
  bool given = false;        // the config had an "outputs" section
  bool resolved = false;     // wall names bound, viewports and sizes filled (resolveOutputs)
  std::vector<WindowOutput> windows;
};

// Reads the "outputs" section; throws InputError naming file, line and field on any error.
// Wall names are kept as written: resolveOutputs binds and checks them against the walls.
OutputsConfig readOutputsSection(const JsonValue& section, const ConfigSectionContext& where);

// Binds every window's walls to DisplayConfig::walls (unknown names: InputError with the wall
// names and the nearest one), fills default viewports and window sizes, and checks that viewports
// lie inside their canvas without overlapping. Idempotent. When cfg.outputs was not given, fills
// the default: one window per wall ("name" = the wall's output name) at the wall's resolution,
// laid out left to right, packing mono.
void resolveOutputs(DisplayConfig& cfg);
// The same, as a copy (for readers of a const config: presenters).
OutputsConfig resolvedOutputs(const DisplayConfig& cfg);

// The size a wall's image takes in a canvas under a packing (side_by_side: twice as wide,
// top_bottom: twice as high, everything else the wall's own size).
std::pair<int, int> packedSize(StereoPacking p, int wallWidth, int wallHeight) noexcept;

}  // namespace cavern
