// Triangle set-up: snapping to the sub-pixel grid, integer edge functions, interpolation planes.
#include "Setup.h"

#include <cmath>

namespace cavern::raster {

namespace {

constexpr int64_t ONE = SUBPIXEL_ONE;
constexpr int64_t HALF = SUBPIXEL_ONE / 2;

// floor(a / b) and ceil(a / b) for b > 0 and any sign of a.
int64_t floorDiv(int64_t a, int64_t b) noexcept { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int64_t ceilDiv(int64_t a, int64_t b) noexcept { return -floorDiv(-a, b); }

int clampInt(int64_t v, int lo, int hi) noexcept { return int(v < lo ? lo : (v > hi ? hi : v)); }

}  // namespace

SetupResult setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          int requiredSign, const ViewConstants& view, SetupTriangle& t) noexcept {
  const ClipVertex* in[3] = {&a, &b, &c};
  const double halfWidth = 0.5 * view.width, halfHeight = 0.5 * view.height;
  double px[3], py[3];
  int64_t sx[3], sy[3];
  for (int i = 0; i < 3; ++i) {
    const double w = in[i]->w;
    if (!(w > 0.0)) return SetupResult::Degenerate;
    px[i] = (in[i]->x / w + 1.0) * halfWidth;
    py[i] = (1.0 - in[i]->y / w) * halfHeight;
    if (!(std::fabs(px[i]) <= SNAP_LIMIT_PX && std::fabs(py[i]) <= SNAP_LIMIT_PX))
      return SetupResult::Degenerate;
    sx[i] = int64_t(std::nearbyint(px[i] * double(ONE)));
    sy[i] = int64_t(std::nearbyint(py[i] * double(ONE)));
  }
  const int64_t area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
  if (area == 0) return SetupResult::Degenerate;
  const int sign = area > 0 ? 1 : -1;
  t.screenSign = sign;
  if (requiredSign != 0 && sign != requiredSign) return SetupResult::WrongFacing;

  // Rasterize with a positive area: swap vertices 1 and 2 of a negative one.
  const int order[3] = {0, sign > 0 ? 1 : 2, sign > 0 ? 2 : 1};

  // Pixels whose centres (ONE i + HALF) lie in the snapped bounding box, clipped to the viewport.
  int64_t minX = sx[0], maxX = sx[0], minY = sy[0], maxY = sy[0];
  for (int i = 1; i < 3; ++i) {
    minX = sx[i] < minX ? sx[i] : minX;
    maxX = sx[i] > maxX ? sx[i] : maxX;
    minY = sy[i] < minY ? sy[i] : minY;
    maxY = sy[i] > maxY ? sy[i] : maxY;
  }
  t.bounds.x0 = clampInt(ceilDiv(minX - HALF, ONE), 0, view.width);
  t.bounds.x1 = clampInt(floorDiv(maxX - HALF, ONE) + 1, 0, view.width);
  t.bounds.y0 = clampInt(ceilDiv(minY - HALF, ONE), 0, view.height);
  t.bounds.y1 = clampInt(floorDiv(maxY - HALF, ONE) + 1, 0, view.height);
  if (t.bounds.empty()) return SetupResult::NoSamples;
  t.originX = t.bounds.x0;
  t.originY = t.bounds.y0;

  // Edge k runs from vertex k to vertex k+1 (after reordering); inside is E > 0.
  const int64_t originSx = ONE * t.originX + HALF, originSy = ONE * t.originY + HALF;
  for (int k = 0; k < 3; ++k) {
    const int i = order[k], j = order[(k + 1) % 3];
    const int64_t dx = sx[j] - sx[i], dy = sy[j] - sy[i];
    // Top-left rule in pixel coordinates (y down) with a positive area: a left edge goes up
    // (dy < 0), a top edge is horizontal going right. Other edges exclude centres on them.
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    EdgeFunction& e = t.edges[k];
    e.atOrigin = dx * (originSy - sy[i]) - dy * (originSx - sx[i]) - (topLeft ? 0 : 1);
    e.stepX = -dy * ONE;
    e.stepY = dx * ONE;
  }

  // Interpolation planes from the unsnapped positions (the true geometry); from the snapped ones
  // when snapping changed the sign of a sliver's area or the unsnapped area vanished.
  double qx[3], qy[3];
  for (int k = 0; k < 3; ++k) {
    qx[k] = px[order[k]];
    qy[k] = py[order[k]];
  }
  double areaD = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  if (!(areaD > 0.0) || !std::isfinite(areaD)) {
    for (int k = 0; k < 3; ++k) {
      qx[k] = double(sx[order[k]]) / double(ONE);
      qy[k] = double(sy[order[k]]) / double(ONE);
    }
    areaD = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  }
  const double ox = t.originX + 0.5, oy = t.originY + 0.5;
  const double invArea = 1.0 / areaD;
  t.depth = LinearPlane{};
  float depthMin = 0, depthMax = 0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    // lambda_k is 1 at vertex k and 0 on the opposite edge (k1, k2).
    const double lambdaAtOrigin =
        ((qx[k1] - ox) * (qy[k2] - oy) - (qx[k2] - ox) * (qy[k1] - oy)) * invArea;
    const double lambdaDx = (qy[k1] - qy[k2]) * invArea;
    const double lambdaDy = (qx[k2] - qx[k1]) * invArea;
    const ClipVertex& v = *in[order[k]];
    const double invW = 1.0 / v.w;
    t.q[k] = LinearPlane{lambdaAtOrigin * invW, lambdaDx * invW, lambdaDy * invW};
    const double depth = v.z * invW;
    t.depth.atOrigin += lambdaAtOrigin * depth;
    t.depth.dx += lambdaDx * depth;
    t.depth.dy += lambdaDy * depth;
    const float depthF = float(depth);
    depthMin = k == 0 || depthF < depthMin ? depthF : depthMin;
    depthMax = k == 0 || depthF > depthMax ? depthF : depthMax;
    for (int m = 0; m < VARYING_COUNT; ++m) t.varyings[k][m] = float(v.varyings[m]);
  }
  t.depthMin = depthMin;
  t.depthMax = depthMax;
  return SetupResult::Ok;
}

}  // namespace cavern::raster
