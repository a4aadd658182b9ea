// Culling stage: whole draws by bounding sphere against the frustum, triangles by facing.
#pragma once

#include "PipelineTypes.h"

namespace cavern::raster {

// The near, left, right, bottom and top planes of clipFromEye in the eye frame (unit normals
// pointing inside; no far plane): near w - z >= 0, left w + x >= 0, right w - x >= 0, ...
std::array<Vec4d, 5> frustumPlanesInEye(const Mat4d& clipFromEye) noexcept;

// True when the draw's bounding sphere (model frame, radius scaled by the largest axis scale of
// eyeFromModel) lies entirely outside one of the planes. A draw without bounds is never culled.
bool sphereOutsideFrustum(const DrawItem& draw, const std::array<Vec4d, 5>& eyePlanes) noexcept;

// det[x y w] of the three clip-space vertices (double): > 0 when the triangle winds counter-
// clockwise in NDC as seen from the eye, valid whatever the signs of w (the triangle's
// orientation relative to the eye, not to its projection).
double homogeneousOrientation(const Vec4f& a, const Vec4f& b, const Vec4f& c) noexcept;

// The sign a front face's snapped area has in pixel coordinates (y down): CCW in NDC is negative.
inline int frontScreenSign(bool mirrored) noexcept { return mirrored ? 1 : -1; }

}  // namespace cavern::raster
