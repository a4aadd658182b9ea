// Test reference for stereo packing: two distinct eye patterns, and the image a window must show,
// built pixel by pixel in window (screen) space, independently of engine/present/StereoPacking.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <vector>

#include "cavern/display/OutputConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/present/StereoPacking.h"

namespace cavern::test {

// Every eye pixel names itself: R = x mod 256, G = y mod 256, B = eye bit (0x80 left), wall
// (bits 4..6) and the high bits of x (2..3) and y (0..1). Left and right differ at every pixel.
inline uint32_t eyePixel(int wall, Eye eye, int x, int y) {
  const uint32_t b = (eye == Eye::Left ? 0x80u : eye == Eye::Right ? 0x00u : 0x08u) ^
                     ((static_cast<uint32_t>(wall) & 7u) << 4) ^ (((static_cast<uint32_t>(x) >> 8) & 3u) << 2) ^
                     ((static_cast<uint32_t>(y) >> 8) & 3u);
  return 0xFF000000u | (b << 16) | ((static_cast<uint32_t>(y) & 0xFFu) << 8) | (static_cast<uint32_t>(x) & 0xFFu);
}

// A frame with a left and a right view (or one mono view) per wall, each wall at its own size.
inline Frame eyeFrame(const std::vector<std::pair<int, int>>& wallSizes, bool stereo = true) {
  Frame f;
  for (std::size_t w = 0; w < wallSizes.size(); ++w) {
    const auto [width, height] = wallSizes[w];
    for (Eye eye : stereo ? std::vector<Eye>{Eye::Left, Eye::Right} : std::vector<Eye>{Eye::Mono}) {
      WallEyeView v;
      v.wall = static_cast<int>(w);
      v.eye = eye;
      v.target.width = width;
      v.target.height = height;
      v.target.colour.resize(static_cast<std::size_t>(width) * height);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) v.target.colour[static_cast<std::size_t>(y) * width + x] = eyePixel(v.wall, eye, x, y);
      f.views.push_back(std::move(v));
    }
  }
  return f;
}

