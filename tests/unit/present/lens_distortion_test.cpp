// Tests the lens pre-warp: monotonic radius and inverse against long-double references, point and image round trips, refusal beyond the range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cavern/base/Error.h"
#include "cavern/present/LensDistortion.h"

namespace cavern {
namespace {

using LD = long double;

// The Oculus Rift DK2 lens as OpenHMD ships it (src/drv_oculus_rift/rift.c) on one eye's half of
// the DK2 panel (DK2 Specification rev 0.4: 125.76 x 70.74 mm, 1920 x 1080; 960 x 1080 per eye).
LensConfig dk2Lens() {
  LensConfig l;
  l.given = true;
  l.coefficients = {0.247, -0.145, 0.103, 0.795};
  l.chromatic = {0.985, 1.0, 1.015};
  l.warpScale = 0.03175;
  l.centre = Vec2d(0.06288 - 0.03175, 0.03537);
  return l;
}
constexpr double DK2_W = 0.06288, DK2_H = 0.07074;

// A lens that folds: f'(r) = 1 - 1.2 r^3 reaches 0 at r_m = (1/1.2)^(1/3).
LensConfig foldingLens() {
  LensConfig l = dk2Lens();
  l.coefficients = {-0.3, 0.0, 0.0, 1.0};
  l.chromatic = {1.0, 1.0, 1.0};
  return l;
}

LD slopeLD(const std::array<double, 4>& k, LD r) { return 4 * LD(k[0]) * r * r * r + 3 * LD(k[1]) * r * r + 2 * LD(k[2]) * r + LD(k[3]); }
LD fLD(const std::array<double, 4>& k, LD r) { return r * (LD(k[0]) * r * r * r + LD(k[1]) * r * r + LD(k[2]) * r + LD(k[3])); }

// Reference r_m: scan f' from 0 in steps of 1e-3 up to `limit`, then bisect in long double.
// Returns +inf when f' stays positive up to `limit`.
LD referenceMonotonicRadius(const std::array<double, 4>& k, LD limit) {
  const LD step = 1e-3L;
  for (LD r = step; r <= limit; r += step) {
    if (slopeLD(k, r) <= 0) {
      LD a = r - step, b = r;
      for (int i = 0; i < 200; ++i) {
        const LD m = (a + b) / 2;
        (slopeLD(k, m) > 0 ? a : b) = m;
      }
      return b;
    }
  }
  return std::numeric_limits<LD>::infinity();
}

// Reference inverse: long-double bisection of f(r) = s on [0, hi].
LD referenceInverse(const std::array<double, 4>& k, LD s, LD hi) {
  LD a = 0, b = hi;
  for (int i = 0; i < 200; ++i) {
    const LD m = (a + b) / 2;
    (fLD(k, m) < s ? a : b) = m;
  }
  return (a + b) / 2;
}

TEST(LensDistortion, Dk2LensIsMonotonicEverywhere) {
  // f''(r) = 12(0.247) r^2 - 6(0.145) r + 2(0.103) has no real root, so f' rises from d > 0.
  EXPECT_TRUE(std::isinf(lensMonotonicRadius(dk2Lens().coefficients)));
  EXPECT_TRUE(std::isinf(referenceMonotonicRadius(dk2Lens().coefficients, 50)));
}

TEST(LensDistortion, MonotonicRadiusMatchesLongDoubleScan) {
  EXPECT_NEAR(lensMonotonicRadius(foldingLens().coefficients), std::cbrt(1.0 / 1.2), 1e-14);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), ud(0.3, 1.2);
  int finite = 0, infinite = 0;
  for (int i = 0; i < 300; ++i) {
    const std::array<double, 4> k = {u(rng), u(rng), u(rng), ud(rng)};
    const double got = lensMonotonicRadius(k);
    const LD want = referenceMonotonicRadius(k, 20);
    if (std::isinf(want)) {
      EXPECT_TRUE(got > 20) << k[0] << " " << k[1] << " " << k[2] << " " << k[3] << " got " << got;
      ++infinite;
    } else {
      EXPECT_NEAR(got, double(want), 1e-12 * std::max(1.0, double(want))) << k[0] << " " << k[1] << " " << k[2] << " " << k[3];
      ++finite;
    }
  }
  EXPECT_GT(finite, 50);   // both kinds are exercised
  EXPECT_GT(infinite, 20);
  EXPECT_EQ(lensMonotonicRadius({0.1, 0.1, 0.1, 0.0}), 0.0);  // d <= 0: no range at all
}

TEST(LensDistortion, InverseMatchesLongDoubleBisection) {
  for (const LensConfig& lens : {dk2Lens(), foldingLens()}) {
    const LensWarp w(lens, 960, 1080, DK2_W, DK2_H);
    const double rm = w.monotonicRadius();
    const double top = std::isfinite(rm) ? w.monotonicLookupRadius() : w.lookupRadius(3.0);
    for (int i = 0; i <= 1000; ++i) {
      const double s = top * i / 1000.0 * (1 - 1e-9);
      const auto r = w.panelRadius(s);
      ASSERT_TRUE(r.has_value()) << s;
      const LD want = referenceInverse(lens.coefficients, s, std::isfinite(rm) ? LD(rm) : 3.0L);
      EXPECT_NEAR(*r, double(want), 1e-12) << "s = " << s;
      EXPECT_LT(*r, rm);
    }
  }
}

TEST(LensDistortion, PointRoundTripWithinATenthOfAPixelInsideTheRange) {
  double worst = 0.0;
  for (const LensConfig& lens : {dk2Lens(), foldingLens()}) {
    const LensWarp w(lens, 960, 1080, DK2_W, DK2_H);
    for (int c = 0; c < 3; ++c)
      for (int y = 0; y <= 1080; y += 15)
        for (int x = 0; x <= 960; x += 15) {
          const Vec2d p(x, y);
          if (!w.panelInRange(p)) continue;
          const Vec2d q = w.imageFromPanel(p, c);
          const auto back = w.panelFromImage(q, c);
          ASSERT_TRUE(back.has_value()) << x << "," << y;
          worst = std::max(worst, glm::length(*back - p));
          // And the other way: image -> panel -> image.
          if (auto p2 = w.panelFromImage(p, c)) worst = std::max(worst, glm::length(w.imageFromPanel(*p2, c) - p));
        }
  }
  EXPECT_LT(worst, 0.1);
  EXPECT_LT(worst, 1e-6);  // the inverse is solved to rounding, far inside the 0.1 px requirement
  std::printf("point round trip: worst %.3g px\n", worst);
}

TEST(LensDistortion, ChannelsScaleTheLookupRadius) {
  const LensWarp w(dk2Lens(), 960, 1080, DK2_W, DK2_H);
  const Vec2d c = w.lensCentrePx();
  // Lens centre in pixels: x = 31.13 mm / (62.88 mm / 960), y = 1080 - 35.37 mm / (70.74 mm / 1080).
  EXPECT_NEAR(c.x, 0.03113 / (DK2_W / 960), 1e-9);
  EXPECT_NEAR(c.y, 540.0, 1e-9);
  const Vec2d p = c + Vec2d(300, -200);
  const double r = w.normalisedRadius(p);
  const Vec2d qr = w.imageFromPanel(p, 0), qg = w.imageFromPanel(p, 1), qb = w.imageFromPanel(p, 2);
  EXPECT_NEAR(w.normalisedRadius(qg), w.lookupRadius(r), 1e-12);
  EXPECT_NEAR(w.normalisedRadius(qr), 0.985 * w.lookupRadius(r), 1e-12);
  EXPECT_NEAR(w.normalisedRadius(qb), 1.015 * w.lookupRadius(r), 1e-12);
  // All three on the ray from the centre through p.
  for (const Vec2d& q : {qr, qg, qb}) {
    const Vec2d a = q - c, b = p - c;
    EXPECT_NEAR(a.x * b.y - a.y * b.x, 0.0, 1e-9);
  }
}

TEST(LensDistortion, IdentityLensReproducesTheImageBitForBit) {
  LensConfig l = dk2Lens();
  l.coefficients = {0, 0, 0, 1};
  l.chromatic = {1, 1, 1};
  const LensWarp w(l, 64, 48, 0.064, 0.048);
  raster::Target img;
  img.resize(64, 48);
  std::mt19937 rng(3);
  for (uint32_t& px : img.colour) px = 0xFF000000u | (rng() & 0xFFFFFFu);
  raster::Target panel;
  w.apply(img, panel);
  EXPECT_EQ(panel.colour, img.colour);
}

// Draws Gaussian dots (linear light, sigma 2 px) at `centres` into a black sRGB8 image.
raster::Target dotImage(int w, int h, const std::vector<Vec2d>& centres) {
  raster::Target t;
  t.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = 0;
      for (const Vec2d& c : centres) {
        const double dx = x + 0.5 - c.x, dy = y + 0.5 - c.y;
        v += std::exp(-(dx * dx + dy * dy) / (2 * 2.0 * 2.0));
      }
      v = std::min(v, 1.0);
      const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
      const uint32_t g = uint32_t(std::lround(s * 255));
      t.colour[size_t(y) * w + x] = 0xFF000000u | g | g << 8 | g << 16;
    }
  return t;
}

