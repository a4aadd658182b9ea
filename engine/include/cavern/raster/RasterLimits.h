// Every knob of the rasterizer in one place, with the reason for its value.
#pragma once

#include <cstdint>

namespace cavern::raster {

// Sub-pixel precision of snapped vertex positions: 8 bits (D3D11's 16.8, Vulkan Roadmap 2022).
// One step is 1/256 px; projection error must stay far below it (target 1e-3 px).
inline constexpr int SUBPIXEL_BITS = 8;
inline constexpr int32_t SUBPIXEL_ONE = 1 << SUBPIXEL_BITS;

// Guard band: after clipping, |x|, |y| <= GUARD_BAND_PX pixels around the viewport centre.
// Snapped coordinates then need 16 + 8 + 1 bits, edge-function products about 50 bits: int64
// edge set-up never overflows, whatever the vertices (even an eye 1e-5 m from the wall).
inline constexpr int32_t GUARD_BAND_PX = 32768;

// Largest viewport side accepted (must leave the guard band well outside it).
inline constexpr int32_t MAX_VIEWPORT_PX = 16384;

// Triangles are rasterized in square blocks of this many pixels; a block fully outside an edge
// is skipped with one test, a block fully inside skips the per-pixel edge tests.
inline constexpr int BLOCK_SIZE = 8;

// Tile size for binning and threading.
inline constexpr int TILE_SIZE = 64;

// Polygons after clipping against near + 4 guard planes: 3 + 5 vertices at most.
inline constexpr int MAX_CLIPPED_VERTICES = 8;

// Background value of the primitive-id buffer.
inline constexpr uint32_t NO_PRIMITIVE = 0xFFFFFFFFu;

}  // namespace cavern::raster
