// Renders one view many times with adjusted projections and averages in linear light: the
// 256-samples-per-pixel reference images of the quality benchmark.
#pragma once

#include <vector>

#include "ImageError.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"

namespace cavern::bench {

// One view of a scene at one pixel size, rendered through the public API only.
struct BenchView {
  const SceneDraws* scene = nullptr;
  ViewSpec spec;       // the view (eye, off-axis projection)
  int width = 0;       // pixels
  int height = 0;
};

// Renders `view` with clipFromEye replaced by ndcAdjust * clipFromEye (in double, before the
// draws are built, so every draw's clipFromModel sees it too), colour only, the given sample
// count and every texture's filter overridden. `draws` is scratch space.
void renderAdjusted(raster::Rasterizer& rasterizer, const BenchView& view, const Mat4d& ndcAdjust, int samples,
                    raster::TextureFilter filter, raster::Target& target, std::vector<raster::DrawItem>& draws,
                    raster::Stats* stats = nullptr);

// The reference by tiles: the view rendered at grid x its size in each direction, as grid^2
// tiles of width x height (each tile's projection zooms into 1/grid of the viewport in x and y),
// each at 16 samples with `filter`, and every grid x grid block of the fine image averaged in
// linear light into one pixel: 16 * grid^2 samples per pixel spread over exactly the pixel's
// square (a box filter, like the rasterizer's own resolve), and the level of detail of the
// finer image (textures are supersampled, not only pre-filtered at the pixel's footprint).
LinearImage renderTiledReference(raster::Rasterizer& rasterizer, const BenchView& view, int grid,
                                 raster::TextureFilter filter);

// The reference by shifts: grid^2 renders at 16 samples, the image shifted by sub-pixel offsets
// ((a + 0.5) / grid - 0.5 px for a = 0 .. grid-1 in x and y, a translation in NDC after
// clipFromEye), averaged in linear light. Every pixel's samples then cover its square widened by
// (grid-1)/grid px on each side: a tent-like filter about 1.75 px wide at grid 4, blurrier
// than any box-filtered image, and the texture level of detail stays the pixel's own. Kept to
// measure how far it is from the tiled reference.
LinearImage renderShiftedReference(raster::Rasterizer& rasterizer, const BenchView& view, int grid,
                                   raster::TextureFilter filter);

}  // namespace cavern::bench
