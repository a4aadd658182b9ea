// A small scatter-plot writer for benchmark results: log-log axes, labelled points, PNG output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cavern::bench {

struct PlotPoint {
  double x = 0, y = 0;  // data units (both axes logarithmic)
  std::string label;  // empty: no label (use the legend)
  unsigned rgb = 0xFFFFFF;
  bool highlight = false;  // drawn larger (e.g. the engine's default)
};

struct LegendEntry {
  std::string label;  // empty: no label (use the legend)
  unsigned rgb = 0;
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  int width = 900, height = 600;
  std::vector<LegendEntry> legend;  // drawn top right
};

// Draws the points on log10 axes with decade grid lines and labels; throws on write failure.
void writeScatterPng(const std::filesystem::path& file, const PlotSpec& spec, const std::vector<PlotPoint>& points);

}  // namespace cavern::bench
