// Scan conversion: block traversal of set-up triangles, depth test, per-fragment writes.
#pragma once

#include "PipelineTypes.h"
#include "Setup.h"
#include "Shade.h"

namespace cavern::raster {

// Row-major viewport buffers (row 0 = top) the fragments go to; unused ones may be null.
struct FragmentBuffers {
  int width = 0;
  uint32_t* colour = nullptr;
  float* depth = nullptr;
  uint32_t* id = nullptr;
  uint32_t* count = nullptr;
  SurfaceSample* surface = nullptr;  // written only when non-null
};

// Adds 1 to count[] at every covered pixel centre in rect (no depth test). Returns the number.
uint64_t rasterizeCoverage(const SetupTriangle& triangle, const PixelRect& rect,
                           const FragmentBuffers& buffers) noexcept;

// Depth-tests (GREATER, reversed-Z) every covered pixel centre in rect; shades and writes colour,
// depth, id (and surface) where it passes. Returns the number of fragments shaded.
uint64_t rasterizeLit(const SetupTriangle& triangle, const PixelRect& rect,
                      const FragmentBuffers& buffers, const ShadeContext& shade) noexcept;

}  // namespace cavern::raster