inline double refDecode(int code) {
  const double e = code / 255.0;
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

inline int refEncode(double linear) {
  const double l = linear < 0 ? 0 : linear > 1 ? 1 : linear;
  const double e = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
  return static_cast<int>(std::floor(e * 255.0 + 0.5));
}

// Dubois's published red-cyan least-squares matrices (typed again here, not read from the engine).
inline uint32_t refDubois(uint32_t l, uint32_t r) {
  static const double L[3][3] = {{0.437, 0.449, 0.164}, {-0.062, -0.062, -0.024}, {-0.048, -0.050, -0.017}};
  static const double R[3][3] = {{-0.011, -0.032, -0.007}, {0.377, 0.761, 0.009}, {-0.026, -0.093, 1.234}};
  uint32_t out = 0xFF000000u;
  for (int c = 0; c < 3; ++c) {
    double v = 0;
    for (int k = 0; k < 3; ++k)
      v += L[c][k] * refDecode((l >> (8 * k)) & 0xFF) + R[c][k] * refDecode((r >> (8 * k)) & 0xFF);
    out |= static_cast<uint32_t>(refEncode(v)) << (8 * c);
  }
  return out;
}

struct RefState {
  StereoPacking packing = StereoPacking::Mono;
  Eye firstEye = Eye::Left;
  bool swapEyes = false;
  uint64_t frameNumber = 0;
};

// The canvas pixel shown at window pixel (wx, wy): the flips and the clockwise rotation undone.
inline std::pair<int, int> refCanvasFromWindow(const WindowOutput& out, int wx, int wy) {
  const int cw = out.rotationDeg % 180 == 0 ? out.width : out.height;
  const int ch = out.rotationDeg % 180 == 0 ? out.height : out.width;
  int fx = wx, fy = wy;  // the flipped canvas position
  if (out.rotationDeg == 90) { fx = wy; fy = ch - 1 - wx; }        // canvas top row -> window right column
  if (out.rotationDeg == 180) { fx = cw - 1 - wx; fy = ch - 1 - wy; }
  if (out.rotationDeg == 270) { fx = cw - 1 - wy; fy = wx; }       // canvas top row -> window left column
  return {out.flipX ? cw - 1 - fx : fx, out.flipY ? ch - 1 - fy : fy};
}

// The image window `out` (top-left at screen (sx, sy)) must show for `frame`.
inline Rgba8Image expectedWindow(const WindowOutput& out, const RefState& s, const Frame& frame, int sx, int sy) {
  auto find = [&](int wall, Eye eye) -> const WallEyeView* {
    for (const WallEyeView& v : frame.views)
      if (v.wall == wall && v.eye == eye) return &v;
    return nullptr;
  };
  Rgba8Image img;
  img.resize(out.width, out.height);
  for (int wy = 0; wy < out.height; ++wy) {
    for (int wx = 0; wx < out.width; ++wx) {
      const auto [cx, cy] = refCanvasFromWindow(out, wx, wy);
      uint32_t value = 0xFF000000u;
      for (const OutputViewport& vp : out.walls) {
        if (cx < vp.x || cy < vp.y || cx >= vp.x + vp.width || cy >= vp.y + vp.height) continue;
        const int u = cx - vp.x, v = cy - vp.y;
        const WallEyeView* left = find(vp.wallIndex, Eye::Left);
        const WallEyeView* right = find(vp.wallIndex, Eye::Right);
        const WallEyeView* mono = find(vp.wallIndex, Eye::Mono);
        if (!left) left = mono;
        if (!right) right = left;
        if (s.swapEyes && s.packing != StereoPacking::Mono) std::swap(left, right);
        const WallEyeView* first = s.firstEye == Eye::Left ? left : right;
        const WallEyeView* second = s.firstEye == Eye::Left ? right : left;
        // Eye image pixel shown at part position (pu, pv) of a part pw x ph.
        auto sample = [](const WallEyeView* e, int pu, int pv, int pw, int ph) -> uint32_t {
          if (!e) return 0xFF000000u;
          const int ex = static_cast<int>(std::floor((pu + 0.5) * e->target.width / pw));
          const int ey = static_cast<int>(std::floor((pv + 0.5) * e->target.height / ph));
          return e->target.colour[static_cast<std::size_t>(ey) * e->target.width + ex] | 0xFF000000u;
        };
        const int screenRow = sy + wy, screenCol = sx + wx;
        const int vw = vp.width, vh = vp.height;
        switch (s.packing) {
          case StereoPacking::Mono: value = sample(mono ? mono : left, u, v, vw, vh); break;
          case StereoPacking::LeftOnly:
          case StereoPacking::QuadBuffer: value = sample(left, u, v, vw, vh); break;
          case StereoPacking::RightOnly: value = sample(right, u, v, vw, vh); break;
          case StereoPacking::SideBySide:
          case StereoPacking::SideBySideHalf:
            value = u < vw / 2 ? sample(left, u, v, vw / 2, vh) : sample(right, u - vw / 2, v, vw - vw / 2, vh);
            break;
          case StereoPacking::TopBottom:
          case StereoPacking::TopBottomHalf:
            value = v < vh / 2 ? sample(left, u, v, vw, vh / 2) : sample(right, u, v - vh / 2, vw, vh - vh / 2);
            break;
          case StereoPacking::RowInterleaved: value = sample(screenRow % 2 == 0 ? first : second, u, v, vw, vh); break;
          case StereoPacking::ColumnInterleaved: value = sample(screenCol % 2 == 0 ? first : second, u, v, vw, vh); break;
          case StereoPacking::Checkerboard:
            value = sample((screenRow + screenCol) % 2 == 0 ? first : second, u, v, vw, vh);
            break;
          case StereoPacking::AnaglyphRedCyan: {
            const uint32_t a = sample(left, u, v, vw, vh), b = sample(right, u, v, vw, vh);
            value = 0xFF000000u | (a & 0xFFu) | (b & 0xFFFF00u);
            break;
          }
          case StereoPacking::AnaglyphDubois: value = refDubois(sample(left, u, v, vw, vh), sample(right, u, v, vw, vh)); break;
          case StereoPacking::FrameSequential: value = sample(s.frameNumber % 2 == 0 ? first : second, u, v, vw, vh); break;
          case StereoPacking::Count: break;
        }
      }
      img.pixels[static_cast<std::size_t>(wy) * out.width + wx] = value;
    }
  }
  return img;
}

// Pixels that differ (any channel by more than `tolerance` codes); the first few described.
struct ImageDiff {
  int count = 0;
  int maxChannelDiff = 0;
  std::string first;
};

inline ImageDiff compareImages(const Rgba8Image& expected, const Rgba8Image& actual, int tolerance = 0) {
  ImageDiff d;
  if (expected.width != actual.width || expected.height != actual.height) {
    d.count = -1;
    d.first = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + ", expected " +
              std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return d;
  }
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const uint32_t e = expected.at(x, y), a = actual.at(x, y);
      int worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int((e >> (8 * c)) & 0xFF) - int((a >> (8 * c)) & 0xFF)));
      d.maxChannelDiff = std::max(d.maxChannelDiff, worst);
      if (worst <= tolerance) continue;
      if (d.count++ < 3) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "(%d,%d): got %06X expected %06X; ", x, y, a & 0xFFFFFFu, e & 0xFFFFFFu);
        d.first += buf;
      }
    }
  return d;
}

// Every packing the CPU and window paths show (quad-buffer is tested through its fallback).
inline std::vector<StereoPacking> allPackings() {
  std::vector<StereoPacking> v;
  for (int p = 0; p < static_cast<int>(StereoPacking::Count); ++p) v.push_back(static_cast<StereoPacking>(p));
  return v;
}

}  // namespace cavern::test
