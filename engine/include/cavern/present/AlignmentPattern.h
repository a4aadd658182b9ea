// Alignment test patterns drawn straight into each wall's and eye's image: a metric grid continuous across seams, labels, gaze and stereo markers.
//
// WHAT EACH IMAGE SHOWS (drawn per pixel, no rasterizer; 8-bit sRGB, alpha 255):
//   - background ALIGN_BACKGROUND;
//   - a metric grid ON THE WALL SURFACE in room coordinates (head coordinates for head-attached
//     walls): a line wherever a coordinate x, y or z is a multiple of gridSpacing metres (lines of
//     constant x in ALIGN_X_COLOUR, y in ALIGN_Y_COLOUR, z in ALIGN_Z_COLOUR; every majorEvery-th,
//     counted from 0, majorWidthPx wide, the others minorWidthPx). Lines are where the room
//     coordinate is, not where an eye sees it, so a line crossing a seam meets itself at the same
//     room point on both walls whatever the viewer: a misaligned projector shows as a break;
//   - the wall's outline, ALIGN_BORDER_WIDTH_PX wide in ALIGN_BORDER_COLOUR;
//   - the gaze marker: where the head's gaze ray (from the head origin along head -z) meets the
//     wall, a cross of arms gazeArmM and a ring of radius gazeRingM, ALIGN_GAZE_COLOUR;
//   - the stereo probe: the point probeDistanceM along the gaze from the head, as this image's eye
//     sees it on the wall (where the line from the eye through the point meets the wall plane), a
//     ring of radius probeRingM in ALIGN_LEFT_COLOUR or ALIGN_RIGHT_COLOUR. Fused with correct
//     IPD and eye order it floats at that distance; the two rings' separation on a wall at
//     distance D from the eyes is ipd |D - probe| / probe;
//   - the label "<WALL NAME> <EYE>" (upper case, e.g. "FRONT LEFT") in the 5x7 font below, white
//     (ALIGN_LABEL_COLOUR) on a black box, laid out by alignmentLabelLayout.
// Line coverage is antialiased: a pixel whose centre lies d pixels from a line of width w gets
// coverage clamp(w / 2 + 0.5 - d, 0, 1), blended dst + coverage (colour - dst) in sRGB8, rounded.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/raster/RasterTypes.h"

namespace cavern {

using AlignColour = std::array<uint8_t, 3>;  // 8-bit sRGB
inline constexpr AlignColour ALIGN_BACKGROUND = {20, 20, 24};
inline constexpr AlignColour ALIGN_X_COLOUR = {255, 70, 70};
inline constexpr AlignColour ALIGN_Y_COLOUR = {70, 255, 70};
inline constexpr AlignColour ALIGN_Z_COLOUR = {80, 140, 255};
inline constexpr AlignColour ALIGN_BORDER_COLOUR = {255, 220, 0};
inline constexpr AlignColour ALIGN_GAZE_COLOUR = {255, 0, 255};
inline constexpr AlignColour ALIGN_LEFT_COLOUR = {0, 255, 255};
inline constexpr AlignColour ALIGN_RIGHT_COLOUR = {255, 150, 0};
inline constexpr AlignColour ALIGN_LABEL_COLOUR = {255, 255, 255};
inline constexpr AlignColour ALIGN_LABEL_BOX = {0, 0, 0};
inline constexpr int ALIGN_BORDER_WIDTH_PX = 2;

struct AlignmentOptions {
  double gridSpacing = 0.1;     // metres between grid lines
  int majorEvery = 5;           // every 5th line (0.5 m) is major
  double minorWidthPx = 1.0;
  double majorWidthPx = 3.0;
  double gazeArmM = 0.08;       // metres, half the cross
  double gazeRingM = 0.05;      // metres
  double probeDistanceM = 1.0;  // metres along the gaze from the head
  double probeRingM = 0.03;     // metres
  double markerWidthPx = 3.0;   // cross and ring line width
  bool swapEyes = false;        // each eye's image carries the other eye's pattern (label, probe)
  bool drawGaze = true;         // the gaze marker
  bool drawProbe = true;        // the stereo probe ring
};

// One image to draw.
struct AlignmentView {
  Screen gridScreen;    // the wall in the frame its grid is drawn in (room; head frame if head-attached)
  Screen roomScreen;    // the wall in the room (gaze and probe are found there)
  int width = 0, height = 0;  // pixels
  std::string label;    // e.g. "FRONT LEFT"
  Vec3d eyeInRoom{0.0}; // the eye whose probe this image shows
  Eye eye = Eye::Left;  // which one (its probe colour)
  Pose roomFromHead;    // the head (gaze ray)
  double probeDistanceM = 1.0;
};

// Draws one pattern into `target` (resized to width x height; colour only).
void drawAlignmentPattern(const AlignmentView& view, const AlignmentOptions& opts, raster::Target& target);

// Fills frame.views like FrameRenderer (wall-major, then the eyes of `eyes`; view.view is the
// projection FrameRenderer would use) with patterns for the head pose. With opts.swapEyes the
// left-eye image carries the right eye's label and probe and vice versa.
void drawAlignmentFrame(const DisplayConfig& display, const EyeModel& eyes, const Pose& roomFromHead,
                        const AlignmentOptions& opts, Frame& frame);

// "<WALL NAME> <EYE>": the wall's name and the eye's name, upper case.
std::string alignmentLabel(const std::string& wallName, Eye eye);

// Continuous pixel coordinates (x right, y down, (0, 0) the top-left corner) of a point on the
// screen's plane, for a screen of width x height pixels.
Vec2d alignmentPixelOf(const Screen& s, int width, int height, const Vec3d& p) noexcept;
// Where the ray origin + t dir (t > 0) meets the screen's rectangle; nothing if it misses.
std::optional<Vec3d> alignmentRayHit(const Screen& s, const Vec3d& origin, const Vec3d& dir) noexcept;

// The label's 5x7 font: row 0 on top, bit 4 the leftmost column. Letters A-Z, digits, space and
// "-_.:=" (lower case is drawn upper case); anything else draws as '?'.
const std::array<uint8_t, 7>& alignmentGlyph(char c) noexcept;
// The characters the font has (for decoding), in one string.
inline constexpr const char* ALIGN_FONT_CHARS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 -_.:=?";

// Label layout: glyph i's 5x7 cell covers pixels [x + 6 scale i, x + 6 scale i + 5 scale) x
// [y, y + 7 scale), each font pixel a scale x scale block; the black box adds 2 scale on every side.
// scale = clamp(width / (12 (chars + 2)), 1, 6); the label is centred on (width / 2, 3 height / 4).
struct AlignmentLabelLayout {
  int x = 0, y = 0;  // top-left of glyph 0, pixels
  int scale = 1;
};
AlignmentLabelLayout alignmentLabelLayout(int width, int height, std::size_t chars) noexcept;

}  // namespace cavern
