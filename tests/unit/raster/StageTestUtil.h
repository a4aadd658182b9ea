// Shared by the white-box stage tests (transform, clip, set-up): view constants for a viewport and a bit-for-bit comparison.
#pragma once

#include <cstring>

#include "../../../engine/raster/PipelineTypes.h"
#include "RasterTestUtil.h"

namespace rastertest {

// The constants a view of width x height pixels gives its stages (guard band as the rasterizer's).
inline ViewConstants viewConstants(int width, int height, const Mat4f& clipFromEye = Mat4f(1.0f)) {
  ViewConstants c;
  c.clipFromEye = clipFromEye;
  c.width = width;
  c.height = height;
  c.guardX = 2.0 * GUARD_BAND_PX / width;
  c.guardY = 2.0 * GUARD_BAND_PX / height;
  return c;
}

template <class T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

}  // namespace rastertest
