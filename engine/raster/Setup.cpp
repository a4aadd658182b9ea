// Triangle set-up: snapping to the sub-pixel grid, integer edge functions, interpolation planes.
#include "Setup.h"

#include <cmath>
#include <cstring>

namespace cavern::raster {

namespace {

constexpr int64_t ONE = SUBPIXEL_ONE;
constexpr int64_t HALF = SUBPIXEL_ONE / 2;

// floor(a / ONE) and ceil(a / ONE) for any sign of a (ONE is a power of two; >> of a negative
// value is arithmetic in C++20).
int64_t floorDivOne(int64_t a) noexcept { return a >> SUBPIXEL_BITS; }
int64_t ceilDivOne(int64_t a) noexcept { return -((-a) >> SUBPIXEL_BITS); }

typedef double vd4 __attribute__((vector_size(32)));
vd4 splatd(double a) noexcept { return vd4{a, a, a, a}; }

int clampInt(int64_t v, int lo, int hi) noexcept { return int(v < lo ? lo : (v > hi ? hi : v)); }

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

  // Pixels with a sample (centre + offset within sampleReach) in the snapped bounding box.
  int64_t minX = v[0]->sx, maxX = v[0]->sx, minY = v[0]->sy, maxY = v[0]->sy;
  for (int i = 1; i < 3; ++i) {
    const int64_t x = v[i]->sx, y = v[i]->sy;
    minX = x < minX ? x : minX;
    maxX = x > maxX ? x : maxX;
    minY = y < minY ? y : minY;
    maxY = y > maxY ? y : maxY;
  }
  const int64_t reach = view.sampleReach;
  t.bounds.x0 = clampInt(ceilDivOne(minX - HALF - reach), 0, view.width);
  t.bounds.x1 = clampInt(floorDivOne(maxX - HALF + reach) + 1, 0, view.width);
  t.bounds.y0 = clampInt(ceilDivOne(minY - HALF - reach), 0, view.height);
  t.bounds.y1 = clampInt(floorDivOne(maxY - HALF + reach) + 1, 0, view.height);
  if (t.bounds.empty()) return SetupResult::NoSamples;
  t.originX = t.bounds.x0;
  t.originY = t.bounds.y0;
  t.small = (maxX - minX) <= SMALL_TRIANGLE_PX * ONE && (maxY - minY) <= SMALL_TRIANGLE_PX * ONE;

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
