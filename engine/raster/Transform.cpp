// Transform stage: model-frame vertices to eye and clip frames (float), normals to the eye frame.
//
// Four vertices at a time in GCC vector lanes (float for the matrices, double for outcodes and
// the screen position): every lane performs exactly the scalar operations of the public
// per-vertex path (VertexTransform.h: glm's (m0 x + m1 y) + (m2 z + m3) order, no FMA) and of
// computeOutcode / pixelFromClip, so the results are bit-identical to the scalar definition.
#include "Transform.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "cavern/raster/VertexTransform.h"

namespace cavern::raster {

uint32_t computeOutcode(const Vec4f& clip, const ViewConstants& view) noexcept {
  const double x = clip.x, y = clip.y, z = clip.z, w = clip.w;
  uint32_t code = 0;
  for (int plane = 0; plane < CLIP_PLANE_COUNT; ++plane)
    if (clipPlaneDistance(plane, x, y, z, w, view) < 0.0) code |= 1u << plane;
  if (w + x < 0.0) code |= OUT_LEFT;
  if (w - x < 0.0) code |= OUT_RIGHT;
  if (w + y < 0.0) code |= OUT_BOTTOM;
  if (w - y < 0.0) code |= OUT_TOP;
  return code;
}

namespace {

constexpr int BATCH = 4;
typedef float vf4 __attribute__((vector_size(16)));
typedef int32_t vi4 __attribute__((vector_size(16)));
typedef double vd4 __attribute__((vector_size(32)));
typedef int64_t vl4 __attribute__((vector_size(32)));

vd4 splatd(double a) noexcept { return vd4{a, a, a, a}; }

// Eight-lane float and int vectors (one ymm register with AVX): the float stage of two batches
// at once, every lane the same IEEE operations as in four-lane vectors.
typedef float vf8 __attribute__((vector_size(32)));
typedef int32_t vi8 __attribute__((vector_size(32)));
template <class VF>
VF splat(float a) noexcept {
  VF v;
  for (int i = 0; i < int(sizeof(VF) / sizeof(float)); ++i) v[i] = a;  // exact copies (no 0 + a: -0 stays -0)
  return v;
}
template <class VF>
using IntLanes = std::conditional_t<sizeof(VF) == 16, vi4, vi8>;

// All-ones lanes where a, b, c and d are all finite: v - v is +0 (no bits set) for finite v and
// NaN (some bits set) for infinities and NaN.
template <class VF>
IntLanes<VF> finiteMask(VF a, VF b, VF c, VF d) noexcept {
  IntLanes<VF> bits[4];
  const VF v[4] = {a - a, b - b, c - c, d - d};
  std::memcpy(bits, v, sizeof bits);
  return (bits[0] | bits[1] | bits[2] | bits[3]) == 0;
}

// A matrix with each element splatted across the lanes, once per draw. column[c][r] = m[c][r].
template <class VF, int C, int R>
struct SplatMatrix {
  VF column[C][R];
  template <class M>
  explicit SplatMatrix(const M& m) noexcept {
    for (int c = 0; c < C; ++c)
      for (int r = 0; r < R; ++r) column[c][r] = splat<VF>(m[c][r]);
  }
};

// Row r of m times (x, y, z, 1) in glm's order: (m0 x + m1 y) + (m2 z + m3 * 1).
template <class VF>
[[gnu::always_inline]] inline VF row4(const SplatMatrix<VF, 4, 4>& m, int r, VF x, VF y, VF z) noexcept {
  return (m.column[0][r] * x + m.column[1][r] * y) + (m.column[2][r] * z + m.column[3][r] * splat<VF>(1.0f));
}
// Row r of a 3x3 matrix times (x, y, z) in glm's order: (m0 x + m1 y) + m2 z.
template <class VF>
[[gnu::always_inline]] inline VF row3(const SplatMatrix<VF, 3, 3>& m, int r, VF x, VF y, VF z) noexcept {
  return m.column[0][r] * x + m.column[1][r] * y + m.column[2][r] * z;
}

// Round to nearest, ties to even, for |a| < 2^51 (the default rounding mode's nearbyint): adding
// and subtracting 1.5 * 2^52 leaves the integer part in the mantissa. Exact IEEE additions.
vd4 roundNearest(vd4 a) noexcept {
  const vd4 magic = splatd(6755399441055744.0);
  return (a + magic) - magic;
}

// bit in the 64-bit lanes where the mask (all-ones or zero lanes) is set.
vl4 bitIf64(vl4 mask, uint32_t bit) noexcept { return mask & int64_t(bit); }

// p holds (x, y, z) of four vertices, interleaved: x = (p0, p3, p6, p9), and so on.
[[gnu::always_inline]] inline void deinterleave3(const float* p, vf4& x, vf4& y, vf4& z) noexcept {
  vf4 a, b, c;  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
  std::memcpy(&a, p, sizeof a);
  std::memcpy(&b, p + 4, sizeof b);
  std::memcpy(&c, p + 8, sizeof c);
  const vf4 ab0 = __builtin_shufflevector(a, b, 0, 3, 6, 1);  // x0 x1 x2 y0
  const vf4 ab1 = __builtin_shufflevector(a, b, 4, 7, 2, 5);  // y1 y2 z0 z1
  x = __builtin_shufflevector(ab0, c, 0, 1, 2, 5);
  y = __builtin_shufflevector(ab0, ab1, 3, 4, 5, 6);
  y = __builtin_shufflevector(y, c, 0, 1, 2, 6);
  z = __builtin_shufflevector(ab1, c, 2, 3, 4, 7);
}

// 4 x 4 transposes: row i of the result holds lane i of every input vector.
template <class V>
[[gnu::always_inline]] inline void transpose(V (&m)[4]) noexcept {
  const V t0 = __builtin_shufflevector(m[0], m[1], 0, 4, 1, 5);
  const V t1 = __builtin_shufflevector(m[2], m[3], 0, 4, 1, 5);
  const V t2 = __builtin_shufflevector(m[0], m[1], 2, 6, 3, 7);
  const V t3 = __builtin_shufflevector(m[2], m[3], 2, 6, 3, 7);
  m[0] = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);
  m[1] = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);
  m[2] = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);
  m[3] = __builtin_shufflevector(t2, t3, 2, 3, 6, 7);
}

