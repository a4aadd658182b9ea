// Triangle set-up: snapping to the sub-pixel grid, integer edge functions, interpolation planes.
#include "Setup.h"

#include <cmath>
#include <cstring>

namespace cavern::raster {

namespace {

constexpr int64_t ONE = SUBPIXEL_ONE;
constexpr int64_t HALF = SUBPIXEL_ONE / 2;

typedef double vd4 __attribute__((vector_size(32)));
typedef int32_t vi4 __attribute__((vector_size(16)));
vd4 splatd(double a) noexcept { return vd4{a, a, a, a}; }
vi4 vmin(vi4 a, vi4 b) noexcept { return a < b ? a : b; }
vi4 vmax(vi4 a, vi4 b) noexcept { return a > b ? a : b; }

// (sx, sy, -sx, -sy) of a vertex: the lanes whose minimum over a triangle is its bounding box.
template <class V>
vi4 corners(const V& v) noexcept {
  const int32_t x = int32_t(v.sx), y = int32_t(v.sy);
  return vi4{x, y, -x, -y};
}

}  // namespace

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

namespace {

// Set-up of (a, b, c) whose snapped area (nonzero) is known; V is SetupVertex or
// TransformedVertex (the same fields: sx, sy, px, py, invW, depth, varyings).
template <class V>
SetupResult setupWithArea(const V& a, const V& b, const V& c, int64_t area, int requiredSign,
                          const ViewConstants& view, int& screenSign, TriangleRecord& t) noexcept {
  const int sign = area > 0 ? 1 : -1;
  screenSign = sign;
  if (requiredSign != 0 && sign != requiredSign) return SetupResult::WrongFacing;

  // Rasterize with a positive area: swap vertices 1 and 2 of a negative one.
  const V* v[3] = {&a, sign > 0 ? &b : &c, sign > 0 ? &c : &b};

  // Pixels with a sample (centre + offset within sampleReach) in the snapped bounding box, its
  // four sides in the lanes of one vector: m = (minX, minY, -maxX, -maxY), then
  //   x0 = ceil((minX - HALF - reach) / ONE)      = -((HALF + reach - minX) >> SUBPIXEL_BITS)
  //   x1 = floor((maxX - HALF + reach) / ONE) + 1 = ((reach - HALF - (-maxX)) >> SUBPIXEL_BITS) + 1
  // (>> of a negative value is arithmetic), clamped to the viewport. 32 bits hold every term:
  // snapped coordinates are within SNAP_LIMIT_PX * ONE = 2^25.
  const vi4 p0 = corners(*v[0]), p1 = corners(*v[1]), p2 = corners(*v[2]);
  const vi4 m = vmin(vmin(p0, p1), p2);
  const int32_t reach = view.sampleReach, half = int32_t(HALF);
  const vi4 s = (vi4{half + reach, half + reach, reach - half, reach - half} - m) >> SUBPIXEL_BITS;
  const vi4 box = vmin(vmax(s * vi4{-1, -1, 1, 1} + vi4{0, 0, 1, 1}, vi4{0, 0, 0, 0}),
                       vi4{view.width, view.height, view.width, view.height});
  t.bounds.x0 = box[0];
  t.bounds.y0 = box[1];
  t.bounds.x1 = box[2];
  t.bounds.y1 = box[3];
  if (t.bounds.empty()) return SetupResult::NoSamples;
  t.originX = t.bounds.x0;
  t.originY = t.bounds.y0;
  t.small = -m[2] - m[0] <= SMALL_TRIANGLE_PX * SUBPIXEL_ONE && -m[3] - m[1] <= SMALL_TRIANGLE_PX * SUBPIXEL_ONE;

  const int64_t originSx = ONE * t.originX + HALF, originSy = ONE * t.originY + HALF;
  for (int k = 0; k < 3; ++k) {
    const V& p = *v[k];
    const V& q = *v[k == 2 ? 0 : k + 1];
    const int64_t dx = int64_t(q.sx) - p.sx, dy = int64_t(q.sy) - p.sy;
    // Top-left rule in pixel coordinates (y down) with a positive area: a left edge goes up
    // (dy < 0), a top edge is horizontal going right. Other edges exclude samples on them.
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    t.edgeC[k] = dx * (originSy - p.sy) - dy * (originSx - p.sx) - (topLeft ? 0 : 1);
    t.edgeA[k] = -dy * ONE;
    t.edgeB[k] = dx * ONE;
    t.edgeSubA[k] = int32_t(-dy);
    t.edgeSubB[k] = int32_t(dx);
  }

  // Interpolation planes from the unsnapped positions (the true geometry); from the snapped ones
  // when snapping changed the sign of a sliver's area or the unsnapped area vanished.
  double qx[3], qy[3];
  for (int k = 0; k < 3; ++k) {
    qx[k] = v[k]->px;
    qy[k] = v[k]->py;
  }
  double areaD = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  if (!(areaD > 0.0) || !std::isfinite(areaD)) {
    for (int k = 0; k < 3; ++k) {
      qx[k] = double(v[k]->sx) / double(ONE);
      qy[k] = double(v[k]->sy) / double(ONE);
    }
    areaD = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  }
  const double ox = t.originX + 0.5, oy = t.originY + 0.5;
  const double invArea = 1.0 / areaD;
  // lambda_k is 1 at vertex k and 0 on the opposite edge (k1, k2) = (k + 1, k + 2) mod 3: the
  // three k in the lanes of one vector (each lane the scalar formula, so bit for bit the same).
  // (Lane 3 repeats lane 0: a zero there makes GCC emit a register-to-register vmovq, which
  // valgrind 3.19 cannot decode, and the benchmarks count instructions under callgrind.)
  const vd4 X1 = {qx[1], qx[2], qx[0], qx[1]}, X2 = {qx[2], qx[0], qx[1], qx[2]};
  const vd4 Y1 = {qy[1], qy[2], qy[0], qy[1]}, Y2 = {qy[2], qy[0], qy[1], qy[2]};
  const vd4 OX = splatd(ox), OY = splatd(oy), IA = splatd(invArea);
  const vd4 lambdaAtOrigin = ((X1 - OX) * (Y2 - OY) - (X2 - OX) * (Y1 - OY)) * IA;
  const vd4 lambdaDx = (Y1 - Y2) * IA;
  const vd4 lambdaDy = (X2 - X1) * IA;
  const vd4 invW = {v[0]->invW, v[1]->invW, v[2]->invW, v[0]->invW};
  const vd4 depth = {v[0]->depth, v[1]->depth, v[2]->depth, v[0]->depth};
  const vd4 q0 = lambdaAtOrigin * invW, q1 = lambdaDx * invW, q2 = lambdaDy * invW;
  const vd4 d0 = lambdaAtOrigin * depth, d1 = lambdaDx * depth, d2 = lambdaDy * depth;
  for (int k = 0; k < 3; ++k) {
    t.q[k][0] = q0[k];
    t.q[k][1] = q1[k];
    t.q[k][2] = q2[k];
  }
  // Summed in vertex order from 0.0, as a scalar loop would.
  t.depth[0] = ((0.0 + d0[0]) + d0[1]) + d0[2];
  t.depth[1] = ((0.0 + d1[0]) + d1[1]) + d1[2];
  t.depth[2] = ((0.0 + d2[0]) + d2[1]) + d2[2];
  float depthMin = 0, depthMax = 0;
  for (int k = 0; k < 3; ++k) {
    const float depthF = float(v[k]->depth);
    depthMin = k == 0 || depthF < depthMin ? depthF : depthMin;
    depthMax = k == 0 || depthF > depthMax ? depthF : depthMax;
    std::memcpy(t.varyings[k], &v[k]->varyings[0], sizeof t.varyings[k]);
  }
  t.depthMin = depthMin;
  t.depthMax = depthMax;
  return SetupResult::Ok;
}

}  // namespace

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
