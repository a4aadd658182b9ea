// Line plots on linear axes for the prediction benchmark: one or more panels side by side, PNG output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cavern::bench {

struct PlotSeries {
  std::string label;
  unsigned rgb = 0;
  bool dashed = false;
  std::vector<double> x, y;
};

struct LinePanel {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
};

// Panels of panelWidth x height pixels, left to right; axes from 0 to the data's maximum
// (rounded up to a nice step). Throws on write failure.
void writeLinePlotPng(const std::filesystem::path& file, const std::string& title, const std::vector<LinePanel>& panels,
                      int panelWidth = 700, int height = 560);

}  // namespace cavern::bench
