// Linear-light to sRGB 8-bit encoding: the exact sRGB curve, rounded to the nearest code.
#include "Srgb.h"

#include <array>
#include <cmath>

namespace cavern::raster {

namespace {

// thresholds[k] = the linear value whose sRGB encoding is (k + 0.5) / 255, k = 0..254, so the
// code of c is the number of thresholds <= c (found by binary search; a 256th entry of +inf
// pads the table to a power of two).
std::array<float, 256> makeThresholds() {
  std::array<float, 256> t{};
  for (int k = 0; k < 255; ++k) {
    const double s = (k + 0.5) / 255.0;
    const double linear = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    t[size_t(k)] = float(linear);
  }
  t[255] = INFINITY;
  return t;
}

const std::array<float, 256> THRESHOLDS = makeThresholds();

}  // namespace

uint8_t encodeSrgb8(float linear) noexcept {
  if (!(linear > 0.0f)) return 0;  // also NaN
  int k = 0;
  for (int step = 128; step >= 1; step >>= 1)
    if (linear >= THRESHOLDS[size_t(k + step - 1)]) k += step;
  return uint8_t(k);
}

uint32_t packSrgba8(const Vec4f& c) noexcept {
  float a = c.a;
  a = a > 0.0f ? (a < 1.0f ? a : 1.0f) : 0.0f;  // NaN -> 0
  const uint32_t alpha = uint32_t(a * 255.0f + 0.5f);
  return uint32_t(encodeSrgb8(c.r)) | uint32_t(encodeSrgb8(c.g)) << 8 |
         uint32_t(encodeSrgb8(c.b)) << 16 | alpha << 24;
}

}  // namespace cavern::raster
