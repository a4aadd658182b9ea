// Stereo packing on the CPU: each packing's pixel rule, and an output's canvas turned into its window.
#include "cavern/present/StereoPacking.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cavern {

namespace {

constexpr uint32_t OPAQUE = 0xFF000000u;

Eye otherEye(Eye e) noexcept { return e == Eye::Left ? Eye::Right : Eye::Left; }

// Source index of each of `part` destination pixels resampled from `source` pixels (nearest).
void nearestMap(int source, int part, std::vector<int>& map) {
  map.resize(static_cast<std::size_t>(std::max(part, 0)));
  for (int i = 0; i < part; ++i)
    map[i] = static_cast<int>((static_cast<int64_t>(2 * i + 1) * source) / (2 * static_cast<int64_t>(part)));
}

struct Resampler {
  std::vector<int> cols, rows;
};

// Copies `src` resampled into the rectangle (x0, y0, w, h) of `canvas`.
void blit(const Rgba8View& src, Rgba8Image& canvas, int x0, int y0, int w, int h, Resampler& r) {
  if (w <= 0 || h <= 0) return;
  if (!src.pixels || src.width <= 0 || src.height <= 0) {
    for (int y = 0; y < h; ++y)
      std::fill_n(&canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0], w, OPAQUE);
    return;
  }
  nearestMap(src.width, w, r.cols);
  nearestMap(src.height, h, r.rows);
  const bool sameWidth = src.width == w;
  for (int y = 0; y < h; ++y) {
    const uint32_t* s = src.pixels + static_cast<std::size_t>(r.rows[y]) * src.width;
    uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
    if (sameWidth)
      for (int x = 0; x < w; ++x) d[x] = s[x] | OPAQUE;
    else
      for (int x = 0; x < w; ++x) d[x] = s[r.cols[x]] | OPAQUE;
  }
}

// The pixel of `src` that destination (x, y) of a w x h part samples (0 = black where empty).
struct Sampler {
  const Rgba8View* src;
  std::vector<int> cols, rows;
  Sampler(const Rgba8View& v, int w, int h) : src(&v) {
    nearestMap(v.width, w, cols);
    nearestMap(v.height, h, rows);
  }
  bool empty() const noexcept { return !src->pixels || src->width <= 0 || src->height <= 0; }
  // Fills `out` (the part's width) with destination row y's source pixels (black where empty).
  void row(int y, uint32_t* out) const noexcept {
    const int w = static_cast<int>(cols.size());
    if (empty()) {
      std::fill_n(out, w, 0u);
      return;
    }
    const uint32_t* s = src->pixels + static_cast<std::size_t>(rows[y]) * src->width;
    if (src->width == w) std::copy_n(s, w, out);
    else
      for (int x = 0; x < w; ++x) out[x] = s[cols[x]];
  }
};

// Thresholds t[b] = linear value where the exact sRGB code crosses b + 0.5: the code of a linear
// value v is the number of thresholds <= v (the curve is increasing), so rounding is exact.
// `bucket` finds it in O(1): the code of bucket floor(v * BUCKETS) at its lower end, then at most
// one threshold to step over (thresholds are at least 1 / (255 * 12.92) > 1 / BUCKETS apart).
constexpr int BUCKETS = 1 << 16;

struct SrgbTables {
  std::array<double, 256> decode{};
  std::array<double, 256> threshold{};  // [255] = beyond 1: never crossed
  std::vector<uint8_t> bucket;
  SrgbTables() : bucket(BUCKETS + 1) {
    auto toLinear = [](double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); };
    for (int b = 0; b < 256; ++b) decode[b] = toLinear(b / 255.0);
    for (int b = 0; b < 255; ++b) threshold[b] = toLinear((b + 0.5) / 255.0);
    threshold[255] = 2.0;
    for (int i = 0; i <= BUCKETS; ++i) bucket[i] = slowEncode(static_cast<double>(i) / BUCKETS);
  }
  uint8_t slowEncode(double v) const noexcept {
    return static_cast<uint8_t>(std::upper_bound(threshold.begin(), threshold.begin() + 255, v) - threshold.begin());
  }
  uint8_t encode(double v) const noexcept {
    if (!(v > 0.0)) return 0;
    if (v >= 1.0) return 255;
    uint8_t code = bucket[static_cast<int>(v * BUCKETS)];
    if (v >= threshold[code]) ++code;
    return code;
  }
};

const SrgbTables& srgbTables() {
  static const SrgbTables t;
  return t;
}

