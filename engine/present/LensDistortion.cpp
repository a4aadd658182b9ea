// Lens distortion pre-warp: the radial model, its monotonic range and inverse, and the per-channel resample.
#include "cavern/present/LensDistortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();

// f'(r) = 4a r^3 + 3b r^2 + 2c r + d.
double slope(const std::array<double, 4>& k, double r) noexcept {
  return ((4.0 * k[0] * r + 3.0 * k[1]) * r + 2.0 * k[2]) * r + k[3];
}

// f(r) / r = a r^3 + b r^2 + c r + d.
double scaleAt(const std::array<double, 4>& k, double r) noexcept { return ((k[0] * r + k[1]) * r + k[2]) * r + k[3]; }

// sRGB8 -> linear light, exact curve.
struct SrgbTables {
  float decode[256];
  std::vector<uint8_t> encode;  // linear v in [0, 1] at index round(v * 65535) -> nearest sRGB8
  SrgbTables() : encode(65536) {
    for (int i = 0; i < 256; ++i) {
      const double s = i / 255.0;
      decode[i] = float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
    }
    for (int i = 0; i < 65536; ++i) {
      const double v = i / 65535.0;
      const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
      encode[i] = uint8_t(std::clamp(std::lround(s * 255.0), 0L, 255L));
    }
  }
};

const SrgbTables& srgb() {
  static const SrgbTables t;
  return t;
}

// Bilinear sample of one channel (byte `shift` / 8: 0 R, 1 G, 2 B) of a width x height RGBA8 sRGB
// image at continuous pixel coordinates (x, y), in linear light, clamped to the edge texels.
inline float sampleLinear(const uint32_t* px, int width, int height, int shift, double x, double y,
                          const float* decode) noexcept {
  const double fx = std::min(std::max(x - 0.5, 0.0), double(width - 1));
  const double fy = std::min(std::max(y - 0.5, 0.0), double(height - 1));
  const int x0 = int(fx), y0 = int(fy);
  const int x1 = x0 + (x0 < width - 1), y1 = y0 + (y0 < height - 1);
  const float tx = float(fx - x0), ty = float(fy - y0);
  const uint32_t* r0 = px + size_t(y0) * width;
  const uint32_t* r1 = px + size_t(y1) * width;
  const float a = decode[(r0[x0] >> shift) & 0xFFu], b = decode[(r0[x1] >> shift) & 0xFFu];
  const float c = decode[(r1[x0] >> shift) & 0xFFu], d = decode[(r1[x1] >> shift) & 0xFFu];
  const float top = a + tx * (b - a), bottom = c + tx * (d - c);
  return top + ty * (bottom - top);
}

inline float sampleLinear(const raster::Target& t, int channel, double x, double y, const float* decode) noexcept {
  return sampleLinear(t.colour.data(), t.width, t.height, 8 * channel, x, y, decode);
}

inline uint32_t encodePixel(const float linear[3], const uint8_t* encode) noexcept {
  uint32_t px = 0xFF000000u;
  for (int c = 0; c < 3; ++c) {
    const float v = std::min(std::max(linear[c], 0.0f), 1.0f);
    px |= uint32_t(encode[int(v * 65535.0f + 0.5f)]) << (8 * c);
  }
  return px;
}

constexpr uint32_t BLACK = 0xFF000000u;

}  // namespace