// Per draw and view: the matrices and view constants, splatted.
template <class VF>
struct FloatConstants {
  SplatMatrix<VF, 4, 4> eyeFromModel, clipFromModel;
  SplatMatrix<VF, 3, 3> normalFromModel;
  FloatConstants(const DrawItem& draw, const Mat4f& clipFromModel_) noexcept
      : eyeFromModel(draw.eyeFromModel), clipFromModel(clipFromModel_), normalFromModel(draw.eyeNormalFromModel) {}
};
struct BatchConstants {
  Mat4f clipFromModel;
  FloatConstants<vf4> f4;
#if defined(__AVX__)
  FloatConstants<vf8> f8;
#endif
  vd4 guardX, guardY, halfWidth, halfHeight;
  BatchConstants(const DrawItem& draw, const ViewConstants& view) noexcept
      : clipFromModel(drawClipFromModel(draw, view.clipFromEye)), f4(draw, clipFromModel),
#if defined(__AVX__)
        f8(draw, clipFromModel),
#endif
        guardX(splatd(view.guardX)), guardY(splatd(view.guardY)),
        halfWidth(splatd(0.5 * view.width)), halfHeight(splatd(0.5 * view.height)) {}
};

// The float stage of a batch (four or eight lanes): eye and clip positions, eye normals, uvs,
// their finiteness and the outcode bits decided in float.
template <class VF>
struct FloatStage {
  VF eye[3], clip[4], normal[3], uv[2];
  IntLanes<VF> clipFinite, allFinite, exact;
};