uint32_t duboisPixel(uint32_t l, uint32_t r, const SrgbTables& t) noexcept {
  const double L[3] = {t.decode[l & 0xFF], t.decode[(l >> 8) & 0xFF], t.decode[(l >> 16) & 0xFF]};
  const double R[3] = {t.decode[r & 0xFF], t.decode[(r >> 8) & 0xFF], t.decode[(r >> 16) & 0xFF]};
  uint32_t out = OPAQUE;
  for (int c = 0; c < 3; ++c) {
    const double v = DUBOIS_RED_CYAN_LEFT[c][0] * L[0] + DUBOIS_RED_CYAN_LEFT[c][1] * L[1] + DUBOIS_RED_CYAN_LEFT[c][2] * L[2] +
                     DUBOIS_RED_CYAN_RIGHT[c][0] * R[0] + DUBOIS_RED_CYAN_RIGHT[c][1] * R[1] + DUBOIS_RED_CYAN_RIGHT[c][2] * R[2];
    out |= static_cast<uint32_t>(t.encode(v)) << (8 * c);
  }
  return out;
}

}  // namespace

const double DUBOIS_RED_CYAN_LEFT[3][3] = {
    {0.437, 0.449, 0.164},
    {-0.062, -0.062, -0.024},
    {-0.048, -0.050, -0.017}};
const double DUBOIS_RED_CYAN_RIGHT[3][3] = {
    {-0.011, -0.032, -0.007},
    {0.377, 0.761, 0.009},
    {-0.026, -0.093, 1.234}};

double packingDecodeSrgb8(uint8_t encoded) noexcept { return srgbTables().decode[encoded]; }

uint8_t packingEncodeSrgb8(double linear) noexcept { return srgbTables().encode(linear); }

void packWall(const PackingState& state, const Rgba8View& left, const Rgba8View& right, Rgba8Image& canvas,
              int x0, int y0, int width, int height, const ScreenParity& parity) {
  if (width <= 0 || height <= 0) return;
  const bool swap = state.swapEyes && state.packing != StereoPacking::Mono;
  const Rgba8View& l = swap ? right : left;
  const Rgba8View& r = swap ? left : right;
  auto view = [&](Eye e) -> const Rgba8View& { return e == Eye::Right ? r : l; };
  const Eye evenEye = state.firstEye == Eye::Right ? Eye::Right : Eye::Left;
  Resampler rs;

  switch (state.packing) {
    case StereoPacking::Mono:
    case StereoPacking::LeftOnly:
    case StereoPacking::QuadBuffer:
    case StereoPacking::Count:
      blit(l, canvas, x0, y0, width, height, rs);
      return;
    case StereoPacking::RightOnly:
      blit(r, canvas, x0, y0, width, height, rs);
      return;
    case StereoPacking::FrameSequential:
      blit(view(state.frameNumber % 2 == 0 ? evenEye : otherEye(evenEye)), canvas, x0, y0, width, height, rs);
      return;
    case StereoPacking::SideBySide:
    case StereoPacking::SideBySideHalf: {
      const int half = width / 2;
      blit(l, canvas, x0, y0, half, height, rs);
      blit(r, canvas, x0 + half, y0, width - half, height, rs);
      return;
    }
    case StereoPacking::TopBottom:
    case StereoPacking::TopBottomHalf: {
      const int half = height / 2;
      blit(l, canvas, x0, y0, width, half, rs);
      blit(r, canvas, x0, y0 + half, width, height - half, rs);
      return;
    }
    case StereoPacking::RowInterleaved:
    case StereoPacking::ColumnInterleaved:
    case StereoPacking::Checkerboard: {
      const Sampler even(view(evenEye), width, height);
      const Sampler odd(view(otherEye(evenEye)), width, height);
      std::vector<uint32_t> rowEven(width), rowOdd(width);
      for (int y = 0; y < height; ++y) {
        uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
        // Parity along a canvas row is p0 + x * step (mod 2).
        int p0 = 0, step = 0;
        if (state.packing == StereoPacking::RowInterleaved) {
          p0 = parity.rowParity(x0, y0 + y);
          step = parity.rowX & 1;
        } else if (state.packing == StereoPacking::ColumnInterleaved) {
          p0 = parity.colParity(x0, y0 + y);
          step = parity.colX & 1;
        } else {
          p0 = (parity.rowParity(x0, y0 + y) + parity.colParity(x0, y0 + y)) & 1;
          step = (parity.rowX + parity.colX) & 1;
        }
        if (step == 0) {
          (p0 == 0 ? even : odd).row(y, d);
          for (int x = 0; x < width; ++x) d[x] |= OPAQUE;
          continue;
        }
        even.row(y, rowEven.data());
        odd.row(y, rowOdd.data());
        for (int x = 0; x < width; ++x) d[x] = (((p0 + x) & 1) == 0 ? rowEven[x] : rowOdd[x]) | OPAQUE;
      }
      return;
    }
    case StereoPacking::AnaglyphRedCyan:
    case StereoPacking::AnaglyphDubois: {
      const Sampler sl(l, width, height), sr(r, width, height);
      const SrgbTables& t = srgbTables();
      const bool dubois = state.packing == StereoPacking::AnaglyphDubois;
      std::vector<uint32_t> rowL(width), rowR(width);
      for (int y = 0; y < height; ++y) {
        uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
        sl.row(y, rowL.data());
        sr.row(y, rowR.data());
        if (dubois)
          for (int x = 0; x < width; ++x) d[x] = duboisPixel(rowL[x], rowR[x], t);
        else
          for (int x = 0; x < width; ++x) d[x] = (rowL[x] & 0x0000FFu) | (rowR[x] & 0x00FFFF00u) | OPAQUE;
      }
      return;
    }
  }
}