// Centroid of channel `c` in linear light in a (2 half + 1)^2 window around `at`.
Vec2d centroid(const raster::Target& t, Vec2d at, int c, int half = 9) {
  double sw = 0, sx = 0, sy = 0;
  for (int y = int(at.y) - half; y <= int(at.y) + half; ++y)
    for (int x = int(at.x) - half; x <= int(at.x) + half; ++x) {
      if (x < 0 || y < 0 || x >= t.width || y >= t.height) continue;
      const double s = ((t.colour[size_t(y) * t.width + x] >> (8 * c)) & 0xFF) / 255.0;
      const double v = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
      sw += v;
      sx += v * (x + 0.5);
      sy += v * (y + 0.5);
    }
  return sw > 0 ? Vec2d(sx / sw, sy / sw) : Vec2d(-1);
}

TEST(LensDistortion, ImageRoundTripMovesDotsLessThanATenthOfAPixel) {
  // Half the DK2's pixels over the same panel: the same lens, quicker.
  const int W = 480, H = 540;
  const LensWarp w(dk2Lens(), W, H, DK2_W, DK2_H);
  const Vec2d c = w.lensCentrePx();
  std::vector<Vec2d> dots;
  for (double r : {0.0, 60.0, 120.0, 170.0, 210.0})
    for (double a : {0.3, 2.0, 4.1})
      if (r > 0 || a == 0.3) dots.push_back(c + r * Vec2d(std::cos(a), std::sin(a)));
  const raster::Target image = dotImage(W, H, dots);
  raster::Target panel, back;
  w.apply(image, panel);
  w.unwarp(panel, back);
  double worstPanel = 0, worstBack = 0;
  for (const Vec2d& d : dots)
    for (int ch = 0; ch < 3; ++ch) {
      // On the panel each channel's dot sits where the inverse says.
      const auto onPanel = w.panelFromImage(d, ch);
      ASSERT_TRUE(onPanel.has_value());
      worstPanel = std::max(worstPanel, glm::length(centroid(panel, *onPanel, ch) - *onPanel));
      worstBack = std::max(worstBack, glm::length(centroid(back, d, ch) - d));
    }
  EXPECT_LT(worstPanel, 0.1);
  EXPECT_LT(worstBack, 0.1);
  std::printf("image round trip (warp, then unwarp): worst dot shift %.3f px; warped dots off prediction %.3f px\n",
              worstBack, worstPanel);
  // The warp really moved them: the outer dots lie about 10 px (radius 0.867 -> 0.907) further out.
  const auto outer = w.panelFromImage(dots.back(), 1);
  EXPECT_GT(glm::length(*outer - dots.back()), 8.0);
}

