// Scan conversion inside one tile: block traversal, per-sample coverage, hierarchical and per-
// sample depth tests, shading of eight pixels at a time, alpha test and blending.
#pragma once

#include <vector>

#include "PipelineTypes.h"
#include "Setup.h"

namespace cavern::raster {

// Floats in one triangle's shading record (seven blocks of eight lanes).
inline constexpr int SHADE_RECORD_FLOATS = 56;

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
  // Visibility buffer of the deferred path (one sample, opaque draws): per pixel the index of
  // the nearest triangle so far in visTriangles, or NO_VISIBLE (background, or colour final).
  std::vector<uint32_t> vis;  // TILE_PIXELS
  struct Deferred {
    const TriangleRecord* triangle;
    const DrawState* draw;
    uint32_t passed;  // pixels that passed its depth test (a bound on its visible ones)
  };
  std::vector<Deferred> visTriangles;
  std::vector<uint32_t> visStart, visFill;  // resolveVisibility: each list's start and end
  std::vector<uint32_t> visPixels;
  // Per deferred triangle with visible pixels: its shading constants in the tile (the
  // ShadeField layout of Rasterize.cpp), splat for its own groups of eight and read eight
  // triangles at a time by a transpose for the mixed batches.
  struct alignas(32) ShadeRecord {
    float f[SHADE_RECORD_FLOATS] = {};
  };
  std::vector<ShadeRecord> shadeRecords;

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

inline constexpr uint32_t NO_VISIBLE = 0xFFFFFFFFu;

// Rasterizes the part of t inside the tile. Opaque draws at one sample are deferred: their
// visible pixels are shaded by resolveVisibility.
void rasterizeInTile(const TriangleRecord& t, const DrawState& draw, TileContext& tile) noexcept;

// Shades every pixel whose nearest surface is a deferred triangle (once per pixel); call when
// the tile's last triangle is done (and before blending). Leaves the visibility buffer empty.
void resolveVisibility(TileContext& tile) noexcept;

}  // namespace cavern::raster
