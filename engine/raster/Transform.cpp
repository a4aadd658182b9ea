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

vf4 splat4(float a) noexcept { return vf4{a, a, a, a}; }
vd4 splatd(double a) noexcept { return vd4{a, a, a, a}; }

// All-ones lanes where a, b, c and d are all finite: v - v is +0 (no bits set) for finite v and
// NaN (some bits set) for infinities and NaN.
vi4 finiteMask(vf4 a, vf4 b, vf4 c, vf4 d) noexcept {
  vi4 bits[4];
  const vf4 v[4] = {a - a, b - b, c - c, d - d};
  std::memcpy(bits, v, sizeof bits);
  return (bits[0] | bits[1] | bits[2] | bits[3]) == 0;
}

// A matrix with each element splatted across the lanes, once per draw. column[c][r] = m[c][r].
template <int C, int R>
struct SplatMatrix {
  vf4 column[C][R];
  template <class M>
  explicit SplatMatrix(const M& m) noexcept {
    for (int c = 0; c < C; ++c)
      for (int r = 0; r < R; ++r) column[c][r] = splat4(m[c][r]);
  }
};

// Row r of m times (x, y, z, 1) in glm's order: (m0 x + m1 y) + (m2 z + m3 * 1).
[[gnu::always_inline]] inline vf4 row4(const SplatMatrix<4, 4>& m, int r, vf4 x, vf4 y, vf4 z) noexcept {
  return (m.column[0][r] * x + m.column[1][r] * y) + (m.column[2][r] * z + m.column[3][r] * splat4(1.0f));
}
// Row r of a 3x3 matrix times (x, y, z) in glm's order: (m0 x + m1 y) + m2 z.
[[gnu::always_inline]] inline vf4 row3(const SplatMatrix<3, 3>& m, int r, vf4 x, vf4 y, vf4 z) noexcept {
  return m.column[0][r] * x + m.column[1][r] * y + m.column[2][r] * z;
}

// Round to nearest, ties to even, for |a| < 2^51 (the default rounding mode's nearbyint): adding
// and subtracting 1.5 * 2^52 leaves the integer part in the mantissa. Exact IEEE additions.
vd4 roundNearest(vd4 a) noexcept {
  const vd4 magic = splatd(6755399441055744.0);
  return (a + magic) - magic;
}

// bit in the lanes where the mask (all-ones or zero lanes) is set.
vi4 bitIf(vi4 mask, uint32_t bit) noexcept { return mask & int32_t(bit); }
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
struct BatchConstants {
  SplatMatrix<4, 4> eyeFromModel, clipFromModel;
  SplatMatrix<3, 3> normalFromModel;
  vd4 guardX, guardY, halfWidth, halfHeight;
  BatchConstants(const DrawItem& draw, const ViewConstants& view) noexcept
      : eyeFromModel(draw.eyeFromModel), clipFromModel(drawClipFromModel(draw, view.clipFromEye)),
        normalFromModel(draw.eyeNormalFromModel), guardX(splatd(view.guardX)), guardY(splatd(view.guardY)),
        halfWidth(splatd(0.5 * view.width)), halfHeight(splatd(0.5 * view.height)) {}
};

// Transforms the BATCH vertices whose coordinates are in p (x, y, z interleaved), normals in n
// (or null), uvs in t (or null); writes lanes [0, lanes) to out. Returns false when a written
// lane is not finite.
[[gnu::always_inline]] inline bool transformBatch(const BatchConstants& m, const float* p, const float* n,
                                                  const float* t, int lanes, TransformedVertex* out) noexcept {
  vf4 x, y, z;
  deinterleave3(p, x, y, z);
  vf4 eye[3], clip[4], normal[3], uv[2];
  for (int r = 0; r < 3; ++r) eye[r] = row4(m.eyeFromModel, r, x, y, z);
  for (int r = 0; r < 4; ++r) clip[r] = row4(m.clipFromModel, r, x, y, z);
  if (n) {
    vf4 nx, ny, nz;
    deinterleave3(n, nx, ny, nz);
    for (int r = 0; r < 3; ++r) normal[r] = row3(m.normalFromModel, r, nx, ny, nz);
  } else {
    normal[0] = normal[1] = normal[2] = splat4(0.0f);
  }
  if (t) {
    vf4 a, b;
    std::memcpy(&a, t, sizeof a);
    std::memcpy(&b, t + 4, sizeof b);
    uv[0] = __builtin_shufflevector(a, b, 0, 2, 4, 6);
    uv[1] = __builtin_shufflevector(a, b, 1, 3, 5, 7);
  } else {
    uv[0] = uv[1] = splat4(0.0f);
  }
  const vi4 clipFinite = finiteMask(clip[0], clip[1], clip[2], clip[3]);
  const vi4 allFinite = clipFinite & finiteMask(eye[0], eye[1], eye[2], normal[0]) &
                        finiteMask(normal[1], normal[2], uv[0], uv[1]);

  // Outcodes exactly as computeOutcode (and the clipper) evaluates them in double. The viewport
  // and near planes compare in float: for floats a, b the double a - b is exact up to rounding,
  // which keeps its sign, so w - z < 0 in double is w < z, w + x < 0 is x < -w, and so on.
  const vi4 exact = bitIf(clip[3] < clip[2], OUT_NEAR) | bitIf(clip[0] < -clip[3], OUT_LEFT) |
                    bitIf(clip[3] < clip[0], OUT_RIGHT) | bitIf(clip[1] < -clip[3], OUT_BOTTOM) |
                    bitIf(clip[3] < clip[1], OUT_TOP);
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

}  // namespace

bool transformVertices(const DrawItem& draw, const ViewConstants& view, uint32_t first, uint32_t count,
                       TransformedVertex* out) noexcept {
  const BatchConstants m(draw, view);
  bool ok = true;
  uint32_t i = first;
  const uint32_t end = first + count;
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
