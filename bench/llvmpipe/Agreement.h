// Pixel agreement between two renderings of one view (cavern's Target and GL's read-back).
#pragma once

#include <cstdint>

#include "cavern/raster/RasterTypes.h"

namespace cavern::bench {

// Relative depth tolerance: |a - b| <= DEPTH_REL_TOL * max(a, b) on n/w. 1e-3 of n/w is 1e-3 of
// the eye distance (1 mm at 1 m): far above float interpolation error (~1e-6), far below the
// depth gaps between distinct surfaces in the bench scenes, so it flags wrong surfaces only.
inline constexpr double DEPTH_REL_TOL = 1e-3;
// Colour tolerance per channel (sRGB 8-bit codes) for the shading sanity figure.
inline constexpr int COLOUR_TOL = 8;

struct Agreement {
  uint64_t pixels = 0;
  uint64_t coverageAgrees = 0;  // both background (depth 0) or both covered
  uint64_t bothCovered = 0;
  uint64_t depthAgrees = 0;     // coverage agrees and, where both covered, depth within DEPTH_REL_TOL
  uint64_t colourAgrees = 0;    // both covered, depth agrees, every RGB channel within COLOUR_TOL
  uint64_t onlyCavern = 0;      // covered by cavern only
  uint64_t onlyGl = 0;          // covered by GL only
  double maxRelDepthDiff = 0.0; // largest |a - b| / max(a, b) among pixels whose depth agrees

  double coverageShare() const noexcept { return pixels ? double(coverageAgrees) / pixels : 0.0; }
  double depthShare() const noexcept { return pixels ? double(depthAgrees) / pixels : 0.0; }
  double colourShare() const noexcept { return bothCovered ? double(colourAgrees) / bothCovered : 0.0; }
};

// Adds the comparison of two same-sized targets (colour and depth, row 0 at the top) to `into`.
// A pixel is covered where its depth is > 0 (both renderers clear depth to 0).
void compareTargets(const raster::Target& cavern, const raster::Target& gl, Agreement& into);

}  // namespace cavern::bench
