// Bilinear sampling of linear RGBA float textures with repeat or clamp-to-edge wrapping.
#pragma once

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

// True when the texture can be sampled (texels present, positive size).
bool isUsable(const TextureView& texture) noexcept;

// Bilinear sample at (u, v): texel (i, j) has its centre at ((i + 0.5) / width, (j + 0.5) /
// height); v = 0 is row 0 (the first row). Non-finite coordinates sample at 0.
Vec4f sampleBilinear(const TextureView& texture, float u, float v) noexcept;

}  // namespace cavern::raster
