// Lens distortion pre-warp: turns a head-attached wall's rendered eye image into the panel image its lens needs.
//
// The model is the wall's LensConfig (cavern/display/LensConfig.h, "openhmd_poly"): with the lens
// centre C and warp_scale W on the panel (metres), a panel point p at normalised radius
// r = |p - C| / W shows the rendered image at C + chromatic[k] f(r) W (p - C) / |p - C| for channel
// k (0 red, 1 green, 2 blue), f(r) = r (a r^3 + b r^2 + c r + d): OpenHMD's lookup direction.
//
// PIXELS. The rendered image and the panel image share the wall's pixel grid (wall.pixelWidth x
// wall.pixelHeight over wall.screen.width x height metres). Pixel coordinates are continuous,
// x right, y down, (0, 0) the top-left corner of pixel (0, 0), its centre at (0.5, 0.5); the
// wall's lower-left corner is (0, height). Non-square pixels are handled (the model runs in metres).
//
// THE MONOTONIC RANGE. f is invertible on [0, r_m), r_m the smallest r > 0 where f'(r) = 4a r^3 +
// 3b r^2 + 2c r + d reaches 0 (+infinity when it never does: the DK2's lens). Beyond r_m a lookup
// radius is reached from more than one panel radius (the image folds), so:
//   - apply() paints panel pixels whose centre lies at r >= r_m black (it refuses to fold);
//   - panelFromImage() returns nothing for image points whose channel-scaled radius
//     |q - C| / (W chromatic[k]) is >= f(r_m) (no panel point inside the range shows them);
//   - imageFromPanel() is the plain formula everywhere (it is single-valued); panelInRange() says
//     whether a panel point is inside the range.
//
// SAMPLING (apply, unwarp). Bilinear, per channel at that channel's lookup point, in linear light:
// the four sRGB8 texels are decoded (exact sRGB curve), blended, and re-encoded through a
// 65536-entry table (within 0.05 of an 8-bit step of exact rounding). Where the green lookup point
// falls outside the rendered image ([0, width] x [0, height]) the panel pixel is black, as in
// OpenHMD; otherwise each channel clamps to the edge texels. Alpha is written 255.
#pragma once

#include <array>
#include <optional>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/LensConfig.h"
#include "cavern/math/Types.h"
#include "cavern/raster/RasterTypes.h"

namespace cavern {

class LensWarp {
public:
  // The lens on a wall of widthPx x heightPx pixels over widthM x heightM metres.
  LensWarp(const LensConfig& lens, int widthPx, int heightPx, double widthM, double heightM);
  // The lens of a wall (wall.lens must be set; throws Error naming the wall otherwise).
  static LensWarp forWall(const WallConfig& wall);

  const LensConfig& lens() const noexcept { return mLens; }
  int width() const noexcept { return mWidth; }
  int height() const noexcept { return mHeight; }

  // The model on normalised radii (green channel; channel k scales the result by chromatic[k]).
  double lookupRadius(double r) const noexcept;   // f(r)
  double lookupSlope(double r) const noexcept;    // f'(r)
  double monotonicRadius() const noexcept { return mMonotonicRadius; }      // r_m (may be +inf)
  double monotonicLookupRadius() const noexcept { return mMonotonicLookup; }  // f(r_m) (may be +inf)
  // The r in [0, r_m) with f(r) = lookup; nothing when lookup < 0 or lookup >= f(r_m).
  std::optional<double> panelRadius(double lookup) const noexcept;

  // The lens centre and the normalised radius of a point, in the pixel coordinates above.
  Vec2d lensCentrePx() const noexcept { return mCentrePx; }
  double normalisedRadius(Vec2d px) const noexcept;
  bool panelInRange(Vec2d panelPx) const noexcept { return normalisedRadius(panelPx) < mMonotonicRadius; }

  // Forward (the warp): where panel point panelPx reads the rendered image, for channel 0..2.
  Vec2d imageFromPanel(Vec2d panelPx, int channel = 1) const noexcept;
  // Inverse: the panel point inside the monotonic range that shows rendered-image point imagePx
  // in this channel; nothing beyond the range (see above).
  std::optional<Vec2d> panelFromImage(Vec2d imagePx, int channel = 1) const noexcept;

  // The pre-warp: panel = warp(rendered) for panel rows [rowBegin, rowEnd) (so callers may split
  // the rows over threads; rows outside are left as they are). `panel` must already be
  // width() x height() (apply() without rows resizes it and does every row). `rendered` must be
  // width() x height(). No allocation in the row form; never throws.
  void apply(const raster::Target& rendered, raster::Target& panel) const;
  void apply(const raster::Target& rendered, raster::Target& panel, int rowBegin, int rowEnd) const noexcept;
  // The inverse resample (what the eye sees through the lens, for checks): image pixel q takes
  // the panel at panelFromImage(q, k) per channel; black where that is nothing.
  void unwarp(const raster::Target& panel, raster::Target& image) const;

private:
  LensConfig mLens;
  int mWidth, mHeight;
  double mPitchX, mPitchY;     // metres per pixel
  Vec2d mCentrePx;             // lens centre, pixel coordinates
  double mMonotonicRadius;     // r_m
  double mMonotonicLookup;     // f(r_m)
};

// The smallest r > 0 where f'(r) = 4a r^3 + 3b r^2 + 2c r + d reaches 0 for coefficients
// {a, b, c, d} with d > 0 (+infinity when it never does; 0 when d <= 0).
double lensMonotonicRadius(const std::array<double, 4>& coefficients) noexcept;

}  // namespace cavern
