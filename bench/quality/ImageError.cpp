// sRGB decode/encode and RMSE / max error against a linear-light reference.
#include "ImageError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cavern::bench {

double srgbToLinear(double e) noexcept {
  e = std::clamp(e, 0.0, 1.0);
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double l) noexcept {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

LinearImage decodeTarget(const raster::Target& target) {
  double table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgbToLinear(i / 255.0);
  LinearImage img;
  img.width = target.width;
  img.height = target.height;
  const size_t n = static_cast<size_t>(target.width) * target.height;
  img.rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = table[(target.colour[i] >> (8 * c)) & 0xFF];
  return img;
}

namespace {

// encoded(i, c) in sRGB 8-bit units, linear(i, c) in linear light, against the reference.
template <class Encoded, class Linear>
ImageError accumulate(size_t pixels, const LinearImage& reference, const std::vector<uint8_t>* mask, Encoded encoded,
                      Linear linear) {
  if (mask && mask->size() != pixels) throw std::runtime_error("imageError: mask size differs");
  ImageError e;
  double sumS = 0, sumL = 0;
  size_t bad = 0, counted = 0;
  for (size_t i = 0; i < pixels; ++i) {
    if (mask && !(*mask)[i]) continue;
    ++counted;
    bool pixelBad = false;
    for (int c = 0; c < 3; ++c) {
      const double ref = reference.rgb[i * 3 + c];
      const double ds = encoded(i, c) - 255.0 * linearToSrgb(ref);
      const double dl = 255.0 * (linear(i, c) - ref);
      sumS += ds * ds;
      sumL += dl * dl;
      e.maxSrgb8 = std::max(e.maxSrgb8, std::abs(ds));
      pixelBad = pixelBad || std::abs(ds) > 8.0;
    }
    bad += pixelBad;
  }
  const double n = std::max<double>(1.0, static_cast<double>(counted) * 3.0);
  e.rmseSrgb8 = std::sqrt(sumS / n);
  e.rmseLinear8 = std::sqrt(sumL / n);
  e.badPixels = counted ? static_cast<double>(bad) / static_cast<double>(counted) : 0.0;
  return e;
}

}  // namespace

ImageError imageError(const raster::Target& target, const LinearImage& reference, const std::vector<uint8_t>* mask) {
  if (target.width != reference.width || target.height != reference.height)
    throw std::runtime_error("imageError: target and reference differ in size");
  double table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgbToLinear(i / 255.0);
  const size_t n = static_cast<size_t>(target.width) * target.height;
  auto byte = [&](size_t i, int c) { return (target.colour[i] >> (8 * c)) & 0xFF; };
  return accumulate(
      n, reference, mask, [&](size_t i, int c) { return static_cast<double>(byte(i, c)); },
      [&](size_t i, int c) { return table[byte(i, c)]; });
}

ImageError imageError(const LinearImage& a, const LinearImage& reference, const std::vector<uint8_t>* mask) {
  if (a.width != reference.width || a.height != reference.height)
    throw std::runtime_error("imageError: images differ in size");
  const size_t n = static_cast<size_t>(a.width) * a.height;
  return accumulate(
      n, reference, mask, [&](size_t i, int c) { return 255.0 * linearToSrgb(a.rgb[i * 3 + c]); },
      [&](size_t i, int c) { return a.rgb[i * 3 + c]; });
}

}  // namespace cavern::bench
