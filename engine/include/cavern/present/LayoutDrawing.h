// Draws a display configuration's walls and default viewer from above and in perspective, as one labelled image.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "cavern/display/DisplayConfig.h"
#include "cavern/present/ImageWriter.h"

namespace cavern {

// Image layout (pixels; row 0 is the top; pixel (i, j) covers [i, i+1) x [j, j+1)):
//   title band      rows [0, LAYOUT_TITLE_HEIGHT)
//   top view        columns [0, width/2),     rows [LAYOUT_TITLE_HEIGHT, LAYOUT_TITLE_HEIGHT + panelHeight)
//   perspective     columns [width/2, width), the same rows
//   legend          ceil(walls / LAYOUT_LEGEND_COLUMNS) rows of LAYOUT_LEGEND_ROW_HEIGHT, then LAYOUT_MARGIN
// so height = LAYOUT_TITLE_HEIGHT + panelHeight + rows * LAYOUT_LEGEND_ROW_HEIGHT + LAYOUT_MARGIN.
inline constexpr int LAYOUT_TITLE_HEIGHT = 56;
inline constexpr int LAYOUT_MARGIN = 40;           // pixels kept free inside each panel's border
inline constexpr int LAYOUT_LEGEND_ROW_HEIGHT = 24;
inline constexpr int LAYOUT_LEGEND_COLUMNS = 3;
// Smallest extent (metres) the top view fits, so a single small screen is not blown up.
inline constexpr double LAYOUT_MIN_EXTENT_M = 0.2;
// Room kept around the default head (metres) for its glyph: a head of radius LAYOUT_HEAD_RADIUS_M
// centred 0.8 LAYOUT_HEAD_RADIUS_M behind the eyes, drawn to scale, with the eyes and the gaze.
inline constexpr double LAYOUT_HEAD_CLEARANCE_M = 0.2;
inline constexpr double LAYOUT_HEAD_RADIUS_M = 0.09;

// Colours (8-bit sRGB). Walls take LAYOUT_PALETTE[index % size] in file order.
inline constexpr std::array<uint8_t, 3> LAYOUT_BACKGROUND = {248, 248, 248};
inline constexpr std::array<std::array<uint8_t, 3>, 10> LAYOUT_PALETTE = {{
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
    {140, 86, 75}, {227, 119, 194}, {23, 190, 207}, {188, 189, 34}, {96, 96, 96},
}};
// Wall quads are filled with their colour at this opacity; outlines are opaque.
// Blending, per channel: dst = round(dst + alpha * (src - dst)) (round half away from zero).
inline constexpr double LAYOUT_FILL_ALPHA = 0.35;
// Outline width in pixels; a pixel whose centre lies within (width - 1) / 2 of an outline is
// painted fully (antialiased beyond that), so an edge-on wall in the top view is a solid line.
inline constexpr double LAYOUT_OUTLINE_WIDTH_PX = 3.0;

struct LayoutDrawingOptions {
  int width = 1600;        // pixels, both panels side by side (at least 200)
  int panelHeight = 760;   // pixels (at least 200)
  bool text = true;        // title, captions, labels and legend (OpenImageIO + DejaVu Sans)
};

// The top view: orthographic along the config's up axis U, looking down.
//   Image right R = +x for up +-y or +-z, +y for up +-x; image down D = R x U
//   (so for y up: x to the right, +z down the image; for z up: x right, +y up the image).
//   Bounds, as (p.R, p.D): the wall corners (head-attached walls placed at the default head) and
//   the default head position +- LAYOUT_HEAD_CLEARANCE_M along R and along D (room for the head
//   glyph); each extent at least LAYOUT_MIN_EXTENT_M.
//   With panelWidth = width / 2 (integer division) and mid the bounds' centre:
//   scale = min((panelWidth - 2 LAYOUT_MARGIN) / extentR, (panelHeight - 2 LAYOUT_MARGIN) / extentD)
//   pixel = (panelWidth / 2.0 + scale (p.R - midR), LAYOUT_TITLE_HEIGHT + panelHeight / 2.0 + scale (p.D - midD))
//   in continuous pixel coordinates (the point lies in pixel (floor(x), floor(y))).
// Drawn in order: fills, lowest wall (centre . U) first; outlines of the walls facing up or down
// (|normal . U| > 0.5: floors, ceilings), then of the others (seen edge-on), each lowest top
// first; then the head; text last (wall names beside a wall seen edge-on, beside the centre of one seen face-on).
struct TopViewMapping {
  Vec3d imageRight{1, 0, 0};  // R, unit, room frame
  Vec3d imageDown{0, 0, 1};   // D, unit, room frame
  double scale = 1;           // pixels per metre
  Vec2d pixelOfMid{0.0};      // continuous pixel position of the bounds' centre
  Vec2d mid{0.0};             // (midR, midD), metres

  Vec2d pixel(const Vec3d& pRoom) const noexcept {
    return pixelOfMid + scale * (Vec2d(glm::dot(pRoom, imageRight), glm::dot(pRoom, imageDown)) - mid);
  }
};
TopViewMapping layoutTopView(const DisplayConfig& config, const LayoutDrawingOptions& opts = {});

// The wall colour for a wall index.
inline std::array<uint8_t, 3> layoutWallColour(std::size_t wallIndex) noexcept {
  return LAYOUT_PALETTE[wallIndex % LAYOUT_PALETTE.size()];
}

// Draws the layout: the top view (left) and a perspective view (right) from behind and above the
// default head, looking at the centre of the walls' bounds; translucent wall quads with opaque
// outlines and a mark at each lower-left corner, wall names, each wall's normal (perspective), the
// default head with its eyes and gaze direction, a scale bar and axes, the config's name and file
// as the title and a legend of the walls. Deterministic: the same config gives the same bytes.
Rgb8Image drawDisplayLayout(const DisplayConfig& config, const LayoutDrawingOptions& opts = {});

}  // namespace cavern
