// Filtered sampling of linear RGBA float textures: nearest, bilinear and trilinear (mipmapped),
// with OpenGL's repeat, clamp-to-edge and mirrored-repeat wrapping.
#pragma once

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

// Conventions shared by every function here (OpenGL 4.6 section 8.14):
// - texel (i, j) of a level w x h has its centre at ((i + 0.5) / w, (j + 0.5) / h); v = 0 is
//   row 0 (the first row);
// - wrap modes are TextureView::wrapS / wrapT, applied per level. Legacy callers that set only
//   repeatS / repeatT: a wrap left at Repeat whose repeat flag is false is ClampToEdge (so
//   TextureViews sets both wraps and flags; a view with MirroredRepeat or ClampToEdge ignores the
//   flags);
// - mip levels: TextureView::levels[0..levelCount) when levels is set and levelCount > 1, else
//   level 0 (texels / width / height) alone; level 0 is always read from texels / width / height;
// - a NaN coordinate samples as 0; +-inf and huge ones are whole numbers (repeat and mirrored
//   read 0, clamp the nearer edge); a NaN or non-positive lod samples level 0.

// True when the texture can be sampled (texels present, positive size).
bool isUsable(const TextureView& texture) noexcept;

// Bilinear sample of level 0 at (u, v) with the texture's wrap modes.
Vec4f sampleBilinear(const TextureView& texture, float u, float v) noexcept;

}  // namespace cavern::raster

namespace cavern::raster {

// Level of detail lambda = log2(rho), rho = the larger length of the texel-space derivatives
// (d(u W, v H)/dx and /dy) of level 0 (OpenGL 4.6 section 8.14). -inf..+inf; not clamped.
float textureLod(const TextureView& texture, float dudx, float dvdx, float dudy, float dvdy) noexcept;

// The filtered sample at (u, v) with the texture's wrap modes: filter as given (the texture's
// own unless the view overrides it), lod from textureLod. Linear RGBA.
//   Nearest:   the texel containing (u, v) in level 0 (magnified and minified alike)
//   Bilinear:  bilinear in level 0
//   Trilinear: lod <= 0: bilinear in level 0 (magnification); lod >= last level q: bilinear in
//              level q; else bilinear in floor(lod) and floor(lod) + 1 blended by frac(lod)
//              (GL's LINEAR_MIPMAP_LINEAR). Without mip levels: bilinear in level 0.
Vec4f sampleTexture(const TextureView& texture, TextureFilter filter, float u, float v, float lod) noexcept;

}  // namespace cavern::raster
