// Writes rendered targets and AOVs to image files (PNG colour, float EXR depth, uint32 EXR id).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "cavern/raster/RasterTypes.h"

namespace cavern {

// Colour as 8-bit sRGB RGB PNG; row 0 of the target is the image's top row. No timestamps or
// other varying metadata are written, so the same target always gives the same bytes.
// Throws Error naming the path on failure.
void writeColourPng(const std::filesystem::path& path, const raster::Target& target);

// One float32 channel "Z" (EXR), row 0 = top.
void writeFloatExr(const std::filesystem::path& path, int width, int height, const std::vector<float>& values,
                   const char* channel = "Z");

// One uint32 channel "id" (EXR UINT), row 0 = top.
void writeUintExr(const std::filesystem::path& path, int width, int height, const std::vector<uint32_t>& values,
                  const char* channel = "id");

// An 8-bit RGB(A) image in memory (used for contact sheets and drawings).
struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width*height*3, row 0 = top
};
void writePng(const std::filesystem::path& path, const Rgb8Image& image);

}  // namespace cavern