std::pair<int, int> windowFromCanvas(const WindowOutput& out, int x, int y) noexcept {
  const int cw = out.canvasWidth(), ch = out.canvasHeight();
  const int fx = out.flipX ? cw - 1 - x : x;
  const int fy = out.flipY ? ch - 1 - y : y;
  switch (out.rotationDeg) {
    case 90: return {ch - 1 - fy, fx};
    case 180: return {cw - 1 - fx, ch - 1 - fy};
    case 270: return {fy, cw - 1 - fx};
    default: return {fx, fy};
  }
}

ScreenParity screenParity(const WindowOutput& out, int screenX, int screenY) noexcept {
  const auto [c00, r00] = windowFromCanvas(out, 0, 0);
  const auto [c10, r10] = windowFromCanvas(out, 1, 0);
  const auto [c01, r01] = windowFromCanvas(out, 0, 1);
  ScreenParity p;
  p.rowX = r10 - r00;
  p.rowY = r01 - r00;
  p.rowOffset = (r00 + screenY) & 1;
  p.colX = c10 - c00;
  p.colY = c01 - c00;
  p.colOffset = (c00 + screenX) & 1;
  return p;
}

WallEyes wallEyes(const Frame& frame, int wall) noexcept {
  WallEyes e;
  for (const WallEyeView& v : frame.views) {
    if (v.wall != wall) continue;
    const Rgba8View view{v.target.colour.empty() ? nullptr : v.target.colour.data(), v.target.width, v.target.height};
    if (v.eye == Eye::Left) e.left = view;
    else if (v.eye == Eye::Right) e.right = view;
    else e.mono = view;
  }
  if (!e.left.pixels) e.left = e.mono;
  if (!e.right.pixels) e.right = e.left;
  return e;
}

void composeOutput(const WindowOutput& out, const PackingState& state, const Frame& frame, int screenX, int screenY,
                   Rgba8Image& canvas, Rgba8Image& window) {
  const int cw = out.canvasWidth(), ch = out.canvasHeight();
  const bool direct = !out.flipX && !out.flipY && out.rotationDeg == 0;
  Rgba8Image& target = direct ? window : canvas;
  if (target.width != cw || target.height != ch) target.resize(cw, ch);
  std::fill(target.pixels.begin(), target.pixels.end(), OPAQUE);
  const ScreenParity parity = screenParity(out, screenX, screenY);
  for (const OutputViewport& vp : out.walls) {
    const WallEyes eyes = wallEyes(frame, vp.wallIndex);
    const Rgba8View& first = state.packing == StereoPacking::Mono && eyes.mono.pixels ? eyes.mono : eyes.left;
    packWall(state, first, eyes.right, target, vp.x, vp.y, vp.width, vp.height, parity);
  }
  if (direct) return;
  if (window.width != out.width || window.height != out.height) window.resize(out.width, out.height);
  // The window index of canvas pixel (x, y) is affine: origin + x * stepX + y * stepY.
  const auto index = [&](int x, int y) {
    const auto [wx, wy] = windowFromCanvas(out, x, y);
    return static_cast<std::ptrdiff_t>(wy) * out.width + wx;
  };
  const std::ptrdiff_t origin = index(0, 0);
  const std::ptrdiff_t stepX = cw > 1 ? index(1, 0) - origin : 0;
  const std::ptrdiff_t stepY = ch > 1 ? index(0, 1) - origin : 0;
  uint32_t* dst = window.pixels.data();
  // Blocks of 32 x 32 canvas pixels keep the rotated writes within a few cache lines.
  constexpr int BLOCK = 32;
  for (int by = 0; by < ch; by += BLOCK)
    for (int bx = 0; bx < cw; bx += BLOCK) {
      const int ey = std::min(by + BLOCK, ch), ex = std::min(bx + BLOCK, cw);
      for (int y = by; y < ey; ++y) {
        const uint32_t* s = &canvas.pixels[static_cast<std::size_t>(y) * cw];
        std::ptrdiff_t i = origin + bx * stepX + y * stepY;
        for (int x = bx; x < ex; ++x, i += stepX) dst[i] = s[x];
      }
    }
}

}  // namespace cavern