double lensMonotonicRadius(const std::array<double, 4>& k) noexcept {
  if (!(k[3] > 0)) return 0.0;
  // Breakpoints: the positive roots of f''(r) = 12a r^2 + 6b r + 2c, between which f' is monotone.
  std::vector<double> points;
  const double qa = 12.0 * k[0], qb = 6.0 * k[1], qc = 2.0 * k[2];
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      // Numerically stable quadratic roots.
      const double q = -0.5 * (qb + std::copysign(sq, qb));
      if (q != 0.0) {
        points.push_back(q / qa);
        points.push_back(qc / q);
      } else {
        points.push_back(0.0);
      }
    }
  } else if (qb != 0.0) {
    points.push_back(-qc / qb);
  }
  // Beyond this every root of f' lies closer to 0 (Cauchy's bound on the leading nonzero term).
  double lead = 0.0, bound = 0.0;
  const double p[4] = {k[3], 2.0 * k[2], 3.0 * k[1], 4.0 * k[0]};  // f' coefficients, ascending
  int degree = 3;
  while (degree > 0 && p[degree] == 0.0) --degree;
  if (degree == 0) return INF;  // f' = d > 0
  lead = p[degree];
  for (int i = 0; i < degree; ++i) bound = std::max(bound, std::abs(p[i] / lead));
  bound += 1.0;
  points.push_back(bound);
  std::sort(points.begin(), points.end());
  double lo = 0.0;
  for (double hi : points) {
    if (!(hi > lo)) continue;
    if (slope(k, hi) <= 0.0) {
      // f' is monotone on [lo, hi], positive at lo, <= 0 at hi: bisect for where it reaches 0.
      double a = lo, b = hi;
      for (int i = 0; i < 200 && b - a > 0.0; ++i) {
        const double m = 0.5 * (a + b);
        if (m <= a || m >= b) break;
        (slope(k, m) > 0.0 ? a : b) = m;
      }
      return b;
    }
    lo = hi;
  }
  return INF;
}

LensWarp::LensWarp(const LensConfig& lens, int widthPx, int heightPx, double widthM, double heightM)
    : mLens(lens), mWidth(std::max(widthPx, 1)), mHeight(std::max(heightPx, 1)), mPitchX(widthM / mWidth),
      mPitchY(heightM / mHeight) {
  mCentrePx = Vec2d(lens.centre.x / mPitchX, mHeight - lens.centre.y / mPitchY);
  mMonotonicRadius = lensMonotonicRadius(lens.coefficients);
  mMonotonicLookup = std::isfinite(mMonotonicRadius) ? lookupRadius(mMonotonicRadius) : INF;
}

LensWarp LensWarp::forWall(const WallConfig& wall) {
  if (!wall.lens) throw Error("wall \"" + wall.name + "\" has no \"lens\" section: it needs no distortion pre-warp");
  return LensWarp(*wall.lens, wall.pixelWidth, wall.pixelHeight, wall.screen.width, wall.screen.height);
}

double LensWarp::lookupRadius(double r) const noexcept { return r * scaleAt(mLens.coefficients, r); }
double LensWarp::lookupSlope(double r) const noexcept { return slope(mLens.coefficients, r); }

std::optional<double> LensWarp::panelRadius(double s) const noexcept {
  if (!(s >= 0.0) || !(s < mMonotonicLookup)) return std::nullopt;
  if (s == 0.0) return 0.0;
  // Bracket [lo, hi] with f(lo) <= s < f(hi), f increasing on it.
  double lo = 0.0, hi;
  if (std::isfinite(mMonotonicRadius)) {
    hi = mMonotonicRadius;
  } else {
    hi = 1.0;
    while (lookupRadius(hi) <= s && hi < 1e12) hi *= 2.0;
  }
  // Safeguarded Newton: a Newton step when it stays inside the bracket, else bisection.
  double r = std::min(s / mLens.coefficients[3], 0.5 * (lo + hi));
  for (int i = 0; i < 100; ++i) {
    const double g = lookupRadius(r) - s;
    if (g == 0.0) return r;
    (g < 0.0 ? lo : hi) = r;
    const double d = lookupSlope(r);
    double next = d > 0.0 ? r - g / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - r) <= 1e-16 * std::max(1.0, r)) return next;
    r = next;
  }
  return r;
}

double LensWarp::normalisedRadius(Vec2d px) const noexcept {
  const double dx = (px.x - mCentrePx.x) * mPitchX, dy = (px.y - mCentrePx.y) * mPitchY;
  return std::sqrt(dx * dx + dy * dy) / mLens.warpScale;
}

Vec2d LensWarp::imageFromPanel(Vec2d panelPx, int channel) const noexcept {
  const double s = mLens.chromatic[std::clamp(channel, 0, 2)] * scaleAt(mLens.coefficients, normalisedRadius(panelPx));
  return mCentrePx + s * (panelPx - mCentrePx);
}