TEST(LensDistortion, BeyondTheMonotonicRangeItRefuses) {
  const LensWarp w(foldingLens(), 960, 1080, DK2_W, DK2_H);
  const double rm = w.monotonicRadius();
  const double sm = w.monotonicLookupRadius();
  ASSERT_NEAR(rm, std::cbrt(1.0 / 1.2), 1e-14);
  ASSERT_NEAR(sm, rm - 0.3 * rm * rm * rm * rm, 1e-14);
  // Why: past r_m the lookup folds back, two panel radii read the same image radius.
  EXPECT_NEAR(w.lookupRadius(rm - 0.1), w.lookupRadius(*w.panelRadius(w.lookupRadius(rm - 0.1))), 1e-15);
  const double beyond = 1.15;
  ASSERT_LT(w.lookupRadius(beyond), sm);
  EXPECT_LT(*w.panelRadius(w.lookupRadius(beyond)), rm);  // the inverse answers inside the range only
  // The inverse refuses lookups at or past f(r_m), and negative ones.
  EXPECT_FALSE(w.panelRadius(sm).has_value());
  EXPECT_FALSE(w.panelRadius(sm * 1.01).has_value());
  EXPECT_FALSE(w.panelRadius(-0.1).has_value());
  EXPECT_TRUE(w.panelRadius(sm * 0.999).has_value());
  const Vec2d c = w.lensCentrePx();
  const double pxPerUnit = 0.03175 / (DK2_W / 960);  // horizontal pixels per unit radius
  EXPECT_FALSE(w.panelFromImage(c + Vec2d(sm * 1.001 * pxPerUnit, 0)).has_value());
  EXPECT_TRUE(w.panelFromImage(c + Vec2d(sm * 0.999 * pxPerUnit, 0)).has_value());
  EXPECT_FALSE(w.panelInRange(c + Vec2d(rm * 1.001 * pxPerUnit, 0)));
  EXPECT_TRUE(w.panelInRange(c + Vec2d(rm * 0.999 * pxPerUnit, 0)));
  // The warp paints black exactly where the panel pixel centre is at r >= r_m.
  raster::Target white;
  white.resize(960, 1080);
  std::fill(white.colour.begin(), white.colour.end(), 0xFFFFFFFFu);
  raster::Target panel;
  w.apply(white, panel);
  int black = 0, checked = 0;
  for (int y = 0; y < 1080; y += 3)
    for (int x = 0; x < 960; x += 3) {
      const Vec2d p(x + 0.5, y + 0.5);
      const uint32_t px = panel.colour[size_t(y) * 960 + x];
      const bool inside = w.normalisedRadius(p) < rm && [&] {
        const Vec2d q = w.imageFromPanel(p, 1);
        return q.x >= 0 && q.x <= 960 && q.y >= 0 && q.y <= 1080;
      }();
      EXPECT_EQ(px, inside ? 0xFFFFFFFFu : 0xFF000000u) << x << "," << y;
      black += px == 0xFF000000u;
      ++checked;
    }
  EXPECT_GT(black, checked / 10);  // the corners beyond r_m are a real part of the panel
}

TEST(LensDistortion, ForWallNeedsALens) {
  WallConfig wall;
  wall.name = "front";
  EXPECT_THROW(LensWarp::forWall(wall), Error);
}

}  // namespace
}  // namespace cavern
