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
  for (int y = 0; y < h; ++y) {
    const uint32_t* s = src.pixels + static_cast<std::size_t>(r.rows[y]) * src.width;
    uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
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
  uint32_t at(int x, int y) const noexcept {
    if (!src->pixels || src->width <= 0 || src->height <= 0) return 0u;
    return src->pixels[static_cast<std::size_t>(rows[y]) * src->width + cols[x]];
  }
};

// Thresholds t[b] = linear value where the exact sRGB code crosses b + 0.5: the code of a linear
// value v is the number of thresholds <= v (the curve is increasing), so rounding is exact.
struct SrgbTables {
  std::array<double, 256> decode{};
  std::array<double, 255> threshold{};
  SrgbTables() {
    auto toLinear = [](double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); };
    for (int b = 0; b < 256; ++b) decode[b] = toLinear(b / 255.0);
    for (int b = 0; b < 255; ++b) threshold[b] = toLinear((b + 0.5) / 255.0);
  }
};

const SrgbTables& srgbTables() {
  static const SrgbTables t;
  return t;
}

uint32_t duboisPixel(uint32_t l, uint32_t r, const SrgbTables& t) noexcept {
  double lin[2][3];
  for (int c = 0; c < 3; ++c) {
    lin[0][c] = t.decode[(l >> (8 * c)) & 0xFF];
    lin[1][c] = t.decode[(r >> (8 * c)) & 0xFF];
  }
  uint32_t out = OPAQUE;
  for (int c = 0; c < 3; ++c) {
    double v = 0.0;
    for (int k = 0; k < 3; ++k) v += DUBOIS_RED_CYAN_LEFT[c][k] * lin[0][k] + DUBOIS_RED_CYAN_RIGHT[c][k] * lin[1][k];
    const uint32_t code = static_cast<uint32_t>(std::upper_bound(t.threshold.begin(), t.threshold.end(), v) -
                                                t.threshold.begin());
    out |= code << (8 * c);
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

uint8_t packingEncodeSrgb8(double linear) noexcept {
  const SrgbTables& t = srgbTables();
  if (!(linear > 0.0)) return 0;
  return static_cast<uint8_t>(std::upper_bound(t.threshold.begin(), t.threshold.end(), linear) - t.threshold.begin());
}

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
      for (int y = 0; y < height; ++y) {
        uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
        for (int x = 0; x < width; ++x) {
          const int cx = x0 + x, cy = y0 + y;
          int p = 0;
          if (state.packing == StereoPacking::RowInterleaved) p = parity.rowParity(cx, cy);
          else if (state.packing == StereoPacking::ColumnInterleaved) p = parity.colParity(cx, cy);
          else p = (parity.rowParity(cx, cy) + parity.colParity(cx, cy)) & 1;
          d[x] = (p == 0 ? even.at(x, y) : odd.at(x, y)) | OPAQUE;
        }
      }
      return;
    }
    case StereoPacking::AnaglyphRedCyan:
    case StereoPacking::AnaglyphDubois: {
      const Sampler sl(l, width, height), sr(r, width, height);
      const SrgbTables& t = srgbTables();
      const bool dubois = state.packing == StereoPacking::AnaglyphDubois;
      for (int y = 0; y < height; ++y) {
        uint32_t* d = &canvas.pixels[static_cast<std::size_t>(y0 + y) * canvas.width + x0];
        for (int x = 0; x < width; ++x) {
          const uint32_t a = sl.at(x, y), b = sr.at(x, y);
          d[x] = dubois ? duboisPixel(a, b, t) : ((a & 0x0000FFu) | (b & 0x00FFFF00u) | OPAQUE);
        }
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
  for (int y = 0; y < ch; ++y) {
    const uint32_t* s = &canvas.pixels[static_cast<std::size_t>(y) * cw];
    for (int x = 0; x < cw; ++x) {
      const auto [wx, wy] = windowFromCanvas(out, x, y);
      window.pixels[static_cast<std::size_t>(wy) * out.width + wx] = s[x];
    }
  }
}

}  // namespace cavern