std::optional<Vec2d> LensWarp::panelFromImage(Vec2d imagePx, int channel) const noexcept {
  const double q = normalisedRadius(imagePx);
  if (q == 0.0) return mCentrePx;
  const auto r = panelRadius(q / mLens.chromatic[std::clamp(channel, 0, 2)]);
  if (!r) return std::nullopt;
  return mCentrePx + (*r / q) * (imagePx - mCentrePx);
}

void LensWarp::apply(const raster::Target& rendered, raster::Target& panel) const {
  if (rendered.width != mWidth || rendered.height != mHeight || rendered.colour.size() != size_t(mWidth) * mHeight)
    throw Error("lens pre-warp: the rendered image is " + std::to_string(rendered.width) + "x" +
                std::to_string(rendered.height) + ", the wall " + std::to_string(mWidth) + "x" + std::to_string(mHeight));
  panel.width = mWidth;
  panel.height = mHeight;
  panel.colour.resize(size_t(mWidth) * mHeight);
  apply(rendered, panel, 0, mHeight);
}

void LensWarp::apply(const raster::Target& rendered, raster::Target& panel, int rowBegin, int rowEnd) const noexcept {
  if (rendered.colour.size() != size_t(mWidth) * mHeight || panel.colour.size() != size_t(mWidth) * mHeight) return;
  const SrgbTables& t = srgb();
  const std::array<double, 4>& k = mLens.coefficients;
  const double inv = 1.0 / mLens.warpScale;
  const uint32_t* src = rendered.colour.data();
  const uint8_t* enc = t.encode.data();
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, mHeight);
  for (int y = rowBegin; y < rowEnd; ++y) {
    const double ey = (y + 0.5) - mCentrePx.y;
    const double my = ey * mPitchY;
    uint32_t* out = panel.colour.data() + size_t(y) * mWidth;
    for (int x = 0; x < mWidth; ++x) {
      const double ex = (x + 0.5) - mCentrePx.x;
      const double mx = ex * mPitchX;
      const double r = std::sqrt(mx * mx + my * my) * inv;
      if (!(r < mMonotonicRadius)) {
        out[x] = BLACK;
        continue;
      }
      const double s = scaleAt(k, r);
      const double gx = mCentrePx.x + mLens.chromatic[1] * s * ex, gy = mCentrePx.y + mLens.chromatic[1] * s * ey;
      if (!(gx >= 0.0 && gx <= mWidth && gy >= 0.0 && gy <= mHeight)) {
        out[x] = BLACK;
        continue;
      }
      float lin[3];
      for (int c = 0; c < 3; ++c) {
        const double sc = mLens.chromatic[c] * s;
        lin[c] = sampleLinear(src, mWidth, mHeight, 8 * c, mCentrePx.x + sc * ex, mCentrePx.y + sc * ey, t.decode);
      }
      out[x] = encodePixel(lin, enc);
    }
  }
}

void LensWarp::unwarp(const raster::Target& panel, raster::Target& image) const {
  if (panel.width != mWidth || panel.height != mHeight || panel.colour.size() != size_t(mWidth) * mHeight)
    throw Error("lens unwarp: the panel image is " + std::to_string(panel.width) + "x" + std::to_string(panel.height) +
                ", the wall " + std::to_string(mWidth) + "x" + std::to_string(mHeight));
  const SrgbTables& t = srgb();
  image.width = mWidth;
  image.height = mHeight;
  image.colour.assign(size_t(mWidth) * mHeight, BLACK);
  for (int y = 0; y < mHeight; ++y)
    for (int x = 0; x < mWidth; ++x) {
      float lin[3];
      bool any = false;
      for (int c = 0; c < 3; ++c) {
        const auto p = panelFromImage(Vec2d(x + 0.5, y + 0.5), c);
        const bool inside = p && p->x >= 0.0 && p->x <= mWidth && p->y >= 0.0 && p->y <= mHeight;
        lin[c] = inside ? sampleLinear(panel, c, p->x, p->y, t.decode) : 0.0f;
        any = any || inside;
      }
      if (any) image.colour[size_t(y) * mWidth + x] = encodePixel(lin, t.encode.data());
    }
}

}  // namespace cavern
