// Clipping stage: triangles against the near plane and the guard band, in homogeneous space.
#pragma once

#include "PipelineTypes.h"

namespace cavern::raster {

// Room for the clipper's polygons: MAX_CLIPPED_VERTICES for a convex input, with slack for
// rounding that makes an almost-degenerate polygon cross a plane more than twice.
inline constexpr int CLIP_CAPACITY = 2 * MAX_CLIPPED_VERTICES;

// Clips the convex polygon poly[0..count) in place against every plane in planeMask (OutcodeBit
// bits of OUT_CLIP_MASK), in a fixed order, skipping planes that no vertex is outside of.
// Returns the new vertex count (< 3: nothing left). An edge crossing a plane is cut from the
// endpoint with the lexicographically smaller clip coordinates, so two triangles sharing the
// edge get bit-identical vertices (watertight snapping). Attributes are interpolated linearly
// in clip space (which is linear in the eye frame).
// poly must have room for CLIP_CAPACITY vertices.
int clipPolygon(ClipVertex* poly, int count, uint32_t planeMask, const ViewConstants& view) noexcept;

}  // namespace cavern::raster
