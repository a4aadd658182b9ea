// Mip chains of linear-light RGBA float textures: area-averaged levels down to 1x1, any size.
#pragma once

#include <vector>

#include "cavern/scene/Scene.h"

namespace cavern {

// Size of mip level `level` of an image `size` texels wide: max(1, floor(size / 2^level)) (the
// OpenGL rule, so non-power-of-two sizes halve by flooring). level >= 0, size >= 1.
int mipSize(int size, int level) noexcept;

// Levels in the full chain including level 0: floor(log2(max(width, height))) + 1; 0 when a size
// is not positive.
int mipLevelCount(int width, int height) noexcept;

// Level k+1 from level k (width x height, RGBA floats, linear light): each destination texel is
// the mean of the source image over the destination texel's footprint, the source taken as
// constant over each texel (an exact box filter). Even sizes give the 2x2 average; an odd size
// 2m+1 halved to m gives footprints of 2 + 1/m source texels, i.e. 3 taps with weights
// proportional to their overlap (5 -> 2: 0.4, 0.4, 0.2 | 0.2, 0.4, 0.4). Separable; every
// source texel carries the same total weight, so each level keeps the mean of the one above and
// the last (1x1) level is the mean of level 0. All four channels are averaged alike (straight
// alpha, as glTF's texel values are). Averaging in linear light makes minification sRGB-correct:
// a black/white checker becomes linear 0.5, which encodes to sRGB 188 (not 128).
Texture::Level downsample(const float* texels, int width, int height);

// Levels 1..n below a width x height image (n = mipLevelCount - 1; none for 1x1), each made by
// downsample() from the previous one.
std::vector<Texture::Level> buildMipChain(const float* texels, int width, int height);

// Fills texture.mips from texture.texels (empty when the texels do not match width x height).
void buildMips(Texture& texture);

}  // namespace cavern
