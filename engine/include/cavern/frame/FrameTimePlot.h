// The frame-time figure of a run: frame time per frame against the budget line, and their histogram.
#pragma once

#include <string>
#include <vector>

#include "cavern/raster/RasterTypes.h"

namespace cavern {

// An RGBA8 image (colour only, write with writeColourPng): the top panel draws each frame's time
// (ms) as a bar, red above `budgetMs`, with the budget as a dashed black line; the bottom panel is
// the histogram of the times (the budget marked). The axis ends at a round value above the 95th
// percentile and 1.5 budgets; frames beyond it are clipped (a black cap) and counted in a note. `title` across the top. Text is the
// built-in bitmap font (Overlay.h). Deterministic: the same input gives the same pixels.
raster::Target plotFrameTimes(const std::vector<double>& frameMs, double budgetMs, const std::string& title,
                              int width = 960, int height = 600);

}  // namespace cavern
