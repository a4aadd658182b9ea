// The shared software rasterizer: renders draws into a target for one view (any wall, any eye).
#pragma once

#include <span>

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

class Rasterizer {
public:
  // Clears target (resizing it to the view) and renders every draw. Never throws; invalid draws
  // (null arrays, out-of-range indices, non-finite matrices) are skipped and counted.
  void render(const View& view, std::span<const DrawItem> draws, Target& target, Stats* stats = nullptr);
};

}  // namespace cavern::raster
