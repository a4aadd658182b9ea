// Line plots on linear axes rendered into an Rgb8Image, text by OpenImageIO.
#include "LinePlot.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// A line of the given width (pixels), optionally dashed (8 on, 6 off along its length).
void line(Rgb8Image& img, double x0, double y0, double x1, double y1, unsigned rgb, int width = 1, bool dashed = false,
          double* phase = nullptr) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, int(std::ceil(len * 2)));
  double local = phase ? *phase : 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double s = double(i) / steps;
    const double along = local + s * len;
    if (dashed && std::fmod(along, 14.0) >= 8.0) continue;
    const int cx = int(std::lround(x0 + s * (x1 - x0))), cy = int(std::lround(y0 + s * (y1 - y0)));
    for (int dy = -(width - 1) / 2; dy <= width / 2; ++dy)
      for (int dx = -(width - 1) / 2; dx <= width / 2; ++dx) put(img, cx + dx, cy + dy, rgb);
  }
  if (phase) *phase = local + len;
}

double niceStep(double range) {
  const double raw = range / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

void writeLinePlotPng(const std::filesystem::path& file, const std::string& title, const std::vector<LinePanel>& panels,
                      int panelWidth, int height) {
  Rgb8Image img;
  img.width = panelWidth * int(std::max<std::size_t>(panels.size(), 1));
  img.height = height;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 255);
  struct Frame {
    int left, right, top, bottom;
    double xMax, yMax, xStep, yStep;
  };
  std::vector<Frame> frames;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    Frame f{int(p) * panelWidth + 80, int(p + 1) * panelWidth - 25, 80, height - 70, 0, 0, 1, 1};
    for (const PlotSeries& s : panels[p].series) {
      for (double x : s.x) f.xMax = std::max(f.xMax, x);
      for (double y : s.y) f.yMax = std::max(f.yMax, y);
    }
    if (!(f.xMax > 0)) f.xMax = 1;
    if (!(f.yMax > 0)) f.yMax = 1;
    f.xStep = niceStep(f.xMax);
    f.yStep = niceStep(f.yMax);
    f.xMax = std::ceil(f.xMax / f.xStep - 1e-9) * f.xStep;
    f.yMax = std::ceil(f.yMax / f.yStep - 1e-9) * f.yStep;
    auto sx = [&](double v) { return f.left + v / f.xMax * (f.right - f.left); };
    auto sy = [&](double v) { return f.bottom - v / f.yMax * (f.bottom - f.top); };
    for (double v = 0; v <= f.xMax + 1e-9; v += f.xStep) line(img, sx(v), f.top, sx(v), f.bottom, 0xE0E0E0);
    for (double v = 0; v <= f.yMax + 1e-9; v += f.yStep) line(img, f.left, sy(v), f.right, sy(v), 0xE0E0E0);
    line(img, f.left, f.bottom, f.right, f.bottom, 0x000000);
    line(img, f.left, f.top, f.left, f.bottom, 0x000000);
    for (const PlotSeries& s : panels[p].series) {
      double phase = 0;
      for (std::size_t i = 1; i < s.x.size() && i < s.y.size(); ++i)
        line(img, sx(s.x[i - 1]), sy(s.y[i - 1]), sx(s.x[i]), sy(s.y[i]), s.rgb, 2, s.dashed, &phase);
    }
    for (std::size_t i = 0; i < panels[p].series.size(); ++i) {
      const int y = f.top + 14 + 20 * int(i);
      line(img, f.left + 12, y - 5, f.left + 42, y - 5, panels[p].series[i].rgb, 2, panels[p].series[i].dashed);
    }
    frames.push_back(f);
  }
  OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::UINT8), img.rgb.data());
  const float black[3] = {0, 0, 0};
  const OIIO::cspan<float> ink(black, 3);
  OIIO::ImageBufAlgo::render_text(buf, 20, 28, title, 17, FONT, ink);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Frame& f = frames[p];
    auto sx = [&](double v) { return int(f.left + v / f.xMax * (f.right - f.left)); };
    auto sy = [&](double v) { return int(f.bottom - v / f.yMax * (f.bottom - f.top)); };
    OIIO::ImageBufAlgo::render_text(buf, f.left, 60, panels[p].title, 16, FONT, ink);
    OIIO::ImageBufAlgo::render_text(buf, (f.left + f.right) / 2 - 80, height - 22, panels[p].xLabel, 14, FONT, ink);
    OIIO::ImageBufAlgo::render_text(buf, f.left - 70, f.top - 8, panels[p].yLabel, 13, FONT, ink);
    for (double v = 0; v <= f.xMax + 1e-9; v += f.xStep)
      OIIO::ImageBufAlgo::render_text(buf, sx(v) - 8, f.bottom + 20, fmt(v), 13, FONT, ink);
    for (double v = 0; v <= f.yMax + 1e-9; v += f.yStep)
      OIIO::ImageBufAlgo::render_text(buf, f.left - 45, sy(v) + 5, fmt(v), 13, FONT, ink);
    for (std::size_t i = 0; i < panels[p].series.size(); ++i)
      OIIO::ImageBufAlgo::render_text(buf, f.left + 50, f.top + 14 + 20 * int(i), panels[p].series[i].label, 13, FONT, ink);
  }
  writePng(file, img);
}

}  // namespace cavern::bench
