// Resolve stage: tile buffers to the target (sample average in linear light, sRGB output), and
// the clear of tiles nothing covers.
#pragma once

#include "PipelineTypes.h"
#include "Rasterize.h"

namespace cavern::raster {

// Prepares the tile buffers for a tile that triangles cover: colour = clear, depth 0, no ids.
void clearTileBuffers(const ViewConstants& view, uint32_t clearColour, const PixelRect& rect, TileBuffers& buffers) noexcept;

// Writes the tile into the target: colour (resolved: the mean of the samples in linear light,
// sRGB-encoded), depth and id of sample 0 where the target has them, coverage counts.
void resolveTile(const ViewConstants& view, const PixelRect& rect, const TileBuffers& buffers, Target& target) noexcept;

// Writes a tile nothing covers straight into the target: clear colour, depth 0, no ids, zero counts.
void clearTargetTile(const ViewConstants& view, uint32_t clearColour, const PixelRect& rect, Target& target) noexcept;

}  // namespace cavern::raster
