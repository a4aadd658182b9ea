// Triangle set-up: snapping to the sub-pixel grid, integer edge functions, interpolation planes.
#pragma once

#include "PipelineTypes.h"

namespace cavern::raster {

// Snapped coordinates beyond this many pixels from the viewport origin mean the guard-band
// clip failed (it cannot, short of a bug): such triangles are dropped, never overflowed.
inline constexpr double SNAP_LIMIT_PX = 4.0 * GUARD_BAND_PX;

// An edge function E(p) = (b - a) x (p - a) on the snapped grid (units: sub-pixel^2), with the
// top-left fill-rule bias folded in: a pixel centre is covered when all three values are >= 0.
struct EdgeFunction {
  int64_t atOrigin = 0;  // at the centre of pixel (SetupTriangle::originX, originY)
  int64_t stepX = 0;     // change per pixel to the right
  int64_t stepY = 0;     // change per pixel down
};

// A function linear in screen space, a + dx (x - originX) + dy (y - originY) at pixel centres.
struct LinearPlane {
  double atOrigin = 0, dx = 0, dy = 0;
};

struct SetupTriangle {
  PixelRect bounds;          // pixels whose centres lie in the snapped bounding box, in the viewport
  int originX = 0, originY = 0;  // pixel whose centre the edge and plane values refer to
  EdgeFunction edges[3];
  LinearPlane depth;         // z/w (reversed-Z n/w), screen-linear
  float depthMin = 0, depthMax = 0;  // range of the vertices' depths (clamps extrapolation)
  LinearPlane q[3];          // lambda_i / w_i: perspective-correct barycentrics are q_i / sum(q)
  float varyings[3][VARYING_COUNT] = {};
  int screenSign = 0;        // sign of the snapped area in pixel coordinates (y down) as given
  uint32_t primitiveId = 0;
  bool backFacing = false;
};

enum class SetupResult : uint8_t {
  Ok,
  Degenerate,   // zero snapped area, w <= 0 or coordinates out of range
  WrongFacing,  // snapped area has the opposite sign to requiredSign
  NoSamples,    // covers no pixel centre of the viewport's bounding box
};

// Sets up triangle (a, b, c). requiredSign: 0 accepts either winding, +1 / -1 only that sign of
// the snapped area in pixel coordinates. Vertices must have w > 0 (clipped against near).
SetupResult setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          int requiredSign, const ViewConstants& view, SetupTriangle& out) noexcept;

inline int64_t edgeAt(const EdgeFunction& e, const SetupTriangle& t, int x, int y) noexcept {
  return e.atOrigin + int64_t(x - t.originX) * e.stepX + int64_t(y - t.originY) * e.stepY;
}

inline double planeAt(const LinearPlane& p, const SetupTriangle& t, int x, int y) noexcept {
  return p.atOrigin + p.dx * double(x - t.originX) + p.dy * double(y - t.originY);
}

}  // namespace cavern::raster
