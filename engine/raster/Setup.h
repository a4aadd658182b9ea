// Triangle set-up: snapped integer edge functions, interpolation planes, per-triangle lighting.
#pragma once

#include "PipelineTypes.h"
#include "Shade.h"

namespace cavern::raster {

// Snapped coordinates beyond this many pixels from the viewport origin mean the guard-band
// clip failed (it cannot, short of a bug): such triangles are dropped, never overflowed.
inline constexpr double SNAP_LIMIT_PX = 4.0 * GUARD_BAND_PX;

// A set-up triangle, as binned: everything the tiles need, shared by every tile it touches.
// Edge k runs from vertex k to k+1 (reordered so the snapped area is positive in pixel
// coordinates, y down); E_k >= 0 at a sample means inside (the top-left bias is folded in).
// Cache-line aligned: the tiles prefetch a record line by line (Rasterizer.cpp).
struct alignas(64) TriangleRecord {
  PixelRect bounds;              // pixels whose centres lie in the snapped bounding box, in the viewport
  int32_t originX = 0, originY = 0;  // the pixel whose centre edge and plane values refer to
  int64_t edgeC[3] = {};         // E_k at the origin pixel centre, sub-pixel^2 units
  int64_t edgeA[3] = {};         // change of E_k per pixel to the right (= -dy_k * SUBPIXEL_ONE)
  int64_t edgeB[3] = {};         // change per pixel down (= dx_k * SUBPIXEL_ONE)
  int32_t edgeSubA[3] = {};      // change per sub-pixel step (-dy_k, dx_k): sample offsets
  int32_t edgeSubB[3] = {};
  // Screen-linear planes at pixel centres: value at origin, d/dx, d/dy (double, evaluated per
  // row in double and stepped across a row in float). q_k = lambda_k / w_k (perspective-correct
  // barycentrics are q_k / sum q); depth = z/w (reversed-Z n/w).
  double q[3][3] = {};
  double depth[3] = {};
  float depthMin = 0, depthMax = 0;  // range of the vertices' depths (clamps extrapolation)
  float varyings[3][VARYING_COUNT] = {};
  Vec4f colour[3];               // Flat: colour[0] for the whole triangle; Gouraud: per vertex
  uint32_t primitiveId = 0;
  uint32_t draw = 0;             // index of the draw's DrawState in the view
  bool backFacing = false;
  // Every |E_k| over the bounding box fits comfortably in 31 bits: 32-bit lanes are exact.
  bool small = false;
};

// Per draw, per view: what set-up and the tiles need besides the triangle.
struct DrawState {
  ShadeContext shade;
  ShadingModel shading = ShadingModel::Phong;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  TextureFilter filter = TextureFilter::Trilinear;
  bool flatNormals = false;  // no vertex normals: the face normal everywhere
  bool mirrored = false;
};

// Screen-space input of set-up: snapped and unsnapped pixel positions, 1/w, z/w, varyings.
struct SetupVertex {
  int64_t sx, sy;
  double px, py;
  double invW, depth;
  const float* varyings;  // VARYING_COUNT floats
};

enum class SetupResult : uint8_t {
  Ok,
  Degenerate,   // zero snapped area, w <= 0 or coordinates out of range
  WrongFacing,  // snapped area has the opposite sign to requiredSign
  NoSamples,    // covers no sample position: none in its bounding box within the viewport, or
                // (a box of at most 2 x 2 pixels, one sample at each centre) none inside
};

// Makes a SetupVertex from a clipped vertex (double clip coordinates); false when w <= 0 or the
// position is beyond SNAP_LIMIT_PX. varyings must outlive the use of out.
bool setupVertexFromClip(const ClipVertex& v, const ViewConstants& view, float* varyings,
                         SetupVertex& out) noexcept;

// Sets up triangle (a, b, c). requiredSign: 0 accepts either winding, +1 / -1 only that sign of
// the snapped area in pixel coordinates; screenSign returns the sign found. sampleReach: how far
// (in pixels, >= 0) samples lie from pixel centres, so the bounding box keeps every sample.
// Fills everything but primitiveId, draw, backFacing and colour.
SetupResult setupTriangle(const SetupVertex& a, const SetupVertex& b, const SetupVertex& c,
                          int requiredSign, const ViewConstants& view, int& screenSign,
                          TriangleRecord& out) noexcept;

// setupTriangle for an unclipped triangle straight from the transform stage (every vertex inside
// every clip plane), whose snapped area (nonzero) the caller has computed and accepted: the
// same record, without copying the vertices. Only the sign of area is used (the caller may pass
// +1 or -1). Returns Ok or NoSamples.
SetupResult setupTransformedTriangle(const TransformedVertex& a, const TransformedVertex& b,
                                     const TransformedVertex& c, int64_t area, const ViewConstants& view,
                                     TriangleRecord& out) noexcept;

// Per-triangle lighting of the Flat and Gouraud models (needs varyings and backFacing set).
void lightTriangle(const DrawState& draw, TriangleRecord& t) noexcept;

}  // namespace cavern::raster