template <class VF>
[[gnu::always_inline]] inline void floatStage(const FloatConstants<VF>& m, VF x, VF y, VF z, const VF* nxyz, const VF* uv,
                                              FloatStage<VF>& f) noexcept {
  for (int r = 0; r < 3; ++r) f.eye[r] = row4(m.eyeFromModel, r, x, y, z);
  for (int r = 0; r < 4; ++r) f.clip[r] = row4(m.clipFromModel, r, x, y, z);
  if (nxyz) {
    for (int r = 0; r < 3; ++r) f.normal[r] = row3(m.normalFromModel, r, nxyz[0], nxyz[1], nxyz[2]);
  } else {
    f.normal[0] = f.normal[1] = f.normal[2] = splat<VF>(0.0f);
  }
  if (uv) {
    f.uv[0] = uv[0];
    f.uv[1] = uv[1];
  } else {
    f.uv[0] = f.uv[1] = splat<VF>(0.0f);
  }
  f.clipFinite = finiteMask(f.clip[0], f.clip[1], f.clip[2], f.clip[3]);
  f.allFinite = f.clipFinite & finiteMask(f.eye[0], f.eye[1], f.eye[2], f.normal[0]) &
                finiteMask(f.normal[1], f.normal[2], f.uv[0], f.uv[1]);
  // Outcodes exactly as computeOutcode (and the clipper) evaluates them in double. The viewport
  // and near planes compare in float: for floats a, b the double a - b is exact up to rounding,
  // which keeps its sign, so w - z < 0 in double is w < z, w + x < 0 is x < -w, and so on.
  const VF* c = f.clip;
  f.exact = ((c[3] < c[2]) & int32_t(OUT_NEAR)) | ((c[0] < -c[3]) & int32_t(OUT_LEFT)) |
            ((c[3] < c[0]) & int32_t(OUT_RIGHT)) | ((c[1] < -c[3]) & int32_t(OUT_BOTTOM)) | ((c[3] < c[1]) & int32_t(OUT_TOP));
}

