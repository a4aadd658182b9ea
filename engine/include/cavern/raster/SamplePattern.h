// Sample positions inside a pixel for 1, 4 and 16 samples (Direct3D 11's standard patterns).
#pragma once

#include <span>

#include "cavern/math/Types.h"

namespace cavern::raster {

// Offsets from the pixel centre in pixels (multiples of 1/16, so exact on the 1/256 sub-pixel
// grid): 1 sample at the centre; 4 on a rotated grid; 16 on D3D11's standard 16x pattern (each
// row and column of the 16x16 sub-grid used once in 4x, well spread in 16x). Sample 0 is the
// one whose depth and id Target keeps. Empty for an unsupported count.
std::span<const Vec2f> samplePattern(int samples) noexcept;

}  // namespace cavern::raster
