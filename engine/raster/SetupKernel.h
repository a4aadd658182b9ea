// The set-up kernel: setupWithArea and its vector helpers, inline, for the translation units
// built with the raster SIMD flags (Setup.cpp, and Rasterizer.cpp, whose triangle loop sets up
// survivors without a call); tests built without those flags include Setup.h only.
#pragma once

#include "Setup.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace cavern::raster::setup_kernel {

inline constexpr int64_t ONE = SUBPIXEL_ONE;
inline constexpr int64_t HALF = SUBPIXEL_ONE / 2;

typedef double vd4 __attribute__((vector_size(32)));
typedef int32_t vi4 __attribute__((vector_size(16)));
inline vd4 splatd(double a) noexcept { return vd4{a, a, a, a}; }
inline vi4 vmin(vi4 a, vi4 b) noexcept { return a < b ? a : b; }
inline vi4 vmax(vi4 a, vi4 b) noexcept { return a > b ? a : b; }

typedef int64_t vl4 __attribute__((vector_size(32)));
typedef float vf4 __attribute__((vector_size(16)));

// The exact signed products of the low 32 bits of each lane (one vpmuldq with AVX2).
inline vl4 mulLow32(vl4 a, vl4 b) noexcept {
#if defined(__AVX2__)
  return (vl4)_mm256_mul_epi32((__m256i)a, (__m256i)b);
#else
  vl4 r;
  for (int i = 0; i < 4; ++i) r[i] = int64_t(int32_t(a[i])) * int64_t(int32_t(b[i]));
  return r;
#endif
}

// Sign-extended to 64-bit lanes (one vpmovsxdq with AVX2; GCC splits the generic conversion).
inline vl4 widen(vi4 a) noexcept {
#if defined(__AVX2__)
  return (vl4)_mm256_cvtepi32_epi64((__m128i)a);
#else
  return __builtin_convertvector(a, vl4);
#endif
}

// (sx, sy, sx, sy) of a vertex (32 bits hold them: |s| <= SNAP_LIMIT_PX * ONE = 2^25).
inline vi4 snappedXY(const TransformedVertex& v) noexcept {
  int64_t xy;
  std::memcpy(&xy, &v.sx, sizeof xy);  // sx, sy adjacent
  typedef int64_t vl2 __attribute__((vector_size(16)));
  return (vi4)(vl2{xy, xy});
}
inline vi4 snappedXY(const SetupVertex& v) noexcept {
  const int32_t x = int32_t(v.sx), y = int32_t(v.sy);
  return vi4{x, y, x, y};
}

// (px, py, invW, depth): adjacent doubles in both vertex types.
template <class V>
inline vd4 screenOf(const V& v) noexcept {
  static_assert(offsetof(V, py) == offsetof(V, px) + 8 && offsetof(V, invW) == offsetof(V, px) + 16 &&
                offsetof(V, depth) == offsetof(V, px) + 24);
  vd4 r;
  std::memcpy(&r, &v.px, sizeof r);
  return r;
}

inline const float* varyingsOf(const TransformedVertex& v) noexcept { return v.varyings; }
inline const float* varyingsOf(const SetupVertex& v) noexcept { return v.varyings; }

// Whether lanes 0 and 1 of a mask (all ones or zero per lane) are set.
inline bool lowLanesSet(vi4 mask) noexcept {
#if defined(__SSE__)
  return (__builtin_ia32_movmskps((__attribute__((vector_size(16))) float)mask) & 3) == 3;
#else
  return mask[0] && mask[1];
#endif
}

// (x1 - x0) (y2 - y0) - (x2 - x0) (y1 - y0) of the (x, y) lanes of three vertices: the two
// differences of each vertex in the lanes of one 2-vector, the two products in another.
inline double crossArea(vd4 s0, vd4 s1, vd4 s2) noexcept {
  typedef double vd2 __attribute__((vector_size(16)));
  const vd2 p0 = {s0[0], s0[1]}, d1 = vd2{s1[0], s1[1]} - p0, d2 = vd2{s2[0], s2[1]} - p0;
  const vd2 products = d1 * __builtin_shufflevector(d2, d2, 1, 0);  // (x1 - x0)(y2 - y0), (y1 - y0)(x2 - x0)
  return products[0] - products[1];
}

