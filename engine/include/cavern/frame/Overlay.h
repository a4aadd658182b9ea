// Text drawn into rendered images: a built-in 5x7 bitmap font, and the frame loop's statistics overlay.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cavern/raster/RasterTypes.h"

namespace cavern {

inline constexpr int GLYPH_WIDTH = 5;    // font cells, before scaling
inline constexpr int GLYPH_HEIGHT = 7;
inline constexpr int GLYPH_ADVANCE = 6;  // cell plus one column of spacing

// Whether the font has a glyph for c (letters are drawn upper case; others draw as '?').
bool hasGlyph(char c) noexcept;
// The glyph's row bits (bit 4 = leftmost column) for row 0..6 (top first).
uint8_t glyphRow(char c, int row) noexcept;

// Width in pixels of `text` at the given pixel scale (cells of scale x scale pixels).
int textWidth(std::string_view text, int scale) noexcept;

// Draws `text` with its top-left at (x, y) in the target's colour buffer (RGBA8, R in the low
// byte), each font cell scale x scale pixels; clipped to the target.
void drawText(raster::Target& target, int x, int y, std::string_view text, uint32_t rgba, int scale);

// Fills a rectangle, clipped to the target.
void fillRect(raster::Target& target, int x, int y, int w, int h, uint32_t rgba);

// The overlay: `lines` at the top-left on a black box, font cells of max(1, height / 200) pixels.
void drawOverlay(raster::Target& target, const std::vector<std::string>& lines);

inline constexpr uint32_t packRgba(uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) noexcept {
  return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | uint32_t(a) << 24;
}

}  // namespace cavern
