// Linear-light to sRGB 8-bit encoding for eight pixels at once (the per-pixel loop's variant).
#pragma once

#include "Simd.h"

namespace cavern::raster {

// packSrgba8 (Srgb.h) for eight pixels (r, g, b, a vectors): bit-identical to the scalar
// function (the same table walk, with AVX2 gathers when the build has them).
simd::vu8 packSrgba8x8(const simd::vf8 rgba[4]) noexcept;

}  // namespace cavern::raster