// Whether some 64-bit lane is negative.
inline bool anyNegative(vl4 e) noexcept {
#if defined(__AVX__)
  return _mm256_movemask_pd(_mm256_castsi256_pd((__m256i)e)) != 0;
#else
  return (e[0] | e[1] | e[2] | e[3]) < 0;
#endif
}

// One vertex's VARYING_COUNT floats into the record (one 32-byte load and store with AVX; the
// record's rows are 32-byte aligned, the vertex's are not).
inline void copyVaryings(float* to, const float* from) noexcept {
  static_assert(VARYING_COUNT == 8 && offsetof(TriangleRecord, varyings) % 32 == 0 && sizeof(TriangleRecord::varyings[0]) == 32);
#if defined(__AVX__)
  _mm256_store_ps(to, _mm256_loadu_ps(from));
#else
  std::memcpy(to, from, VARYING_COUNT * sizeof(float));
#endif
}

// Stores a vector's bytes at `offset` into the record. The edge arrays (3 lanes used) are written
// with whole-vector stores, in field order: each store's spare lane lands in the next field,
// which the next store (or a later field's) overwrites.
template <class T>
inline void storeAt(TriangleRecord& t, size_t offset, const T& v) noexcept {
  std::memcpy(reinterpret_cast<char*>(&t) + offset, &v, sizeof v);
}

