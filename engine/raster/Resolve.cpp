// Resolve stage: per-tile sample resolve in linear light, sRGB-encoded output, empty-tile clears.
#include "Resolve.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "Srgb.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace cavern::raster {

namespace {

// Target rows are written with streaming (non-temporal) stores: a frame's targets (8 views of a
// CAVE: 27 MB of colour alone) are far larger than the caches and are not read again by this
// frame, and a plain store first reads each line it fills. Measured on the 2-core EPYC VM,
// clearing 8 views' colour + depth per 64-pixel tile row: 4.2 ms plain, 1.6 ms streaming. Both
// are followed by streamFence() before the tile counts as done. The bytes written are the same.

// n 32-bit words (uint32_t or float: copied as bytes) from src to dst, or `bits` n times.
inline void streamRow(void* dst, const void* src, size_t n) noexcept {
  char* d = static_cast<char*>(dst);
  const char* from = static_cast<const char*>(src);
#if defined(__SSE2__)
  size_t i = 0;
  for (; i < n && (reinterpret_cast<uintptr_t>(d + 4 * i) & 15u) != 0; ++i) std::memcpy(d + 4 * i, from + 4 * i, 4);
  for (; i + 4 <= n; i += 4)
    _mm_stream_si128(reinterpret_cast<__m128i*>(d + 4 * i), _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 4 * i)));
  if (i < n) std::memcpy(d + 4 * i, from + 4 * i, 4 * (n - i));
#else
  std::memcpy(d, from, 4 * n);
#endif
}

inline void streamFill(void* dst, uint32_t bits, size_t n) noexcept {
  char* d = static_cast<char*>(dst);
  size_t i = 0;
#if defined(__SSE2__)
  for (; i < n && (reinterpret_cast<uintptr_t>(d + 4 * i) & 15u) != 0; ++i) std::memcpy(d + 4 * i, &bits, 4);
  const __m128i v = _mm_set1_epi32(int(bits));
  for (; i + 4 <= n; i += 4) _mm_stream_si128(reinterpret_cast<__m128i*>(d + 4 * i), v);
#endif
  for (; i < n; ++i) std::memcpy(d + 4 * i, &bits, 4);
}

// Streaming stores are weakly ordered: fenced before another thread may read the target.
inline void streamFence() noexcept {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

}  // namespace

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
  if (view.writeIds)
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
      streamRow(target.colour.data() + out, b.colour.data() + local, size_t(w));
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
    if (!target.depth.empty())
      streamRow(target.depth.data() + out, b.depth.data() + local, size_t(w));
    if (!target.id.empty()) streamRow(target.id.data() + out, b.id.data() + local, size_t(w));
    if (view.mode == ShadingMode::CoverageCount)
      for (int x = 0; x < w; ++x)
        for (int s = 0; s < S; ++s)
          target.count[(out + size_t(x)) * size_t(S) + size_t(s)] = b.count[size_t(s) * TILE_PIXELS + local + size_t(x)];
  }
  streamFence();
}

void clearTargetTile(const ViewConstants& view, uint32_t clearColour, const PixelRect& rect, Target& target) noexcept {
  const int S = view.samples;
  const int w = rect.x1 - rect.x0;
  const size_t W = size_t(target.width);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const size_t out = size_t(y) * W + size_t(rect.x0);
    streamFill(target.colour.data() + out, clearColour, size_t(w));
    if (!target.depth.empty()) streamFill(target.depth.data() + out, 0u, size_t(w));  // 0.0f
    if (!target.id.empty()) streamFill(target.id.data() + out, NO_PRIMITIVE, size_t(w));
    if (view.mode == ShadingMode::CoverageCount) std::fill_n(target.count.data() + out * size_t(S), size_t(w) * size_t(S), 0u);
  }
  streamFence();
}

}  // namespace cavern::raster
