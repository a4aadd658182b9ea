// Resolve stage: per-tile sample resolve in linear light, sRGB-encoded output, empty-tile clears.
#include "Resolve.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "Srgb.h"

namespace cavern::raster {

void clearTileBuffers(const ViewConstants& view, uint32_t clearColour, const PixelRect& rect,
                      TileBuffers& b) noexcept {
  const int S = view.samples;
  const int w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
  for (int s = 0; s < S; ++s) {
    for (int y = 0; y < h; ++y) {
      const size_t at = size_t(s) * TILE_PIXELS + size_t(y) * TILE_SIZE;
      std::fill_n(b.colour.data() + at, w, clearColour);
      std::fill_n(b.depth.data() + at, w, 0.0f);
      if (view.mode == ShadingMode::CoverageCount) std::fill_n(b.count.data() + at, w, 0u);
    }
  }
  for (int y = 0; y < h; ++y) std::fill_n(b.id.data() + size_t(y) * TILE_SIZE, w, NO_PRIMITIVE);
  // The visibility buffer is left empty by resolveVisibility; only a tile abandoned halfway
  // (never, short of a bug) would need more than the bookkeeping reset.
  b.visTriangles.clear();
  std::fill(std::begin(b.blockMin), std::end(b.blockMin), 0.0f);
}

void resolveTile(const ViewConstants& view, const PixelRect& rect, const TileBuffers& b, Target& target) noexcept {
  const int S = view.samples;
  const int w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
  const size_t W = size_t(target.width);
  for (int y = 0; y < h; ++y) {
    const size_t local = size_t(y) * TILE_SIZE;
    const size_t out = size_t(rect.y0 + y) * W + size_t(rect.x0);
    if (S == 1) {
      std::memcpy(target.colour.data() + out, b.colour.data() + local, size_t(w) * 4);
    } else {
      for (int x = 0; x < w; ++x) {
        float r = 0, g = 0, bl = 0, a = 0;
        for (int s = 0; s < S; ++s) {
          const uint32_t c = b.colour[size_t(s) * TILE_PIXELS + local + size_t(x)];
          r += decodeSrgb8(uint8_t(c));
          g += decodeSrgb8(uint8_t(c >> 8));
          bl += decodeSrgb8(uint8_t(c >> 16));
          a += float(c >> 24);
        }
        const float inv = 1.0f / float(S);
        target.colour[out + size_t(x)] = packSrgba8(Vec4f(r * inv, g * inv, bl * inv, a * inv / 255.0f));
      }
    }
    if (!target.depth.empty()) std::memcpy(target.depth.data() + out, b.depth.data() + local, size_t(w) * 4);
    if (!target.id.empty()) std::memcpy(target.id.data() + out, b.id.data() + local, size_t(w) * 4);
    if (view.mode == ShadingMode::CoverageCount)
      for (int x = 0; x < w; ++x)
        for (int s = 0; s < S; ++s)
          target.count[(out + size_t(x)) * size_t(S) + size_t(s)] = b.count[size_t(s) * TILE_PIXELS + local + size_t(x)];
  }
}

void clearTargetTile(const ViewConstants& view, uint32_t clearColour, const PixelRect& rect, Target& target) noexcept {
  const int S = view.samples;
  const int w = rect.x1 - rect.x0;
  const size_t W = size_t(target.width);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const size_t out = size_t(y) * W + size_t(rect.x0);
    std::fill_n(target.colour.data() + out, w, clearColour);
    if (!target.depth.empty()) std::fill_n(target.depth.data() + out, w, 0.0f);
    if (!target.id.empty()) std::fill_n(target.id.data() + out, w, NO_PRIMITIVE);
    if (view.mode == ShadingMode::CoverageCount) std::fill_n(target.count.data() + out * size_t(S), size_t(w) * size_t(S), 0u);
  }
}

}  // namespace cavern::raster
