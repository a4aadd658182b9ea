// Plain data passed between the rasterizer's stages: transformed and clipped vertices, view constants.
#pragma once

#include <array>
#include <cstdint>

#include "cavern/math/Types.h"
#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

// Per-vertex values interpolated across a triangle: eye position (3), eye normal (3), uv (2).
inline constexpr int VARYING_COUNT = 8;
inline constexpr int VARYING_EYE_POSITION = 0;
inline constexpr int VARYING_EYE_NORMAL = 3;
inline constexpr int VARYING_UV = 6;

// Outcode bits of a clip-space vertex: which half-spaces it lies outside of.
enum OutcodeBit : uint32_t {
  OUT_NEAR = 1u << 0,          // w - z < 0: in front of the near plane (closer than n)
  OUT_GUARD_LEFT = 1u << 1,    // Gx w + x < 0
  OUT_GUARD_RIGHT = 1u << 2,   // Gx w - x < 0
  OUT_GUARD_BOTTOM = 1u << 3,  // Gy w + y < 0
  OUT_GUARD_TOP = 1u << 4,     // Gy w - y < 0
  OUT_LEFT = 1u << 5,          // w + x < 0 (left of the viewport)
  OUT_RIGHT = 1u << 6,         // w - x < 0
  OUT_BOTTOM = 1u << 7,        // w + y < 0
  OUT_TOP = 1u << 8,           // w - y < 0
};
// A triangle whose three vertices share one of these bits is entirely invisible.
inline constexpr uint32_t OUT_REJECT_MASK = OUT_NEAR | OUT_LEFT | OUT_RIGHT | OUT_BOTTOM | OUT_TOP;
// A triangle with a vertex outside one of these planes must be clipped before snapping.
inline constexpr uint32_t OUT_CLIP_MASK =
    OUT_NEAR | OUT_GUARD_LEFT | OUT_GUARD_RIGHT | OUT_GUARD_BOTTOM | OUT_GUARD_TOP;
// The clip planes, in the order the clipper applies them (bit i of OUT_CLIP_MASK order).
inline constexpr int CLIP_PLANE_COUNT = 5;

// A vertex after the transform stage (float, as streamed). The screen fields are valid only
// when the vertex is inside every clip plane (outcode & OUT_CLIP_MASK == 0): then w >= n > 0;
// otherwise they hold no meaning. The fields culling reads come first (one cache line for a culled
// triangle's vertex); the varyings are in set-up's order, so set-up reads them in place.
struct TransformedVertex {
  uint32_t outcode = 0;     // OutcodeBit set
  int32_t sx = 0, sy = 0;   // snapped pixel position, 1/SUBPIXEL_ONE px (pixel (0,0) top-left)
  double px = 0, py = 0;    // unsnapped pixel position (interpolation planes use the true geometry)
  double invW = 0, depth = 0;  // 1 / w and z / w (reversed-Z depth), double
  // VARYING_* layout: eye position (eye frame, metres), eye normal (eye frame, not normalized;
  // zero when the draw has no normals), uv.
  float varyings[VARYING_COUNT] = {};
  // No clip-frame position: only clipped triangles need it, and they recompute it from the
  // model position (VertexTransform.h's clipFromModelPoint, bit-identical to the stage's lanes).
};

// A vertex inside the clipper and triangle set-up (double: intersections must be reproducible).
// Trivially constructible on purpose: the clipper's scratch arrays are not cleared per triangle.
struct ClipVertex {
  double x, y, z, w;  // clip frame
  double varyings[VARYING_COUNT];
};

// Everything the stages need to know about the view, derived once per render.
struct ViewConstants {
  Mat4f clipFromEye{1.0f};
  int width = 0;                // viewport, pixels
  int height = 0;
  double guardX = 1.0;          // |x| <= guardX w keeps |px - centre| <= GUARD_BAND_PX
  double guardY = 1.0;
  // Frustum planes in the eye frame, (normal, offset) with unit normals pointing inside:
  // near, left, right, bottom, top. No far plane (infinite far).
  std::array<Vec4d, 5> eyePlanes{};
  ShadingMode mode = ShadingMode::Lit;
  bool writeSurface = false;
  bool writeIds = false;  // the target wants primitive ids (else the tiles keep none)
  int samples = 1;
  // Largest |offset| of a sample from its pixel centre, sub-pixel units (0 for one sample).
  int32_t sampleReach = 0;
  int32_t sampleSubX[MAX_SAMPLES] = {}, sampleSubY[MAX_SAMPLES] = {};  // offsets, sub-pixel units
  float sampleX[MAX_SAMPLES] = {}, sampleY[MAX_SAMPLES] = {};          // offsets, pixels
};

// Signed distance-like value of a clip vertex to clip plane `plane` (0..4, OUT_CLIP_MASK order);
// >= 0 is inside. The transform stage's outcodes and the clipper both use exactly this.
inline double clipPlaneDistance(int plane, double x, double y, double z, double w,
                                const ViewConstants& view) noexcept {
  switch (plane) {
    case 0: return w - z;
    case 1: return view.guardX * w + x;
    case 2: return view.guardX * w - x;
    case 3: return view.guardY * w + y;
    default: return view.guardY * w - y;
  }
}

// Pixel position of a clip-space point, (x/w + 1) W/2 and (1 - y/w) H/2, in double; the one
// formula both the transform stage and the clipped-polygon set-up use (so they snap alike).
inline void pixelFromClip(double x, double y, double w, const ViewConstants& view, double& px,
                          double& py) noexcept {
  px = (x / w + 1.0) * (0.5 * view.width);
  py = (1.0 - y / w) * (0.5 * view.height);
}

// A pixel rectangle [x0, x1) x [y0, y1) in viewport pixels.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const noexcept { return x0 >= x1 || y0 >= y1; }
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) noexcept {
  PixelRect r;
  r.x0 = a.x0 > b.x0 ? a.x0 : b.x0;
  r.y0 = a.y0 > b.y0 ? a.y0 : b.y0;
  r.x1 = a.x1 < b.x1 ? a.x1 : b.x1;
  r.y1 = a.y1 < b.y1 ? a.y1 : b.y1;
  return r;
}

}  // namespace cavern::raster
