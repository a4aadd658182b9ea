// Scatter plots on log-log axes rendered into an Rgb8Image, text by OpenImageIO.
#include "PlotPng.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>

#include "cavern/present/ImageWriter.h"

namespace cavern::bench {

namespace {

const char* FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

void put(Rgb8Image& img, int x, int y, unsigned rgb) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  uint8_t* p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
  p[0] = (rgb >> 16) & 0xFF;
  p[1] = (rgb >> 8) & 0xFF;
  p[2] = rgb & 0xFF;
}

void line(Rgb8Image& img, int x0, int y0, int x1, int y1, unsigned rgb) {
  // Endpoints far outside the image (a value off the axes) are clamped just outside it.
  auto clampTo = [](int v, int n) { return std::clamp(v, -2, n + 2); };
  x0 = clampTo(x0, img.width);
  x1 = clampTo(x1, img.width);
  y0 = clampTo(y0, img.height);
  y1 = clampTo(y1, img.height);
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    put(img, x0, y0, rgb);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x0 += sx; }
    if (e2 <= dx) { err += dx; y0 += sy; }
  }
}

void disc(Rgb8Image& img, int cx, int cy, int r, unsigned rgb) {
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x)
      if (x * x + y * y <= r * r) put(img, cx + x, cy + y, rgb);
}

}  // namespace

void writeScatterPng(const std::filesystem::path& file, const PlotSpec& spec, const std::vector<PlotPoint>& points) {
  Rgb8Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 255);
  const int left = 90, right = spec.width - 30, top = 50, bottom = spec.height - 70;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PlotPoint& p : points) {
    if (!(p.x > 0) || !(p.y > 0)) continue;
    x0 = std::min(x0, std::log10(p.x));
    x1 = std::max(x1, std::log10(p.x));
    y0 = std::min(y0, std::log10(p.y));
    y1 = std::max(y1, std::log10(p.y));
  }
  if (x0 > x1) x0 = x1 = 0;  // no plottable point
  if (y0 > y1) y0 = y1 = 0;
  x0 = std::floor(x0 - 0.1); x1 = std::ceil(x1 + 0.1);
  y0 = std::floor(y0 - 0.1); y1 = std::ceil(y1 + 0.1);
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  auto toPixel = [](double v) { return static_cast<int>(std::clamp(std::round(v), -1e6, 1e6)); };
  auto sx = [&](double v) { return toPixel(left + (std::log10(v) - x0) / (x1 - x0) * (right - left)); };
  auto sy = [&](double v) { return toPixel(bottom - (std::log10(v) - y0) / (y1 - y0) * (bottom - top)); };
  for (double d = x0; d <= x1 + 1e-9; d += 1) {
    const int x = sx(std::pow(10.0, d));
    line(img, x, top, x, bottom, 0xDDDDDD);
  }
  for (double d = y0; d <= y1 + 1e-9; d += 1) {
    const int y = sy(std::pow(10.0, d));
    line(img, left, y, right, y, 0xDDDDDD);
  }
  line(img, left, bottom, right, bottom, 0x000000);
  line(img, left, top, left, bottom, 0x000000);
  for (const PlotPoint& p : points)
    if (p.x > 0 && p.y > 0) disc(img, sx(p.x), sy(p.y), p.highlight ? 7 : 5, p.rgb);

  OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::UINT8), img.rgb.data());
  const float black[3] = {0, 0, 0};
  const OIIO::cspan<float> ink(black, 3);
  OIIO::ImageBufAlgo::render_text(buf, left, 30, spec.title, 18, FONT, ink);
  OIIO::ImageBufAlgo::render_text(buf, (left + right) / 2 - 120, spec.height - 20, spec.xLabel, 15, FONT, ink);
  OIIO::ImageBufAlgo::render_text(buf, 8, top - 12, spec.yLabel, 15, FONT, ink);
  for (double d = x0; d <= x1 + 1e-9; d += 1)
    OIIO::ImageBufAlgo::render_text(buf, sx(std::pow(10.0, d)) - 14, bottom + 20, "1e" + std::to_string(int(d)), 13, FONT, ink);
  for (double d = y0; d <= y1 + 1e-9; d += 1)
    OIIO::ImageBufAlgo::render_text(buf, left - 50, sy(std::pow(10.0, d)) + 5, "1e" + std::to_string(int(d)), 13, FONT, ink);
  for (size_t i = 0; i < spec.legend.size(); ++i) {
    const int y = top + 18 + 20 * static_cast<int>(i);
    disc(img, right - 400, y - 5, 5, spec.legend[i].rgb);
  }
  for (const PlotPoint& p : points) {
    if (!(p.x > 0) || !(p.y > 0) || p.label.empty()) continue;
    const float c[3] = {((p.rgb >> 16) & 0xFF) / 255.0f * 0.7f, ((p.rgb >> 8) & 0xFF) / 255.0f * 0.7f, (p.rgb & 0xFF) / 255.0f * 0.7f};
    OIIO::ImageBufAlgo::render_text(buf, sx(p.x) + 10, sy(p.y) - 8, p.label, 13, FONT, OIIO::cspan<float>(c, 3));
  }
  for (size_t i = 0; i < spec.legend.size(); ++i)
    OIIO::ImageBufAlgo::render_text(buf, right - 388, top + 18 + 20 * static_cast<int>(i), spec.legend[i].label, 14, FONT, ink);
  writePng(file, img);
}

}  // namespace cavern::bench
