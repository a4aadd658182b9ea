// Nearest-neighbour colour upscaling of a reduced-resolution view to its wall's pixel size.
#include "cavern/frame/Upscale.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace cavern {

void upscaleColour(const raster::Target& src, int width, int height, raster::Target& dst) {
  dst.width = std::max(0, width);
  dst.height = std::max(0, height);
  dst.depth.clear();
  dst.id.clear();
  dst.count.clear();
  dst.surface.clear();
  const size_t n = size_t(dst.width) * size_t(dst.height);
  dst.colour.resize(n);
  if (n == 0) return;
  if (src.width <= 0 || src.height <= 0 || src.colour.size() < size_t(src.width) * size_t(src.height)) {
    std::fill(dst.colour.begin(), dst.colour.end(), 0u);
    return;
  }
  if (src.width == dst.width && src.height == dst.height) {
    std::copy_n(src.colour.begin(), n, dst.colour.begin());
    return;
  }
  // Source column of each destination pixel centre: floor((x + 0.5) * sw / dw), in integers.
  std::vector<int> column(size_t(dst.width));
  for (int x = 0; x < dst.width; ++x)
    column[size_t(x)] = std::min(src.width - 1, static_cast<int>((int64_t(2 * x + 1) * src.width) / (2 * int64_t(dst.width))));
  for (int y = 0; y < dst.height; ++y) {
    const int sy = std::min(src.height - 1, static_cast<int>((int64_t(2 * y + 1) * src.height) / (2 * int64_t(dst.height))));
    const uint32_t* in = src.colour.data() + size_t(sy) * size_t(src.width);
    uint32_t* out = dst.colour.data() + size_t(y) * size_t(dst.width);
    for (int x = 0; x < dst.width; ++x) out[x] = in[column[size_t(x)]];
  }
}

}  // namespace cavern
