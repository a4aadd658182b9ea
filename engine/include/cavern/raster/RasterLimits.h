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

// Tile size for binning and threading: a tile's depth, colour, ids and visibility (128 x 128 x
// 4 B = 64 KB each at one sample) stay in L2 while its triangles are rasterized; 1024 x 768 is
// 8 x 6 tiles, 1280 x 1024 is 10 x 8, enough to balance two threads (more threads want 64).
// Fewer tiles per triangle means less per-(triangle, tile) work. Measured, 2 threads, idle
// 2-core EPYC (Zen 5), llvmpipe_compare --renderer cavern --frames 15, ms at 64 / 128 / 256:
// 2CylinderEngine 6.77 / 6.27 / 6.21, tori-10k 5.94 / 5.70 / 5.95, tori-100k 10.5 / 10.05 /
// 10.2, tori-1m 32.3 / 31.3 / 32.0, fill-32 10.5 / 10.5 / 11.0, CAVE frame 15.5 / 14.55 / 14.35.
inline constexpr int TILE_SIZE = 128;
inline constexpr int TILE_PIXELS = TILE_SIZE * TILE_SIZE;
inline constexpr int TILE_BLOCKS = (TILE_SIZE / BLOCK_SIZE) * (TILE_SIZE / BLOCK_SIZE);

// Most samples per pixel (the 16x pattern).
inline constexpr int MAX_SAMPLES = 16;

// Triangles per set-up/binning job: small enough that a view's binning spreads over threads,
// large enough that per-job costs (a counting sort over the view's tiles) stay below 5 %.
inline constexpr uint32_t CHUNK_TRIANGLES = 4096;

// Vertices per transform job (one draw's vertices are split into jobs of this size).
inline constexpr uint32_t TRANSFORM_JOB_VERTICES = 16384;

// A triangle whose bounding box spans at most this many pixels each way uses 32-bit lanes for
// its edge functions everywhere (|E| < 2 (extent * 256)^2 = 2^31 at 128 px); larger ones use them
// per 8x8 block when the block's edge values fit, else exact 64-bit arithmetic.
inline constexpr int SMALL_TRIANGLE_PX = 96;

// Polygons after clipping against near + 4 guard planes: 3 + 5 vertices at most.
inline constexpr int MAX_CLIPPED_VERTICES = 8;

// Background value of the primitive-id buffer.
inline constexpr uint32_t NO_PRIMITIVE = 0xFFFFFFFFu;

}  // namespace cavern::raster
