// sRGB decoding of base-colour images (8-bit by table, 16-bit by formula), alpha left linear.
#include "SrgbDecode.h"

#include <array>
#include <cmath>
#include <cstring>

namespace cavern {

double srgbToLinear(double encoded) noexcept {
  if (encoded <= 0.04045) return encoded / 12.92;
  return std::pow((encoded + 0.055) / 1.055, 2.4);
}

namespace {

const std::array<float, 256>& srgb8Table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgbToLinear(i / 255.0));
    return t;
  }();
  return table;
}

}  // namespace

std::vector<float> decodeSrgbRgba(const unsigned char* data, size_t texels, int bitsPerComponent) {
  std::vector<float> out(texels * 4);
  if (bitsPerComponent == 16) {
    for (size_t i = 0; i < texels * 4; ++i) {
      uint16_t v;
      std::memcpy(&v, data + i * 2, 2);
      const double x = v / 65535.0;
      out[i] = static_cast<float>(i % 4 == 3 ? x : srgbToLinear(x));
    }
    return out;
  }
  const std::array<float, 256>& table = srgb8Table();
  for (size_t i = 0; i < texels * 4; ++i)
    out[i] = (i % 4 == 3) ? static_cast<float>(data[i] / 255.0) : table[data[i]];
  return out;
}

}  // namespace cavern
