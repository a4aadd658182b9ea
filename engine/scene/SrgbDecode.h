// sRGB-encoded 8- and 16-bit RGBA images to linear-light float RGBA (base-colour textures).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cavern {

// The sRGB transfer function's inverse (IEC 61966-2-1) for an encoded value in [0, 1].
double srgbToLinear(double encoded) noexcept;

// `texels` RGBA texels, 4 components each, colour sRGB-encoded and alpha linear, to floats.
// With bitsPerComponent 16, `data` holds host-order uint16 components (as stb_image returns).
std::vector<float> decodeSrgbRgba(const unsigned char* data, size_t texels, int bitsPerComponent);

}  // namespace cavern