// The double stage of four lanes of a float stage, and their stores: writes lanes [0, lanes) to
// out. Returns false when a written lane is not finite.
[[gnu::always_inline]] inline bool finishBatch(const BatchConstants& m, const FloatStage<vf4>& f, int lanes,
                                               TransformedVertex* out) noexcept {
  const vf4* clip = f.clip;
  const vf4* eye = f.eye;
  const vf4* normal = f.normal;
  const vf4* uv = f.uv;
  const vi4 clipFinite = f.clipFinite, allFinite = f.allFinite, exact = f.exact;
  // The guard planes scale w by a double factor first: in double.
  const vd4 X = __builtin_convertvector(clip[0], vd4), Y = __builtin_convertvector(clip[1], vd4);
  const vd4 Z = __builtin_convertvector(clip[2], vd4), W = __builtin_convertvector(clip[3], vd4);
  const vd4 zero = splatd(0.0), gx = m.guardX * W, gy = m.guardY * W;
  const vl4 guard = bitIf64((gx + X) < zero, OUT_GUARD_LEFT) | bitIf64((gx - X) < zero, OUT_GUARD_RIGHT) |
                    bitIf64((gy + Y) < zero, OUT_GUARD_BOTTOM) | bitIf64((gy - Y) < zero, OUT_GUARD_TOP);
  const vi4 code = exact | __builtin_convertvector(guard, vi4);

  // Screen positions where the vertex is inside every clip plane (then 0 < n <= w and |px|,
  // |py| stay within the guard band); other lanes compute on (0, 0, 0, 1) and store zeros.
  const vi4 inside = clipFinite & ((code & vi4{int32_t(OUT_CLIP_MASK), int32_t(OUT_CLIP_MASK),
                                              int32_t(OUT_CLIP_MASK), int32_t(OUT_CLIP_MASK)}) == 0);
  const vl4 insideD = __builtin_convertvector(inside, vl4);
  const vd4 Xs = insideD ? X : zero, Ys = insideD ? Y : zero, Zs = insideD ? Z : zero;
  const vd4 Ws = insideD ? W : splatd(1.0);
  // pixelFromClip: (x/w + 1) W/2 and (1 - y/w) H/2.
  const vd4 px = (Xs / Ws + splatd(1.0)) * m.halfWidth;
  const vd4 py = (splatd(1.0) - Ys / Ws) * m.halfHeight;
  const vi4 sx = __builtin_convertvector(roundNearest(px * splatd(double(SUBPIXEL_ONE))), vi4);
  const vi4 sy = __builtin_convertvector(roundNearest(py * splatd(double(SUBPIXEL_ONE))), vi4);
  const vd4 invW = splatd(1.0) / Ws, depth = Zs / Ws;

  // Transposed to one vertex per vector, each stored whole into its slot.
  vi4 header[4] = {code, sx, sy, vi4{}};
  vf4 position[4] = {eye[0], eye[1], eye[2], normal[0]};
  vf4 rest[4] = {normal[1], normal[2], uv[0], uv[1]};
  vd4 screen[4] = {px, py, invW, depth};
  transpose(header);
  transpose(position);
  transpose(rest);
  transpose(screen);
  static_assert(offsetof(TransformedVertex, outcode) == 0 && offsetof(TransformedVertex, sx) == 4 &&
                offsetof(TransformedVertex, sy) == 8 &&
                offsetof(TransformedVertex, px) == sizeof(vi4) && offsetof(TransformedVertex, py) == offsetof(TransformedVertex, px) + 8 &&
                offsetof(TransformedVertex, invW) == offsetof(TransformedVertex, px) + 16 &&
                offsetof(TransformedVertex, depth) == offsetof(TransformedVertex, px) + 24);
  for (int i = 0; i < lanes; ++i) {
    TransformedVertex& v = out[i];
    std::memcpy(static_cast<void*>(&v), &header[i], sizeof header[i]);  // outcode, sx, sy, padding
    std::memcpy(&v.px, &screen[i], sizeof screen[i]);
    std::memcpy(v.varyings, &position[i], sizeof position[i]);
    std::memcpy(v.varyings + 4, &rest[i], sizeof rest[i]);
  }
  const vi4 bad = ~allFinite & (vi4{0, 1, 2, 3} < lanes);
  uint64_t halves[2];
  std::memcpy(halves, &bad, sizeof halves);
  return (halves[0] | halves[1]) == 0;
}

// Transforms the BATCH vertices whose coordinates are in p (x, y, z interleaved), normals in n
// (or null), uvs in t (or null); writes lanes [0, lanes) to out. Returns false when a written
// lane is not finite.
[[gnu::always_inline]] inline bool transformBatch(const BatchConstants& m, const float* p, const float* n,
                                                  const float* t, int lanes, TransformedVertex* out) noexcept {
  vf4 x, y, z, nxyz[3], uv[2];
  deinterleave3(p, x, y, z);
  if (n) deinterleave3(n, nxyz[0], nxyz[1], nxyz[2]);
  if (t) {
    vf4 a, b;
    std::memcpy(&a, t, sizeof a);
    std::memcpy(&b, t + 4, sizeof b);
    uv[0] = __builtin_shufflevector(a, b, 0, 2, 4, 6);
    uv[1] = __builtin_shufflevector(a, b, 1, 3, 5, 7);
  }
  FloatStage<vf4> f;
  floatStage(m.f4, x, y, z, n ? nxyz : nullptr, t ? uv : nullptr, f);
  return finishBatch(m, f, lanes, out);
}

