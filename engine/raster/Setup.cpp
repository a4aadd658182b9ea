// Triangle set-up: snapping to the sub-pixel grid, integer edge functions, interpolation planes.
// The set-up kernel (SetupKernel.h) is compiled here and in Rasterizer.cpp, with the raster SIMD flags.
#include "Setup.h"
#include "SetupKernel.h"

#include <cmath>

namespace cavern::raster {

using namespace setup_kernel;

bool setupVertexFromClip(const ClipVertex& v, const ViewConstants& view, float* varyings,
                         SetupVertex& out) noexcept {
  if (!(v.w > 0.0)) return false;
  double px, py;
  pixelFromClip(v.x, v.y, v.w, view, px, py);
  if (!(std::fabs(px) <= SNAP_LIMIT_PX && std::fabs(py) <= SNAP_LIMIT_PX)) return false;
  out.px = px;
  out.py = py;
  out.sx = int64_t(std::nearbyint(px * double(ONE)));
  out.sy = int64_t(std::nearbyint(py * double(ONE)));
  out.invW = 1.0 / v.w;
  out.depth = v.z / v.w;
  for (int m = 0; m < VARYING_COUNT; ++m) varyings[m] = float(v.varyings[m]);
  out.varyings = varyings;
  return true;
}

SetupResult setupTriangle(const SetupVertex& a, const SetupVertex& b, const SetupVertex& c,
                          int requiredSign, const ViewConstants& view, int& screenSign,
                          TriangleRecord& t) noexcept {
  const int64_t area = (b.sx - a.sx) * (c.sy - a.sy) - (c.sx - a.sx) * (b.sy - a.sy);
  if (area == 0) return SetupResult::Degenerate;
  return setupWithArea(a, b, c, area, requiredSign, view, screenSign, t);
}

SetupResult setupTransformedTriangle(const TransformedVertex& a, const TransformedVertex& b,
                                     const TransformedVertex& c, int64_t area, const ViewConstants& view,
                                     TriangleRecord& t) noexcept {
  int screenSign = 0;
  return setupWithArea(a, b, c, area, 0, view, screenSign, t);
}

namespace {

Vec3f varyingVec3(const float* v, int at) noexcept { return Vec3f(v[at], v[at + 1], v[at + 2]); }

Vec3f unitOr(const Vec3f& n, const Vec3f& fallback) noexcept {
  const float len = glm::length(n);
  return len > 0.0f && std::isfinite(len) ? n / len : fallback;
}

}  // namespace

void lightTriangle(const DrawState& d, TriangleRecord& t) noexcept {
  const float flip = t.backFacing ? -1.0f : 1.0f;
  if (d.shading == ShadingModel::Flat) {
    Vec3f centroid(0.0f);
    for (int k = 0; k < 3; ++k) centroid += varyingVec3(t.varyings[k], VARYING_EYE_POSITION) / 3.0f;
    // The geometric face normal, turned to the side the eye sees (the rendered side).
    const Vec3f p0 = varyingVec3(t.varyings[0], VARYING_EYE_POSITION);
    Vec3f face = glm::cross(varyingVec3(t.varyings[1], VARYING_EYE_POSITION) - p0,
                            varyingVec3(t.varyings[2], VARYING_EYE_POSITION) - p0);
    if (glm::dot(face, centroid) > 0.0f) face = -face;
    const float pLen = glm::length(centroid);
    const Vec3f towardsEye = pLen > 0.0f ? -centroid / pLen : Vec3f(0.0f, 0.0f, 1.0f);
    const Vec3f n = unitOr(face, towardsEye);
    t.colour[0] = lightSurface(d.shade, d.shade.baseColour, centroid, n);
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3f p = varyingVec3(t.varyings[k], VARYING_EYE_POSITION);
    const float pLen = glm::length(p);
    const Vec3f towardsEye = pLen > 0.0f ? -p / pLen : Vec3f(0.0f, 0.0f, 1.0f);
    const Vec3f n = unitOr(varyingVec3(t.varyings[k], VARYING_EYE_NORMAL) * flip, towardsEye);
    t.colour[k] = lightSurface(d.shade, d.shade.baseColour, p, n);
  }
}

}  // namespace cavern::raster
