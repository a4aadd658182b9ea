// The shared software rasterizer: renders draws into a target for one view (any wall, any eye).
#pragma once

#include <span>

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

class Rasterizer {
public:
  // Clears target (resizing it to the view) and renders every draw. Never throws; invalid draws
  // (null arrays, out-of-range indices, non-finite matrices) are skipped and counted.
  //
  // Per draw: bounding-sphere culling against the near and side planes of clipFromEye, then
  // eye = eyeFromModel * position and clip = clipFromEye * eye in float (never composed),
  // back-face culling (Lit mode, single-sided materials; DrawItem::mirrored flips the front
  // winding), homogeneous clipping against the near plane and the guard band, snapping to
  // SUBPIXEL_BITS, top-left fill rule, depth test GREATER on n/w (cleared to 0), Blinn-Phong.
  // In CoverageCount mode there is no depth test and no back-face culling: count[] += 1 per
  // covered pixel centre. A draw that is culled is not inspected for invalid indices or vertices.
  // stats, when given, is added to (not reset).
  void render(const View& view, std::span<const DrawItem> draws, Target& target, Stats* stats = nullptr);
};

}  // namespace cavern::raster
