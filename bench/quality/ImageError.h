// Linear-light images and the error of a rendered sRGB 8-bit target against a reference image.
#pragma once

#include <cstdint>
#include <vector>

#include "cavern/raster/RasterTypes.h"

namespace cavern::bench {

// RGB floats in linear light, row 0 = top (alpha is not compared: every pixel is opaque).
struct LinearImage {
  int width = 0, height = 0;
  std::vector<double> rgb;  // width * height * 3
};

// The sRGB transfer function (IEC 61966-2-1) on [0, 1], exact (no table).
double srgbToLinear(double encoded) noexcept;
double linearToSrgb(double linear) noexcept;

// The target's colour (sRGB 8-bit) decoded to linear light.
LinearImage decodeTarget(const raster::Target& target);

// Error of a target against a linear-light reference of the same size, over all pixels and the
// three colour channels:
//   sRGB 8-bit units: target byte - 255 * linearToSrgb(reference) (the reference is not
//     rounded, so a perfect renderer still shows up to 0.5 of rounding);
//   linear units x 255: 255 * (srgbToLinear(target byte / 255) - reference).
struct ImageError {
  double rmseSrgb8 = 0;    // root mean square, sRGB 8-bit units
  double maxSrgb8 = 0;     // largest absolute difference, sRGB 8-bit units
  double rmseLinear8 = 0;  // root mean square, linear light x 255
  double badPixels = 0;    // share of pixels with some channel off by more than 8 sRGB units
};
// mask, when given (one byte per pixel), limits the statistics to the pixels where it is non-zero.
ImageError imageError(const raster::Target& target, const LinearImage& reference,
                      const std::vector<uint8_t>* mask = nullptr);
// The same between two linear-light images (a is encoded to sRGB without rounding).
ImageError imageError(const LinearImage& a, const LinearImage& reference, const std::vector<uint8_t>* mask = nullptr);

}  // namespace cavern::bench
