// Linear-light to sRGB 8-bit encoding: the exact sRGB curve, rounded to the nearest code.
#pragma once

#include <cstdint>

#include "cavern/math/Types.h"

namespace cavern::raster {

// round(255 * srgb(clamp(linear, 0, 1))); NaN encodes as 0.
uint8_t encodeSrgb8(float linear) noexcept;

// The linear value of sRGB code c (exact curve, table lookup).
float decodeSrgb8(uint8_t c) noexcept;

// R, G, B sRGB-encoded, alpha linear (round(255 a)); R in the low byte.
uint32_t packSrgba8(const Vec4f& linear) noexcept;

// The eight-lane encoder (SrgbSimd.h's packSrgba8x8) on plain arrays, rgba[channel][lane], for
// callers built without the rasterizer's SIMD flags (its tests): the vector types' calling
// convention depends on them.
void packSrgba8x8Arrays(const float rgba[4][8], uint32_t out[8]) noexcept;

}  // namespace cavern::raster