// Set-up of (a, b, c) whose snapped area (nonzero) is known; V is SetupVertex or
// TransformedVertex (the same fields: sx, sy, px, py, invW, depth, varyings). The three edges,
// and the three barycentric planes, are computed in the lanes of one vector each; every lane
// performs exactly the scalar formula of the spec (setup_stage_test checks the bits).
template <class V>
[[gnu::always_inline]] inline SetupResult setupWithArea(const V& a, const V& b, const V& c, int64_t area, int requiredSign,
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
  const vi4 p0 = snappedXY(*v[0]), p1 = snappedXY(*v[1]), p2 = snappedXY(*v[2]);
  const vi4 lo = vmin(vmin(p0, p1), p2), hi = vmax(vmax(p0, p1), p2);
  const vi4 m = __builtin_shufflevector(lo, -hi, 0, 1, 6, 7);
  const int32_t reach = view.sampleReach, half = int32_t(HALF);
  const vi4 s = (vi4{half + reach, half + reach, reach - half, reach - half} - m) >> SUBPIXEL_BITS;
  // (-s0, -s1, s2 + 1, s3 + 1) as (~s0 + 1, ~s1 + 1, s2 + 1, s3 + 1).
  const vi4 box = vmin(vmax((s ^ vi4{-1, -1, 0, 0}) + 1, vi4{0, 0, 0, 0}),
                       vi4{view.width, view.height, view.width, view.height});
  static_assert(sizeof(PixelRect) == sizeof(vi4) && offsetof(TriangleRecord, bounds) == 0 &&
                offsetof(TriangleRecord, originY) == offsetof(TriangleRecord, originX) + 4);
  storeAt(t, 0, box);  // bounds (x0, y0, x1, y1)
  if (!lowLanesSet(__builtin_shufflevector(box, box, 2, 3, 2, 3) > box)) return SetupResult::NoSamples;  // x0 < x1, y0 < y1
  storeAt(t, offsetof(TriangleRecord, originX), __builtin_shufflevector(box, box, 0, 1));
  // maxX - minX and maxY - minY within SMALL_TRIANGLE_PX.
  t.small = lowLanesSet(hi - lo <= int32_t(SMALL_TRIANGLE_PX * SUBPIXEL_ONE));

  // Edge k from vertex k to k + 1: lanes k = 0, 1, 2 (lane 3 repeats lane 0). Differences and
  // offsets from the origin fit in 32 bits (2^26); their products are exact 64-bit ones.
  const vi4 xy01 = __builtin_shufflevector(p0, p1, 0, 4, 1, 5);  // x0 x1 y0 y1
  const vi4 X = __builtin_shufflevector(xy01, p2, 0, 1, 4, 0), Y = __builtin_shufflevector(xy01, p2, 2, 3, 5, 2);
  const vi4 dX = __builtin_shufflevector(X, X, 1, 2, 0, 1) - X, dY = __builtin_shufflevector(Y, Y, 1, 2, 0, 1) - Y;
  const vi4 originS = (box << SUBPIXEL_BITS) + half;  // the origin pixel centre, sub-pixels (lanes 0, 1)
  const vi4 toOriginX = __builtin_shufflevector(originS, originS, 0, 0, 0, 0) - X;
  const vi4 toOriginY = __builtin_shufflevector(originS, originS, 1, 1, 1, 1) - Y;
  // Top-left rule in pixel coordinates (y down) with a positive area: a left edge goes up
  // (dy < 0), a top edge is horizontal going right. Other edges exclude samples on them
  // (E - 1; topLeft lanes are all ones, -1, so E - 1 - topLeft is E there).
  const vi4 topLeft = (dY < 0) | ((dY == 0) & (dX > 0));
  const vl4 dXl = widen(dX), dYl = widen(dY);
  const vl4 edgeC = mulLow32(dXl, widen(toOriginY)) - mulLow32(dYl, widen(toOriginX)) - 1 - widen(topLeft);
  const vl4 edgeA = -(dYl << SUBPIXEL_BITS), edgeB = dXl << SUBPIXEL_BITS;  // -dy * ONE, dx * ONE
  // A box of at most 2 x 2 pixels whose samples are the pixel centres (most triangles of a dense
  // mesh): the exact coverage test of its pixels, E_k >= 0 for all k (lane 3 repeats edge 0).
  // Many such triangles cover no centre and draw nothing: dropped before planes and binning.
  const vi4 boxSize = __builtin_shufflevector(box, box, 2, 3, 2, 3) - box;  // width, height (lanes 0, 1)
  if (reach == 0 && lowLanesSet(boxSize <= 2)) {
    const bool wide = boxSize[0] == 2, tall = boxSize[1] == 2;
    const vl4 e10 = edgeC + edgeA, e01 = edgeC + edgeB, e11 = e10 + edgeB;
    if (anyNegative(edgeC) & (!wide | anyNegative(e10)) & (!tall | anyNegative(e01)) & (!(wide & tall) | anyNegative(e11)))
      return SetupResult::NoSamples;
  }
  storeAt(t, offsetof(TriangleRecord, edgeC), edgeC);
  storeAt(t, offsetof(TriangleRecord, edgeA), edgeA);
  storeAt(t, offsetof(TriangleRecord, edgeB), edgeB);
  storeAt(t, offsetof(TriangleRecord, edgeSubA), -dY);
  storeAt(t, offsetof(TriangleRecord, edgeSubB), dX);
  static_assert(offsetof(TriangleRecord, edgeA) == offsetof(TriangleRecord, edgeC) + 24 &&
                offsetof(TriangleRecord, edgeB) == offsetof(TriangleRecord, edgeA) + 24 &&
                offsetof(TriangleRecord, edgeSubA) == offsetof(TriangleRecord, edgeB) + 24 &&
                offsetof(TriangleRecord, edgeSubB) == offsetof(TriangleRecord, edgeSubA) + 12 &&
                offsetof(TriangleRecord, q) == offsetof(TriangleRecord, edgeSubB) + 12,
                "the edge stores spill one lane into the next field, written after them");

  // Interpolation planes from the unsnapped positions (the true geometry); from the snapped ones
  // when snapping changed the sign of a sliver's area or the unsnapped area vanished.
  vd4 s0 = screenOf(*v[0]), s1 = screenOf(*v[1]), s2 = screenOf(*v[2]);  // (px, py, invW, depth)
  double areaD = crossArea(s0, s1, s2);
  if (!(areaD > 0.0) || !std::isfinite(areaD)) [[unlikely]] {
    s0 = vd4{double(v[0]->sx) / double(ONE), double(v[0]->sy) / double(ONE), s0[2], s0[3]};
    s1 = vd4{double(v[1]->sx) / double(ONE), double(v[1]->sy) / double(ONE), s1[2], s1[3]};
    s2 = vd4{double(v[2]->sx) / double(ONE), double(v[2]->sy) / double(ONE), s2[2], s2[3]};
    areaD = crossArea(s0, s1, s2);
  }

  typedef double vd2 __attribute__((vector_size(16)));
  const vd2 originCentre = __builtin_convertvector(__builtin_shufflevector(box, box, 0, 1), vd2) + 0.5;  // exact
  const double ox = originCentre[0], oy = originCentre[1];
  const double invArea = 1.0 / areaD;
  // Transposed: qx = (qx0, qx1, qx2, qx0), qy likewise, and the vertices' depths.
  const vd4 lo01 = __builtin_shufflevector(s0, s1, 0, 4, 2, 6);  // px0 px1 invW0 invW1
  const vd4 hi01 = __builtin_shufflevector(s0, s1, 1, 5, 3, 7);  // py0 py1 depth0 depth1
  const vd4 QX = __builtin_shufflevector(lo01, s2, 0, 1, 4, 0);
  const vd4 QY = __builtin_shufflevector(hi01, s2, 0, 1, 5, 0);
  const vd4 depth = __builtin_shufflevector(hi01, s2, 2, 3, 7, 2);
  // lambda_k is 1 at vertex k and 0 on the opposite edge (k1, k2) = (k + 1, k + 2) mod 3: the
  // three k in the lanes of one vector (each lane the scalar formula, so bit for bit the same).
  // (Lane 3 repeats lane 0: a zero there makes GCC emit a register-to-register vmovq, which
  // valgrind 3.19 cannot decode, and the benchmarks count instructions under callgrind.)
  const vd4 X1 = __builtin_shufflevector(QX, QX, 1, 2, 0, 1), X2 = __builtin_shufflevector(QX, QX, 2, 0, 1, 2);
  const vd4 Y1 = __builtin_shufflevector(QY, QY, 1, 2, 0, 1), Y2 = __builtin_shufflevector(QY, QY, 2, 0, 1, 2);
  const vd4 OX = splatd(ox), OY = splatd(oy), IA = splatd(invArea);
  const vd4 lambdaAtOrigin = ((X1 - OX) * (Y2 - OY) - (X2 - OX) * (Y1 - OY)) * IA;
  const vd4 lambdaDx = (Y1 - Y2) * IA;
  const vd4 lambdaDy = (X2 - X1) * IA;
  // Per vertex k: (lambdaAtOrigin, lambdaDx, lambdaDy)[k], times 1/w_k for q_k and z_k/w_k for
  // depth, whose three planes are summed over k in vertex order from 0.0, as a scalar loop would.
  const vd4 l01 = __builtin_shufflevector(lambdaAtOrigin, lambdaDx, 0, 4, 1, 5);  // L0[0] Lx[0] L0[1] Lx[1]
  const vd4 l2 = __builtin_shufflevector(lambdaAtOrigin, lambdaDx, 2, 6, 2, 6);   // L0[2] Lx[2] ..
  const vd4 row[3] = {__builtin_shufflevector(l01, lambdaDy, 0, 1, 4, 4),
                      __builtin_shufflevector(l01, lambdaDy, 2, 3, 5, 5),
                      __builtin_shufflevector(l2, lambdaDy, 0, 1, 6, 6)};
  const vd4 invW[3] = {splatd(s0[2]), splatd(s1[2]), splatd(s2[2])};
  const vd4 z[3] = {splatd(s0[3]), splatd(s1[3]), splatd(s2[3])};
  vd4 depthPlane = splatd(0.0);
  for (int k = 0; k < 3; ++k) {
    storeAt(t, offsetof(TriangleRecord, q) + k * sizeof t.q[k], row[k] * invW[k]);
    depthPlane = depthPlane + row[k] * z[k];
  }
  storeAt(t, offsetof(TriangleRecord, depth), depthPlane);
  static_assert(offsetof(TriangleRecord, depth) == offsetof(TriangleRecord, q) + sizeof t.q &&
                offsetof(TriangleRecord, depthMin) == offsetof(TriangleRecord, depth) + sizeof t.depth &&
                offsetof(TriangleRecord, depthMax) == offsetof(TriangleRecord, depthMin) + 4);
  // Range of the vertices' float depths, taken in vertex order as min/max (d < m ? d : m).
  const vf4 depthF = __builtin_convertvector(depth, vf4);
  float depthMin = depthF[0], depthMax = depthF[0];
  for (int k = 1; k < 3; ++k) {
    depthMin = depthF[k] < depthMin ? depthF[k] : depthMin;
    depthMax = depthF[k] > depthMax ? depthF[k] : depthMax;
  }
  t.depthMin = depthMin;
  t.depthMax = depthMax;
  for (int k = 0; k < 3; ++k) copyVaryings(t.varyings[k], varyingsOf(*v[k]));
  return SetupResult::Ok;
}

}  // namespace cavern::raster::setup_kernel