#if defined(__AVX__)
// Two whole batches (2 BATCH vertices): the float stage in eight lanes, then the double stage
// and stores of each half.
[[gnu::always_inline]] inline bool transformTwoBatches(const BatchConstants& m, const float* p, const float* n,
                                                       const float* t, TransformedVertex* out) noexcept {
  const auto join = [](vf4 lo, vf4 hi) { return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7); };
  vf4 x[2], y[2], z[2];
  deinterleave3(p, x[0], y[0], z[0]);
  deinterleave3(p + 3 * BATCH, x[1], y[1], z[1]);
  vf8 nxyz[3], uv[2];
  if (n) {
    vf4 nx[2], ny[2], nz[2];
    deinterleave3(n, nx[0], ny[0], nz[0]);
    deinterleave3(n + 3 * BATCH, nx[1], ny[1], nz[1]);
    nxyz[0] = join(nx[0], nx[1]);
    nxyz[1] = join(ny[0], ny[1]);
    nxyz[2] = join(nz[0], nz[1]);
  }
  if (t) {
    vf8 a, b;
    std::memcpy(&a, t, sizeof a);
    std::memcpy(&b, t + 8, sizeof b);
    uv[0] = __builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14);
    uv[1] = __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15);
  }
  FloatStage<vf8> f;
  floatStage(m.f8, join(x[0], x[1]), join(y[0], y[1]), join(z[0], z[1]), n ? nxyz : nullptr, t ? uv : nullptr, f);
  FloatStage<vf4> half[2];
  const auto lo = [](auto v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3); };
  const auto hi = [](auto v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7); };
  for (int r = 0; r < 3; ++r) {
    half[0].eye[r] = lo(f.eye[r]), half[1].eye[r] = hi(f.eye[r]);
    half[0].normal[r] = lo(f.normal[r]), half[1].normal[r] = hi(f.normal[r]);
  }
  for (int r = 0; r < 4; ++r) half[0].clip[r] = lo(f.clip[r]), half[1].clip[r] = hi(f.clip[r]);
  for (int r = 0; r < 2; ++r) half[0].uv[r] = lo(f.uv[r]), half[1].uv[r] = hi(f.uv[r]);
  half[0].clipFinite = lo(f.clipFinite), half[1].clipFinite = hi(f.clipFinite);
  half[0].allFinite = lo(f.allFinite), half[1].allFinite = hi(f.allFinite);
  half[0].exact = lo(f.exact), half[1].exact = hi(f.exact);
  const bool ok0 = finishBatch(m, half[0], BATCH, out);
  const bool ok1 = finishBatch(m, half[1], BATCH, out + BATCH);
  return ok0 & ok1;
}
#endif

}  // namespace

bool transformVertices(const DrawItem& draw, const ViewConstants& view, uint32_t first, uint32_t count,
                       TransformedVertex* out) noexcept {
  const BatchConstants m(draw, view);
  bool ok = true;
  uint32_t i = first;
  const uint32_t end = first + count;
#if defined(__AVX__)
  for (; i + 2 * BATCH <= end; i += 2 * BATCH)
    ok &= transformTwoBatches(m, draw.positions + 3 * size_t(i), draw.normals ? draw.normals + 3 * size_t(i) : nullptr,
                              draw.uvs ? draw.uvs + 2 * size_t(i) : nullptr, out + i);
#endif
  for (; i + BATCH <= end; i += BATCH)
    ok &= transformBatch(m, draw.positions + 3 * size_t(i), draw.normals ? draw.normals + 3 * size_t(i) : nullptr,
                         draw.uvs ? draw.uvs + 2 * size_t(i) : nullptr, BATCH, out + i);
  if (i < end) {
    // The last few vertices, padded with zeros (their lanes are computed, never written).
    const int lanes = int(end - i);
    float p[3 * BATCH] = {}, n[3 * BATCH] = {}, t[2 * BATCH] = {};
    std::memcpy(p, draw.positions + 3 * size_t(i), sizeof(float) * 3 * size_t(lanes));
    if (draw.normals) std::memcpy(n, draw.normals + 3 * size_t(i), sizeof(float) * 3 * size_t(lanes));
    if (draw.uvs) std::memcpy(t, draw.uvs + 2 * size_t(i), sizeof(float) * 2 * size_t(lanes));
    ok &= transformBatch(m, p, draw.normals ? n : nullptr, draw.uvs ? t : nullptr, lanes, out + i);
  }
  return ok;
}

}  // namespace cavern::raster
