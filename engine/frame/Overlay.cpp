// The built-in 5x7 font (drawn for cavern, upper case, digits and punctuation) and the overlay box.
#include "cavern/frame/Overlay.h"

#include <algorithm>
#include <array>

namespace cavern {

namespace {

struct Glyph {
  char c;
  const char* rows[GLYPH_HEIGHT];  // '#' set, '.' clear, GLYPH_WIDTH wide
};

// clang-format off
constexpr Glyph GLYPHS[] = {
  {' ', {".....", ".....", ".....", ".....", ".....", ".....", "....."}},
  {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
  {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
  {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
  {'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
  {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
  {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
  {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
  {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
  {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
  {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
  {'A', {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
  {'B', {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."}},
  {'C', {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."}},
  {'D', {"###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."}},
  {'E', {"#####", "#....", "#....", "####.", "#....", "#....", "#####"}},
  {'F', {"#####", "#....", "#....", "####.", "#....", "#....", "#...."}},
  {'G', {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"}},
  {'H', {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
  {'I', {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
  {'J', {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
  {'K', {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"}},
  {'L', {"#....", "#....", "#....", "#....", "#....", "#....", "#####"}},
  {'M', {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"}},
  {'N', {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"}},
  {'O', {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
  {'P', {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
  {'Q', {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"}},
  {'R', {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"}},
  {'S', {".####", "#....", "#....", ".###.", "....#", "....#", "####."}},
  {'T', {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
  {'U', {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
  {'V', {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
  {'W', {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."}},
  {'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
  {'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
  {'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
  {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
  {',', {".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."}},
  {':', {".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."}},
  {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
  {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
  {'=', {".....", ".....", "#####", ".....", "#####", ".....", "....."}},
  {'/', {".....", "....#", "...#.", "..#..", ".#...", "#....", "....."}},
  {'%', {"##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##"}},
  {'>', {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."}},
  {'<', {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."}},
  {'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
  {')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
  {'_', {".....", ".....", ".....", ".....", ".....", ".....", "#####"}},
  {'#', {".#.#.", ".#.#.", "#####", ".#.#.", "#####", ".#.#.", ".#.#."}},
  {'*', {".....", "..#..", "#.#.#", ".###.", "#.#.#", "..#..", "....."}},
  {'!', {"..#..", "..#..", "..#..", "..#..", "..#..", ".....", "..#.."}},
  {'?', {".###.", "#...#", "....#", "...#.", "..#..", ".....", "..#.."}},
  {'\'', {"..#..", "..#..", ".#...", ".....", ".....", ".....", "....."}},
  {'|', {"..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
};
// clang-format on

// Row bits per character code (0..127), built once from GLYPHS.
struct FontTable {
  std::array<std::array<uint8_t, GLYPH_HEIGHT>, 128> rows{};
  std::array<bool, 128> present{};
  FontTable() {
    for (const Glyph& g : GLYPHS) {
      const auto c = static_cast<unsigned char>(g.c);
      present[c] = true;
      for (int r = 0; r < GLYPH_HEIGHT; ++r) {
        uint8_t bits = 0;
        for (int x = 0; x < GLYPH_WIDTH; ++x)
          if (g.rows[r][x] == '#') bits |= uint8_t(1u << (GLYPH_WIDTH - 1 - x));
        rows[c][size_t(r)] = bits;
      }
    }
  }
};

const FontTable& font() {
  static const FontTable table;
  return table;
}

unsigned char fold(char c) noexcept {
  unsigned char u = static_cast<unsigned char>(c);
  if (u >= 'a' && u <= 'z') u = static_cast<unsigned char>(u - 'a' + 'A');
  return u;
}

}  // namespace

bool hasGlyph(char c) noexcept {
  const unsigned char u = fold(c);
  return u < 128 && font().present[u];
}

uint8_t glyphRow(char c, int row) noexcept {
  if (row < 0 || row >= GLYPH_HEIGHT) return 0;
  unsigned char u = fold(c);
  if (u >= 128 || !font().present[u]) u = '?';
  return font().rows[u][size_t(row)];
}

int textWidth(std::string_view text, int scale) noexcept {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * GLYPH_ADVANCE - 1) * scale;
}

void fillRect(raster::Target& t, int x, int y, int w, int h, uint32_t rgba) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(t.width, x + w), y1 = std::min(t.height, y + h);
  if (x0 >= x1 || y0 >= y1 || t.colour.size() < size_t(t.width) * size_t(t.height)) return;
  for (int yy = y0; yy < y1; ++yy)
    std::fill(t.colour.begin() + (size_t(yy) * size_t(t.width) + size_t(x0)),
              t.colour.begin() + (size_t(yy) * size_t(t.width) + size_t(x1)), rgba);
}

void drawText(raster::Target& t, int x, int y, std::string_view text, uint32_t rgba, int scale) {
  scale = std::max(1, scale);
  for (size_t i = 0; i < text.size(); ++i) {
    const int gx = x + static_cast<int>(i) * GLYPH_ADVANCE * scale;
    for (int r = 0; r < GLYPH_HEIGHT; ++r) {
      const uint8_t bits = glyphRow(text[i], r);
      for (int c = 0; c < GLYPH_WIDTH; ++c)
        if (bits & (1u << (GLYPH_WIDTH - 1 - c))) fillRect(t, gx + c * scale, y + r * scale, scale, scale, rgba);
    }
  }
}

void drawOverlay(raster::Target& t, const std::vector<std::string>& lines) {
  if (lines.empty() || t.width <= 0 || t.height <= 0) return;
  const int cell = std::max(1, t.height / 200);  // 768 px: 3 px cells, 21 px tall letters
  const int lineH = (GLYPH_HEIGHT + 3) * cell;
  const int pad = 2 * cell;
  int w = 0;
  for (const std::string& l : lines) w = std::max(w, textWidth(l, cell));
  fillRect(t, 0, 0, w + 2 * pad, static_cast<int>(lines.size()) * lineH + pad, packRgba(0, 0, 0));
  int y = pad;
  for (const std::string& l : lines) {
    drawText(t, pad, y, l, packRgba(255, 230, 90), cell);
    y += lineH;
  }
}

}  // namespace cavern
