// The sRGB curve in double and 8-bit code comparisons, the shading tests' independent reference.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace rastertest {

using Rgb = std::array<double, 3>;  // linear light

inline double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
inline double srgbDecode(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }
inline int srgbByte(double linear) { return int(std::lround(255.0 * srgbEncode(linear))); }
// Channel c (0 = R, in the low byte) of an RGBA8 pixel, and its linear value.
inline int channel(uint32_t rgba, int c) { return int((rgba >> (8 * c)) & 0xFFu); }
inline double linearOf(uint32_t rgba, int c) { return srgbDecode(channel(rgba, c) / 255.0); }

// Largest per-channel difference (8-bit codes) between a pixel and a linear reference colour,
// or between two linear colours once encoded.
inline int codeDiff(uint32_t got, const Rgb& want) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(channel(got, c) - srgbByte(want[c])));
  return worst;
}
inline int codeDiff(const Rgb& a, const Rgb& b) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(srgbByte(a[c]) - srgbByte(b[c])));
  return worst;
}

}  // namespace rastertest
