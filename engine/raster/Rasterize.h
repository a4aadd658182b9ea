// Scan conversion inside one tile: block traversal, per-sample coverage, hierarchical and per-
// sample depth tests, shading of eight pixels at a time, alpha test and blending.
#pragma once

#include <vector>

#include "PipelineTypes.h"
#include "Setup.h"

namespace cavern::raster {

// One worker's tile-local buffers (a tile at a time). Sample s of local pixel i (row-major,
// TILE_SIZE wide) is at [s * TILE_PIXELS + i]. Each has LANES elements of slack at the end: a
// lane run that starts near a row's end reads (and writes back unchanged) past it.
struct TileBuffers {
  std::vector<float> depth;      // MAX_SAMPLES * TILE_PIXELS, reversed-Z, 0 = empty
  std::vector<uint32_t> colour;  // MAX_SAMPLES * TILE_PIXELS, sRGB-encoded RGBA8
  std::vector<uint32_t> id;      // TILE_PIXELS (sample 0)
  std::vector<uint32_t> count;   // MAX_SAMPLES * TILE_PIXELS (CoverageCount mode)
  // Per 8x8 block: a lower bound of every depth stored in the block (all samples). A triangle
  // whose nearest depth is not above it cannot pass the GREATER test anywhere in the block.
  float blockMin[TILE_BLOCKS] = {};

  TileBuffers();
};

// What a tile's rasterization writes besides the tile buffers, and what it counts.
struct TileContext {
  PixelRect rect;                  // the tile, in viewport pixels
  const ViewConstants* view = nullptr;
  TileBuffers* buffers = nullptr;
  SurfaceSample* surface = nullptr;  // target surface buffer (viewport-sized) or null
  uint64_t fragments = 0;
  uint64_t blocksOccluded = 0;
};

// Rasterizes the part of t inside the tile.
void rasterizeInTile(const TriangleRecord& t, const DrawState& draw, TileContext& tile) noexcept;

}  // namespace cavern::raster
