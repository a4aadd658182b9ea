// Render-target storage: sizing of the colour, depth and id buffers.
#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

void Target::resize(int w, int h) {
  width = w > 0 ? w : 0;
  height = h > 0 ? h : 0;
  const size_t n = size_t(width) * size_t(height);
  colour.resize(n);
  depth.resize(n);
  id.resize(n);
}

}  // namespace cavern::raster
