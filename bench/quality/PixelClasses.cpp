// Pixel classes from an id buffer: instance labels, then an 8-neighbour edge test.
#include "PixelClasses.h"

#include <algorithm>
#include <stdexcept>

namespace cavern::bench {

std::vector<PixelClass> classifyPixels(const raster::Target& ids, const Scene& scene) {
  const int w = ids.width, h = ids.height;
  if (ids.id.size() != static_cast<size_t>(w) * h) throw std::runtime_error("classifyPixels: no id buffer");
  struct Range {
    uint32_t first, end;
    int instance;
  };
  std::vector<Range> ranges;
  int ground = -1;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(scene.meshes.size())) continue;
    ranges.push_back({inst.firstPrimitiveId, inst.firstPrimitiveId + scene.meshes[inst.mesh].triangleCount(),
                      static_cast<int>(i)});
    if (inst.node == "ground") ground = static_cast<int>(i);
  }
  std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.first < b.first; });
  std::vector<int> label(ids.id.size(), -1);  // instance, -1: background
  for (size_t i = 0; i < ids.id.size(); ++i) {
    const uint32_t id = ids.id[i];
    if (id == raster::NO_PRIMITIVE) continue;
    auto it = std::upper_bound(ranges.begin(), ranges.end(), id, [](uint32_t v, const Range& r) { return v < r.first; });
    if (it != ranges.begin() && id < std::prev(it)->end) label[i] = std::prev(it)->instance;
  }
  std::vector<PixelClass> out(label.size(), PixelClass::Other);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int l = label[static_cast<size_t>(y) * w + x];
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          edge = label[static_cast<size_t>(ny) * w + nx] != l;
        }
      PixelClass& c = out[static_cast<size_t>(y) * w + x];
      c = edge ? PixelClass::Edge : (l == ground && ground >= 0 ? PixelClass::Ground : PixelClass::Other);
    }
  return out;
}

std::vector<uint8_t> maskOf(const std::vector<PixelClass>& classes, PixelClass c) {
  std::vector<uint8_t> m(classes.size());
  for (size_t i = 0; i < classes.size(); ++i) m[i] = classes[i] == c;
  return m;
}

}  // namespace cavern::bench
