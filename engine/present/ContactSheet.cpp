// Contact sheets: box-filtered tiles of every view of a frame, with labels drawn by OpenImageIO.
#include "cavern/present/ContactSheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace cavern {

namespace {

constexpr int LABEL_HEIGHT = 22;
constexpr int MARGIN = 6;
constexpr int TITLE_HEIGHT = 30;

std::string findFont() {
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf",
                        "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p;
  }
  return "DejaVuSans";  // let OpenImageIO search its font path
}

// Box-filters the target (sRGB bytes, averaged as bytes: a preview) into a tile of tw x th.
void pasteScaled(const raster::Target& t, Rgb8Image& dst, int x0, int y0, int tw, int th) {
  for (int y = 0; y < th; ++y) {
    const int sy0 = y * t.height / th, sy1 = std::max(sy0 + 1, (y + 1) * t.height / th);
    for (int x = 0; x < tw; ++x) {
      const int sx0 = x * t.width / tw, sx1 = std::max(sx0 + 1, (x + 1) * t.width / tw);
      uint32_t acc[3] = {0, 0, 0}, n = 0;
      for (int sy = sy0; sy < sy1; ++sy)
        for (int sx = sx0; sx < sx1; ++sx) {
          const uint32_t c = t.colour[static_cast<size_t>(sy) * t.width + sx];
          acc[0] += c & 0xFF;
          acc[1] += (c >> 8) & 0xFF;
          acc[2] += (c >> 16) & 0xFF;
          ++n;
        }
      uint8_t* p = &dst.rgb[(static_cast<size_t>(y0 + y) * dst.width + (x0 + x)) * 3];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>((acc[k] + n / 2) / n);
    }
  }
}

}  // namespace

Rgb8Image makeContactSheet(const std::vector<ContactSheetTile>& tiles, int columns, int tileWidth,
                           const std::string& title) {
  columns = std::max(1, columns);
  const int rows = static_cast<int>((tiles.size() + columns - 1) / columns);
  // Row height: the tallest tile of the row at tileWidth.
  std::vector<int> rowHeight(rows, 1);
  for (size_t i = 0; i < tiles.size(); ++i) {
    const raster::Target* t = tiles[i].target;
    if (!t || t->width <= 0) continue;
    const int th = std::max(1, static_cast<int>(std::lround(double(t->height) * tileWidth / t->width)));
    rowHeight[i / columns] = std::max(rowHeight[i / columns], th);
  }
  Rgb8Image img;
  img.width = MARGIN + columns * (tileWidth + MARGIN);
  img.height = TITLE_HEIGHT + MARGIN;
  for (int h : rowHeight) img.height += h + LABEL_HEIGHT + MARGIN;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 40);

  std::vector<int> rowTop(rows);
  int y = TITLE_HEIGHT + MARGIN;
  for (int r = 0; r < rows; ++r) {
    rowTop[r] = y;
    y += rowHeight[r] + LABEL_HEIGHT + MARGIN;
  }
  for (size_t i = 0; i < tiles.size(); ++i) {
    const raster::Target* t = tiles[i].target;
    if (!t || t->width <= 0 || t->colour.empty()) continue;
    const int th = std::max(1, static_cast<int>(std::lround(double(t->height) * tileWidth / t->width)));
    const int x0 = MARGIN + static_cast<int>(i % columns) * (tileWidth + MARGIN);
    pasteScaled(*t, img, x0, rowTop[i / columns], tileWidth, th);
  }

  // Labels and title through OpenImageIO's text renderer (FreeType, DejaVu from fonts-dejavu-core).
  OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec, img.rgb.data());
  const std::string font = findFont();
  const float white[3] = {1.0f, 1.0f, 1.0f};
  OIIO::ImageBufAlgo::render_text(buf, MARGIN, TITLE_HEIGHT - 8, title, 18, font, OIIO::cspan<float>(white, 3));
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int x0 = MARGIN + static_cast<int>(i % columns) * (tileWidth + MARGIN);
    const int yl = rowTop[i / columns] + rowHeight[i / columns] + LABEL_HEIGHT - 6;
    OIIO::ImageBufAlgo::render_text(buf, x0, yl, tiles[i].label, 15, font, OIIO::cspan<float>(white, 3));
  }
  return img;
}

}  // namespace cavern
