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

namespace cavern::raster {

// Level of detail lambda = log2(rho), rho = the larger length of the texel-space derivatives
// (d(u W, v H)/dx and /dy) of level 0 (OpenGL 4.6 section 8.14). -inf..+inf; not clamped.
float textureLod(const TextureView& texture, float dudx, float dvdx, float dudy, float dvdy) noexcept;

// The filtered sample at (u, v) with the texture's wrap modes: filter as given (the texture's
// own unless the view overrides it), lod from textureLod. Linear RGBA.
Vec4f sampleTexture(const TextureView& texture, TextureFilter filter, float u, float v, float lod) noexcept;

}  // namespace cavern::raster
