// Transform stage: model-frame vertices to eye and clip frames (float), normals to the eye frame.
#pragma once

#include "PipelineTypes.h"

namespace cavern::raster {

// Computes the outcode bits of a clip-space position (in double, exactly as the clipper does).
uint32_t computeOutcode(const Vec4f& clip, const ViewConstants& view) noexcept;

// Transforms all vertexCount vertices of draw: eye = eyeFromModel * p, clip = clipFromEye * eye,
// applied separately in float. Returns false when any result (or normal, uv) is not finite.
// Vertices [first, first + count) only; out points at vertex 0's slot. Vertices inside every
// clip plane also get their snapped and unsnapped pixel positions (pixelFromClip).
bool transformVertices(const DrawItem& draw, const ViewConstants& view, uint32_t first, uint32_t count,
                       TransformedVertex* out) noexcept;

}  // namespace cavern::raster
