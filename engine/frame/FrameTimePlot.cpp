// Draws frame_times.png: per-frame bars with the budget line, and the frame-time histogram.
#include "cavern/frame/FrameTimePlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cavern/frame/Overlay.h"

namespace cavern {

namespace {

const uint32_t BACKGROUND = packRgba(255, 255, 255);
const uint32_t AXIS = packRgba(40, 40, 40);
const uint32_t GRID = packRgba(225, 225, 225);
const uint32_t BAR = packRgba(60, 110, 200);
const uint32_t LATE = packRgba(215, 50, 40);
const uint32_t BUDGET = packRgba(0, 0, 0);
const uint32_t TEXT = packRgba(20, 20, 20);

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", v);
  return b;
}

// A "nice" axis maximum at or above v (1, 2 or 5 times a power of ten).
double niceCeil(double v) {
  if (!(v > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v) return m * p;
  return 10.0 * p;
}

struct Panel {
  int x0, y0, x1, y1;  // pixel box (y0 top)
};

void frame(raster::Target& t, const Panel& p) {
  fillRect(t, p.x0, p.y0, p.x1 - p.x0, 1, AXIS);
  fillRect(t, p.x0, p.y1, p.x1 - p.x0 + 1, 1, AXIS);
  fillRect(t, p.x0, p.y0, 1, p.y1 - p.y0, AXIS);
  fillRect(t, p.x1, p.y0, 1, p.y1 - p.y0, AXIS);
}

void dashedH(raster::Target& t, int x0, int x1, int y, uint32_t c) {
  for (int x = x0; x < x1; x += 10) fillRect(t, x, y - 1, std::min(6, x1 - x), 2, c);
}

}  // namespace

raster::Target plotFrameTimes(const std::vector<double>& frameMs, double budgetMs, const std::string& title, int width,
                              int height) {
  raster::Target t;
  t.width = std::max(200, width);
  t.height = std::max(200, height);
  t.colour.assign(size_t(t.width) * size_t(t.height), BACKGROUND);
  const int S = 2;  // font scale
  drawText(t, 12, 10, title, TEXT, S);

  // The axis ends above the 95th percentile (and 1.5 budgets): a few cold or stalled frames
  // must not flatten the rest. Frames above it are clipped, marked, and counted in the label.
  std::vector<double> finite;
  for (double v : frameMs)
    if (std::isfinite(v)) finite.push_back(v);
  std::sort(finite.begin(), finite.end());
  const double p95 = finite.empty() ? 0.0 : finite[std::min(finite.size() - 1, size_t(0.95 * double(finite.size())))];
  const double maxMs = finite.empty() ? 0.0 : finite.back();
  const double top = niceCeil(std::max({1.5 * budgetMs, 1.1 * p95, std::min(maxMs, 3.0 * budgetMs)}));
  const size_t clipped = static_cast<size_t>(finite.end() - std::upper_bound(finite.begin(), finite.end(), top));

  // Top panel: frame time per frame.
  const int left = 70, right = t.width - 20;
  const Panel a{left, 40, right, 40 + (t.height - 80) * 11 / 20};
  for (int k = 1; k <= 4; ++k) {
    const int y = a.y1 - (a.y1 - a.y0) * k / 4;
    fillRect(t, a.x0, y, a.x1 - a.x0, 1, GRID);
    const std::string l = label(top * k / 4);
    drawText(t, a.x0 - 8 - textWidth(l, 1), y - 3, l, TEXT, 1);
  }
  drawText(t, a.x0 - 8 - textWidth("0", 1), a.y1 - 3, "0", TEXT, 1);
  const auto yOf = [&](double ms) {
    return a.y1 - static_cast<int>(std::lround(std::clamp(ms / top, 0.0, 1.0) * (a.y1 - a.y0)));
  };
  const size_t n = frameMs.size();
  const int plotW = a.x1 - a.x0 - 1;
  for (size_t i = 0; i < n; ++i) {
    const double v = std::isfinite(frameMs[i]) ? frameMs[i] : 0.0;
    const int xa = a.x0 + 1 + static_cast<int>(int64_t(i) * plotW / int64_t(n));
    const int xb = std::max(xa + 1, a.x0 + 1 + static_cast<int>(int64_t(i + 1) * plotW / int64_t(n)));
    const int y = yOf(v);
    fillRect(t, xa, y, std::max(1, xb - xa - (xb - xa > 3 ? 1 : 0)), a.y1 - y, v > budgetMs ? LATE : BAR);
    if (v > top) fillRect(t, xa, a.y0 + 1, std::max(1, xb - xa - (xb - xa > 3 ? 1 : 0)), 4, AXIS);  // clipped
  }
  if (clipped > 0) {
    const std::string note = std::to_string(clipped) + " FRAMES ABOVE " + label(top) + " MS (CLIPPED, MAX " +
                             label(maxMs) + " MS)";
    drawText(t, a.x1 - textWidth(note, 1), a.y0 - 12, note, TEXT, 1);
  }
  dashedH(t, a.x0, a.x1, yOf(budgetMs), BUDGET);
  const std::string budgetLabel = "BUDGET " + label(budgetMs) + " MS";
  fillRect(t, a.x0 + 4, yOf(budgetMs) - 13, textWidth(budgetLabel, 1) + 4, 10, BACKGROUND);
  drawText(t, a.x0 + 6, yOf(budgetMs) - 12, budgetLabel, BUDGET, 1);
  frame(t, a);
  drawText(t, a.x0, a.y1 + 6, "FRAME 0", TEXT, 1);
  const std::string last = std::to_string(n ? n - 1 : 0);
  drawText(t, a.x1 - textWidth(last, 1), a.y1 + 6, last, TEXT, 1);
  drawText(t, 8, a.y0 - 12, "MS", TEXT, 1);

  // Bottom panel: histogram of frame times over [0, top); the last bin takes those above.
  const Panel b{left, a.y1 + 40, right, t.height - 30};
  const int bins = 40;
  std::vector<int> count(bins, 0);
  for (double v : frameMs) {
    if (!std::isfinite(v)) continue;
    const int k = std::clamp(static_cast<int>(v / top * bins), 0, bins - 1);
    ++count[size_t(k)];
  }
  const int most = std::max(1, *std::max_element(count.begin(), count.end()));
  const int binW = (b.x1 - b.x0 - 1) / bins;
  for (int k = 0; k < bins; ++k) {
    const int h = static_cast<int>(int64_t(count[size_t(k)]) * (b.y1 - b.y0 - 4) / most);
    const double lo = top * k / bins;
    fillRect(t, b.x0 + 1 + k * binW, b.y1 - h, std::max(1, binW - 1), h, lo >= budgetMs ? LATE : BAR);
  }
  const int xb = b.x0 + 1 + static_cast<int>(std::lround(std::clamp(budgetMs / top, 0.0, 1.0) * binW * bins));
  for (int y = b.y0; y < b.y1; y += 10) fillRect(t, xb - 1, y, 2, std::min(6, b.y1 - y), BUDGET);
  frame(t, b);
  for (int k = 0; k <= 4; ++k) {
    const std::string l = label(top * k / 4);
    const int x = b.x0 + binW * bins * k / 4;
    drawText(t, x - textWidth(l, 1) / 2, b.y1 + 6, l, TEXT, 1);
  }
  drawText(t, b.x1 - textWidth("FRAME TIME MS", 1), b.y0 - 12, "FRAME TIME MS", TEXT, 1);
  drawText(t, 8, b.y0 - 12, "FRAMES (MAX " + std::to_string(most) + ")", TEXT, 1);
  return t;
}

}  // namespace cavern
