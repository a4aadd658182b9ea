// The spec's set-up formulas for a record's bounding box terms, edge functions (top-left rule
// folded in), double interpolation planes, varyings and depth range, evaluated one scalar at a
// time: shared by the white-box set-up tests (each checks its bounding box its own way first).
#pragma once

#include <algorithm>
#include <cmath>

#include "../../../engine/raster/Setup.h"
#include "StageTestUtil.h"

namespace rastertest {

inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The snapped vertices' extremes (sub-pixel units).
struct SnappedBox {
  int64_t minX, maxX, minY, maxY;
};
inline SnappedBox snappedBox(const TransformedVertex* v[3]) {
  SnappedBox b{v[0]->sx, v[0]->sx, v[0]->sy, v[0]->sy};
  for (int i = 1; i < 3; ++i) {
    b.minX = std::min<int64_t>(b.minX, v[i]->sx);
    b.maxX = std::max<int64_t>(b.maxX, v[i]->sx);
    b.minY = std::min<int64_t>(b.minY, v[i]->sy);
    b.maxY = std::max<int64_t>(b.maxY, v[i]->sy);
  }
  return b;
}

// Triangle (tv[0], tv[1], tv[2]) set up through both entry points: the transformed vertices, and
// the same values as SetupVertex (the clipped-polygon path). area: its snapped area, nonzero.
struct SetUpBothWays {
  SetupResult fromTransformed, fromClipped;
  TriangleRecord transformed, clipped;
  int sign = 0;        // the clipped path's screen sign
  const TransformedVertex* ordered[3];  // tv ordered to a positive area, as set-up orders it
};
inline int64_t snappedArea(const TransformedVertex (&tv)[3]) {
  const TransformedVertex &a = tv[0], &b = tv[1], &c = tv[2];
  return (int64_t(b.sx) - a.sx) * (int64_t(c.sy) - a.sy) - (int64_t(c.sx) - a.sx) * (int64_t(b.sy) - a.sy);
}
inline void setUpBothWays(const TransformedVertex (&tv)[3], int64_t area, const ViewConstants& view, SetUpBothWays& r) {
  r.fromTransformed = setupTransformedTriangle(tv[0], tv[1], tv[2], area, view, r.transformed);
  SetupVertex sv[3];
  for (int i = 0; i < 3; ++i) sv[i] = SetupVertex{tv[i].sx, tv[i].sy, tv[i].px, tv[i].py, tv[i].invW, tv[i].depth, tv[i].varyings};
  r.fromClipped = setupTriangle(sv[0], sv[1], sv[2], 0, view, r.sign, r.clipped);
  r.ordered[0] = &tv[0];
  r.ordered[1] = area > 0 ? &tv[1] : &tv[2];
  r.ordered[2] = area > 0 ? &tv[2] : &tv[1];
}

// t is the record set up from v (ordered to a positive snapped area); its bounds and origin are
// already checked.
inline void expectEdgesAndPlanes(const TransformedVertex* v[3], const TriangleRecord& t) {
  const int64_t half = SUB / 2;
  const int64_t osx = SUB * t.originX + half, osy = SUB * t.originY + half;
  for (int k = 0; k < 3; ++k) {
    const TransformedVertex& p = *v[k];
    const TransformedVertex& q = *v[(k + 1) % 3];
    const int64_t dx = int64_t(q.sx) - p.sx, dy = int64_t(q.sy) - p.sy;
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    EXPECT_EQ(t.edgeC[k], dx * (osy - p.sy) - dy * (osx - p.sx) - (topLeft ? 0 : 1));
    EXPECT_EQ(t.edgeA[k], -dy * SUB);
    EXPECT_EQ(t.edgeB[k], dx * SUB);
    EXPECT_EQ(t.edgeSubA[k], int32_t(-dy));
    EXPECT_EQ(t.edgeSubB[k], int32_t(dx));
  }
  double qx[3], qy[3];
  for (int k = 0; k < 3; ++k) {
    qx[k] = v[k]->px;
    qy[k] = v[k]->py;
  }
  double area = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  if (!(area > 0.0) || !std::isfinite(area)) {
    for (int k = 0; k < 3; ++k) {
      qx[k] = double(v[k]->sx) / double(SUB);
      qy[k] = double(v[k]->sy) / double(SUB);
    }
    area = (qx[1] - qx[0]) * (qy[2] - qy[0]) - (qx[2] - qx[0]) * (qy[1] - qy[0]);
  }
  const double ox = t.originX + 0.5, oy = t.originY + 0.5, invArea = 1.0 / area;
  double depth[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double l0 = ((qx[k1] - ox) * (qy[k2] - oy) - (qx[k2] - ox) * (qy[k1] - oy)) * invArea;
    const double lx = (qy[k1] - qy[k2]) * invArea;
    const double ly = (qx[k2] - qx[k1]) * invArea;
    EXPECT_TRUE(sameBits(t.q[k][0], l0 * v[k]->invW));
    EXPECT_TRUE(sameBits(t.q[k][1], lx * v[k]->invW));
    EXPECT_TRUE(sameBits(t.q[k][2], ly * v[k]->invW));
    depth[0] += l0 * v[k]->depth;
    depth[1] += lx * v[k]->depth;
    depth[2] += ly * v[k]->depth;
    for (int m = 0; m < VARYING_COUNT; ++m) EXPECT_TRUE(sameBits(t.varyings[k][m], v[k]->varyings[m]));
  }
  for (int j = 0; j < 3; ++j) EXPECT_TRUE(sameBits(t.depth[j], depth[j]));
  const float d[3] = {float(v[0]->depth), float(v[1]->depth), float(v[2]->depth)};
  EXPECT_EQ(t.depthMin, std::min({d[0], d[1], d[2]}));
  EXPECT_EQ(t.depthMax, std::max({d[0], d[1], d[2]}));
}

}  // namespace rastertest
