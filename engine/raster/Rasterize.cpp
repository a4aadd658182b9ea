// Scan conversion inside one tile: 8x8 blocks, eight-lane rows, per-sample coverage and depth.
#include "Rasterize.h"

#include <bit>
#include <cmath>
#include <cstring>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "ShadeSimd.h"
#include "Simd.h"
#include "Srgb.h"
#include "SrgbSimd.h"
#include "TextureSampler.h"

namespace cavern::raster {

using simd::splat;
using simd::splati;
using simd::vf8;
using simd::vi8;
using simd::vu8;

TileBuffers::TileBuffers()
    : depth(size_t(MAX_SAMPLES) * TILE_PIXELS + simd::LANES), colour(size_t(MAX_SAMPLES) * TILE_PIXELS + simd::LANES),
      id(TILE_PIXELS + simd::LANES), count(size_t(MAX_SAMPLES) * TILE_PIXELS + simd::LANES),
      vis(TILE_PIXELS + simd::LANES, NO_VISIBLE) {}

namespace {

int64_t absI(int64_t a) noexcept { return a < 0 ? -a : a; }

// A triangle's shading constants in a tile, as floats at fixed places: the layout of a shading
// record (one per triangle, lanes gathered from eight of them by a transpose) and of the
// eight-lane splats of TriangleInTile. Blocks of eight fields are loaded together.
// Perspective-correct interpolation by planes: with q_k the triangle's vertex weights over w
// (linear in the pixel position), a varying is N / D where D = sum q_k and N = sum q_k a_k are
// linear too. Each is stored as its value at the tile origin's pixel centre and its x and y
// slopes (made in double from the record's q planes, rounded once), so a pixel costs two
// multiply-adds per varying and one division for all of them.
enum ShadeField : int {
  F_D = 0,         // 3: D at the tile origin pixel centre, dD/dx, dD/dy
  F_FLIP = 3,      // -1 for a back face (its normals are flipped to the rendered side), else 1
  F_ID = 4,        // the primitive id (its bits; records only: shadeMixed writes it per lane)
  F_VARYINGS = 8,  // the N planes of the VARYING_COUNT varyings: values at 8 + m, x slopes at 16 + m,
                   // y slopes at 24 + m (eye position, normal, uv: one block each, made eight at a time)
  F_COLOUR = 32,   // Gouraud: the N planes of r, g, b, a at 32 + c, 36 + c, 40 + c; Flat: the colour at 32 + c
  SHADE_FIELDS = 56  // seven blocks of eight (44 used)
};
static_assert(SHADE_FIELDS == SHADE_RECORD_FLOATS && SHADE_FIELDS % simd::LANES == 0, "record layout");
static_assert(VARYING_EYE_POSITION == 0 && VARYING_EYE_NORMAL == 3 && VARYING_UV == 6 && VARYING_COUNT == 8,
              "field layout");
constexpr int SHADE_BLOCKS = SHADE_FIELDS / simd::LANES;

// Per (triangle, tile): constants of the row loop.
struct TriangleInTile {
  const TriangleRecord* t;
  const DrawState* d;
  const ViewConstants* view;
  int samples;
  bool coverage, blend, mask, textured, phong, flatColour;
  bool geometry, uv, colours;  // which shading fields shadeLanes reads
  // Every pixel's alpha is the draw's base alpha (lit or unlit, untextured): packed once.
  bool drawAlpha;
  uint32_t drawAlphaBits;
  int32_t sampleOffset[3][MAX_SAMPLES];  // edge change from the centre to sample s (fits: |.| < 2^31)
  float depthOffset[MAX_SAMPLES];        // depth change from the centre to sample s
  float depthDx;
  float zTile, zTileDy;  // depth at the tile origin pixel centre (from double) and d/dy
  // The shading fields (ShadeField) in eight lanes: one triangle's splat, or eight triangles'
  // values gathered from their shading records (resolveVisibility's mixed batches).
  vf8 f[SHADE_FIELDS];
  const LightVectors8* lights = nullptr;  // splatLights(d.shade)
};

// Coverage of the eight pixels (bx .. bx+7, y) by sample s, from 64-bit edge values at (bx, y).
vi8 coverage64(const TriangleInTile& c, const int64_t e[3], int s, vi8 valid) noexcept {
  const TriangleRecord& t = *c.t;
  vi8 m = splati(0);
  for (int j = 0; j < simd::LANES; ++j) {
    bool in = true;
    for (int k = 0; k < 3; ++k)
      in &= e[k] + int64_t(j) * t.edgeA[k] + int64_t(c.sampleOffset[k][s]) >= 0;
    m[j] = in ? -1 : 0;
  }
  return m & valid;
}

vi8 coverage32(const TriangleInTile& c, const int64_t e[3], int s, vi8 valid) noexcept {
  const TriangleRecord& t = *c.t;
  const vi8 lane = simd::laneIndexi();
  const vi8 e0 = splati(int32_t(e[0] + c.sampleOffset[0][s])) + lane * int32_t(t.edgeA[0]);
  const vi8 e1 = splati(int32_t(e[1] + c.sampleOffset[1][s])) + lane * int32_t(t.edgeA[1]);
  const vi8 e2 = splati(int32_t(e[2] + c.sampleOffset[2][s])) + lane * int32_t(t.edgeA[2]);
  return ((e0 | e1 | e2) >= 0) & valid;
}

// Shades the pixels (bx + j, y) for the lanes in `active`; returns linear RGBA and, when the
// surface is wanted, eye position / normal / uv.
struct Shaded {
  vf8 rgba[4];
  vf8 position[3], normal[3], uv[2];
};

// Writes lane j's eye position, normal and uv to the target's surface buffer at tile pixel i.
void writeSurface(const TileContext& tile, const Shaded& sh, int j, size_t i) noexcept {
  const int x = tile.rect.x0 + int(i % TILE_SIZE), y = tile.rect.y0 + int(i / TILE_SIZE);
  SurfaceSample& out = tile.surface[size_t(y) * size_t(tile.view->width) + size_t(x)];
  out.eyePosition = Vec3f(sh.position[0][j], sh.position[1][j], sh.position[2][j]);
  out.eyeNormal = Vec3f(sh.normal[0][j], sh.normal[1][j], sh.normal[2][j]);
  out.uv = Vec2f(sh.uv[0][j], sh.uv[1][j]);
}

// fx, fy: tile-local pixel coordinates of the lanes (pixel centres relative to the tile's first).
// Inlined into its callers: their Shaded stays in registers unless the surface is written.
__attribute__((always_inline)) inline void shadeLanes(const TriangleInTile& c, vf8 fx, vf8 fy, uint32_t active,
                                                     Shaded& out) noexcept {
  const DrawState& d = *c.d;
  // A plane's value at the pixels: its value at the tile origin at f, its slopes `stride` apart.
  auto plane = [&](int f, int stride) { return c.f[f] + fx * c.f[f + stride] + fy * c.f[f + 2 * stride]; };
  // 1 / D, or 0 where D is not positive (pixels on a degenerate plane, where the weights are
  // meaningless): the varyings are 0 there, whose zero normal faces the eye below.
  const vf8 sum = plane(F_D, 1);
  const vf8 inv = simd::select(sum > splat(0.0f), splat(1.0f) / sum, splat(0.0f));
  auto varying = [&](int m) { return plane(F_VARYINGS + m, VARYING_COUNT) * inv; };
  const bool needGeometry = (c.phong && !d.shade.unlit) || c.view->writeSurface;
  if (needGeometry) {
    for (int i = 0; i < 3; ++i) out.position[i] = varying(VARYING_EYE_POSITION + i);
    vf8 n[3];
    for (int i = 0; i < 3; ++i) n[i] = varying(VARYING_EYE_NORMAL + i);
    const vf8 len = simd::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const vi8 ok = (len > splat(0.0f)) & (len < splat(INFINITY));
    // (The guarded division only where an active lane needs it: rare.)
    const bool allOk = (simd::bits(ok) & active) == active;
    const vf8 scale = c.f[F_FLIP] / (allOk ? len : simd::select(ok, len, splat(1.0f)));
    for (int i = 0; i < 3; ++i) out.normal[i] = n[i] * scale;
    if (!allOk) [[unlikely]] {
      // A zero or non-finite normal faces the eye instead.
      const vf8 pLen = simd::sqrt(out.position[0] * out.position[0] + out.position[1] * out.position[1] +
                                  out.position[2] * out.position[2]);
      const vi8 pOk = pLen > splat(0.0f);
      const vf8 pScale = splat(-1.0f) / simd::select(pOk, pLen, splat(1.0f));
      for (int i = 0; i < 3; ++i) {
        const vf8 fallback = simd::select(pOk, out.position[i] * pScale, splat(i == 2 ? 1.0f : 0.0f));
        out.normal[i] = simd::select(ok, out.normal[i], fallback);
      }
    }
  }
  if (c.textured || c.view->writeSurface)
    for (int i = 0; i < 2; ++i) out.uv[i] = varying(VARYING_UV + i);

  vf8 texel[4] = {splat(1.0f), splat(1.0f), splat(1.0f), splat(1.0f)};
  if (c.textured) {
    const TextureView& tex = *d.shade.texture;
    // d(N/D)/dx = (dN/dx - (N/D) dD/dx) / D.
    const vf8* gu = c.f + F_VARYINGS + VARYING_UV;  // the u plane: slopes at +8 and +16
    const vf8* gd = c.f + F_D;
    const vf8 dudx = (gu[VARYING_COUNT] - out.uv[0] * gd[1]) * inv;
    const vf8 dudy = (gu[2 * VARYING_COUNT] - out.uv[0] * gd[2]) * inv;
    const vf8 dvdx = (gu[VARYING_COUNT + 1] - out.uv[1] * gd[1]) * inv;
    const vf8 dvdy = (gu[2 * VARYING_COUNT + 1] - out.uv[1] * gd[2]) * inv;
    for (uint32_t m = active; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      const float lod = textureLod(tex, dudx[j], dvdx[j], dudy[j], dvdy[j]);
      const Vec4f s = sampleTexture(tex, d.filter, out.uv[0][j], out.uv[1][j], lod);
      texel[0][j] = s.r;
      texel[1][j] = s.g;
      texel[2][j] = s.b;
      texel[3][j] = s.a;
    }
  }

  if (d.shade.unlit) {
    // Unlit (markers, debug geometry): the base colour times the texture, in every model.
    const Vec4f& f = d.shade.baseColour;
    for (int i = 0; i < 4; ++i) out.rgba[i] = splat(f[i]) * texel[i];
  } else if (c.phong) {
    const Vec4f& f = d.shade.baseColour;
    const vf8 base[4] = {splat(f.r) * texel[0], splat(f.g) * texel[1], splat(f.b) * texel[2], splat(f.a) * texel[3]};
    lightSurface8(d.shade, *c.lights, base, out.position, out.normal, out.rgba);
  } else if (c.flatColour) {
    for (int i = 0; i < 4; ++i) out.rgba[i] = c.f[F_COLOUR + i] * texel[i];
  } else {
    for (int i = 0; i < 4; ++i) out.rgba[i] = plane(F_COLOUR + i, 4) * inv * texel[i];
  }
}


uint32_t blendOver(uint32_t dst, const vf8 rgba[4], int j) noexcept {
  const float a = rgba[3][j] < 0.0f ? 0.0f : (rgba[3][j] > 1.0f ? 1.0f : rgba[3][j]);
  const float dr = decodeSrgb8(uint8_t(dst)), dg = decodeSrgb8(uint8_t(dst >> 8)), db = decodeSrgb8(uint8_t(dst >> 16));
  const float da = float(dst >> 24) / 255.0f;
  return packSrgba8(Vec4f(rgba[0][j] * a + dr * (1.0f - a), rgba[1][j] * a + dg * (1.0f - a),
                          rgba[2][j] * a + db * (1.0f - a), a + da * (1.0f - a)));
}

// Pixels that passed the depth test, waiting to be shaded eight at a time (small triangles cover
// one to three pixels per row: shading rows would leave most lanes idle).
struct FragmentQueue {
  uint16_t index[simd::LANES] = {};    // tile-local pixel, y * TILE_SIZE + x
  uint16_t samples[simd::LANES] = {};  // bit s: sample s passed
  int count = 0;
};

// Shades the queued pixels and writes colour (and, for alpha-tested draws, depth), id, surface.
template <int S>
void flush(const TriangleInTile& c, FragmentQueue& queue, TileContext& tile, float zMin, float zMax,
           bool count = true) noexcept {
  const TriangleRecord& t = *c.t;
  const DrawState& d = *c.d;
  TileBuffers& buf = *tile.buffers;
  const int n = queue.count;
  queue.count = 0;
  typedef uint16_t vh8 __attribute__((vector_size(16)));
  vh8 index16;
  std::memcpy(&index16, queue.index, sizeof index16);
  const vi8 index = __builtin_convertvector(index16, vi8);
  const vf8 fx = __builtin_convertvector(index & (TILE_SIZE - 1), vf8);
  static_assert((TILE_SIZE & (TILE_SIZE - 1)) == 0 && TILE_PIXELS <= 65536, "fy = index >> log2(TILE_SIZE)");
  const vf8 fy = __builtin_convertvector(index >> std::countr_zero(unsigned(TILE_SIZE)), vf8);
  const uint32_t active = (1u << n) - 1u;
  // Where the pixels are shaded: their centres, but at several samples a pixel that is not
  // covered whole is shaded at the mean of its covered samples (as GL's centroid qualifier).
  // That point is inside the triangle; the centre may not be, and there the interpolation
  // planes extrapolate (and beyond the triangle's horizon D <= 0, where shading gives up).
  vf8 sx = fx, sy = fy;
  if constexpr (S > 1) {
    constexpr uint32_t ALL = (1u << S) - 1u;
    const ViewConstants& view = *tile.view;
    for (int j = 0; j < n; ++j) {
      const uint32_t covered = queue.samples[j];
      if (covered == ALL) continue;
      float ox = 0.0f, oy = 0.0f;
      for (uint32_t b = covered; b; b &= b - 1) {
        const int s = std::countr_zero(b);
        ox += view.sampleX[s];
        oy += view.sampleY[s];
      }
      const float inv = 1.0f / float(std::popcount(covered));
      sx[j] += ox * inv;
      sy[j] += oy * inv;
    }
  }
  Shaded sh;
  shadeLanes(c, sx, sy, active, sh);
  uint32_t keep = active;
  if (c.mask) {
    keep &= simd::bits(sh.rgba[3] >= splat(d.alphaCutoff));
    // Alpha-tested fragments write depth only now, once they are known to stay.
    const vf8 zCentre = splat(c.zTile) + fx * splat(c.depthDx) + fy * splat(c.zTileDy);
    for (uint32_t m = keep; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      for (int s = 0; s < S; ++s)
        if (queue.samples[j] >> s & 1u) {
          const float z = zCentre[j] + c.depthOffset[s];
          buf.depth[size_t(s) * TILE_PIXELS + queue.index[j]] = z < zMin ? zMin : (z > zMax ? zMax : z);
        }
    }
  }
  if (count) tile.fragments += uint64_t(std::popcount(keep));
  if (c.blend) {
    for (uint32_t m = keep; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      for (int s = 0; s < S; ++s)
        if (queue.samples[j] >> s & 1u) {
          uint32_t& p = buf.colour[size_t(s) * TILE_PIXELS + queue.index[j]];
          p = blendOver(p, sh.rgba, j);
        }
    }
    return;
  }
  const vu8 packed = packSrgba8x8(sh.rgba);
  for (uint32_t m = keep; m; m &= m - 1) {
    const int j = std::countr_zero(m);
    const uint32_t samples = queue.samples[j];
    const size_t i = queue.index[j];
    if (S == 1) {
      buf.colour[i] = packed[j];
      buf.vis[i] = NO_VISIBLE;  // this colour is final: no deferred shading over it
    } else {
      for (int s = 0; s < S; ++s)
        if (samples >> s & 1u) buf.colour[size_t(s) * TILE_PIXELS + i] = packed[j];
    }
    if (samples & 1u) {
      if (tile.view->writeIds) buf.id[i] = t.primitiveId;
      if (tile.surface) writeSurface(tile, sh, j, i);
    }
  }
}

// The draw-level part of TriangleInTile: what the draw's material and the view ask shadeLanes for.
void prepareDrawInTile(const DrawState& d, const ViewConstants& view, TriangleInTile& c,
                       const LightVectors8* lights) noexcept {
  c.lights = lights;
  c.d = &d;
  c.view = &view;
  c.samples = view.samples;
  c.coverage = view.mode == ShadingMode::CoverageCount;
  c.blend = d.alphaMode == AlphaMode::Blend;
  c.mask = d.alphaMode == AlphaMode::Mask;
  c.textured = d.shade.texture != nullptr;
  // Unlit materials need no special case: lightSurface8 and lightTriangle return the base colour.
  c.phong = d.shading == ShadingModel::Phong;
  c.flatColour = d.shading == ShadingModel::Flat;
  c.geometry = (c.phong && !d.shade.unlit) || view.writeSurface;
  c.uv = c.textured || view.writeSurface;
  c.colours = !c.phong && !d.shade.unlit;
  c.drawAlpha = !c.textured && (c.phong || d.shade.unlit);
  c.drawAlphaBits = c.drawAlpha ? packSrgba8(Vec4f(0.0f, 0.0f, 0.0f, d.shade.baseColour.a)) & 0xFF000000u : 0u;
}

// The packed colours of shaded lanes (packSrgba8x8; the draw's alpha bits where it has one).
inline vu8 packShaded(const TriangleInTile& c, const vf8 rgba[4]) noexcept {
  return c.drawAlpha ? packSrgb8x8(rgba, c.drawAlphaBits) : packSrgba8x8(rgba);
}

// Calls use(first, count) for each run of shading fields shadeLanes reads for c's draw (the
// D plane and flip always; F_ID is the callers' own).
template <class Use>
void forShadedFields(const TriangleInTile& c, Use&& use) {
  use(F_D, 4);
  if (c.geometry || c.uv) use(F_VARYINGS, 3 * VARYING_COUNT);
  if (c.colours) use(F_COLOUR, c.flatColour ? 4 : 12);
}

// Bit b set when a mixed batch needs block b of its lanes' records (fields [8b, 8b + 8)): the
// fields shadeLanes reads and the id.
uint32_t shadeBlocks(const TriangleInTile& c) noexcept {
  uint32_t fields[2] = {0, 0};  // bit i of the 56 fields
  auto use = [&](int first, int count) {
    for (int i = first; i < first + count; ++i) fields[i / 32] |= 1u << (i % 32);
  };
  forShadedFields(c, use);
  use(F_ID, 1);
  uint32_t blocks = 0;
  for (int b = 0; b < SHADE_BLOCKS; ++b)
    if ((fields[b / 4] >> (8 * (b % 4))) & 0xFFu) blocks |= 1u << b;
  return blocks;
}

// A triangle's shading fields in the tile (those c's draw reads; the rest are left as they are).
void shadeRecord(const TriangleRecord& t, const TileContext& tile, const TriangleInTile& c, float* f) noexcept {
  const double tx = double(tile.rect.x0 - t.originX), ty = double(tile.rect.y0 - t.originY);
  // q_k at the tile origin and its slopes, in double; a plane of sum q_k a_k rounded once.
  double q[3][3];
  for (int k = 0; k < 3; ++k) {
    q[k][0] = t.q[k][0] + t.q[k][1] * tx + t.q[k][2] * ty;
    q[k][1] = t.q[k][1];
    q[k][2] = t.q[k][2];
  }
  for (int i = 0; i < 3; ++i) f[F_D + i] = float(q[0][i] + q[1][i] + q[2][i]);  // D = sum q_k
  f[F_FLIP] = t.backFacing ? -1.0f : 1.0f;
  f[F_ID] = std::bit_cast<float>(t.primitiveId);
  // The same sums four varyings (or colour channels) at a time, in double lanes: planes of
  // several values v (four floats per vertex at a[k]) to out (value), out + stride, + 2 stride.
  typedef double vd4 __attribute__((vector_size(32)));
  typedef float vf4 __attribute__((vector_size(16)));
  auto planes4 = [&](float* out, int stride, const float* a0, const float* a1, const float* a2) {
    vf4 v[3];
    std::memcpy(&v[0], a0, sizeof v[0]);
    std::memcpy(&v[1], a1, sizeof v[1]);
    std::memcpy(&v[2], a2, sizeof v[2]);
    const vd4 w[3] = {__builtin_convertvector(v[0], vd4), __builtin_convertvector(v[1], vd4),
                      __builtin_convertvector(v[2], vd4)};
    for (int i = 0; i < 3; ++i) {
      const vf4 n = __builtin_convertvector(w[0] * q[0][i] + w[1] * q[1][i] + w[2] * q[2][i], vf4);
      std::memcpy(out + i * stride, &n, sizeof n);
    }
  };
  if (c.geometry || c.uv)
    for (int m = 0; m < VARYING_COUNT; m += 4)
      planes4(f + F_VARYINGS + m, VARYING_COUNT, &t.varyings[0][m], &t.varyings[1][m], &t.varyings[2][m]);
  if (c.colours) {
    if (c.flatColour)
      std::memcpy(f + F_COLOUR, &t.colour[0], 4 * sizeof(float));
    else
      planes4(f + F_COLOUR, 4, &t.colour[0][0], &t.colour[1][0], &t.colour[2][0]);
  }
}

// The per-(triangle, tile) constants of shading and, when rowLoop, of rasterizeSamples's row
// loop (coverage and depth; resolveVisibility shades pixels whose depth is already final).
// record: where the shading fields go (resolveVisibility's record of the triangle), or null.
template <int S>
void prepareTriangleInTile(const TriangleRecord& t, const DrawState& d, const TileContext& tile, TriangleInTile& c,
                           const LightVectors8* lights, bool rowLoop = true, float* record = nullptr) noexcept {
  const ViewConstants& view = *tile.view;
  prepareDrawInTile(d, view, c, lights);
  c.t = &t;
  if (rowLoop) {
    const double tx = double(tile.rect.x0 - t.originX), ty = double(tile.rect.y0 - t.originY);
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < S; ++s)
        c.sampleOffset[k][s] = t.edgeSubA[k] * view.sampleSubX[s] + t.edgeSubB[k] * view.sampleSubY[s];
    c.depthDx = float(t.depth[1]);
    for (int s = 0; s < S; ++s)
      c.depthOffset[s] = float(t.depth[1] * view.sampleX[s] + t.depth[2] * view.sampleY[s]);
    c.zTile = float(t.depth[0] + t.depth[1] * tx + t.depth[2] * ty);
    c.zTileDy = float(t.depth[2]);
  }
  alignas(32) float local[SHADE_FIELDS];
  float* f = record ? record : local;
  shadeRecord(t, tile, c, f);
  // Only the fields shadeLanes reads (not F_ID: shadeVisible writes the record's id itself).
  forShadedFields(c, [&](int first, int count) {
    for (int i = first; i < first + count; ++i) c.f[i] = splat(f[i]);
  });
}

// The shading pass (several samples, blended or alpha-tested draws, coverage counts), specialized
// per sample count so its per-sample arrays live in registers: coverage, depth test and shading
// of the passing pixels.
template <int S>
void rasterizeSamples(const TriangleRecord& t, const DrawState& d, TileContext& tile, const PixelRect& r) noexcept {
  const ViewConstants& view = *tile.view;
  TileBuffers& buf = *tile.buffers;

  TriangleInTile c;
  LightVectors8 lights;
  splatLights(d.shade, lights);
  prepareTriangleInTile<S>(t, d, tile, c, &lights);
  int64_t reachTerm[3];
  for (int k = 0; k < 3; ++k)
    reachTerm[k] = (absI(t.edgeSubA[k]) + absI(t.edgeSubB[k])) * int64_t(view.sampleReach);
  const vf8 laneF = simd::laneIndex();
  FragmentQueue queue;
  const vi8 laneI = simd::laneIndexi();
  const float zMin = t.depthMin, zMax = t.depthMax;
  // One row of eight lanes, lane 0 at pixel (bx, y); e: edge values at (bx, y) (advanced by a
  // row on return). Covered samples are depth-tested and the passing pixels queued.
  auto row = [&](int y, int bx, int64_t* e, vi8 valid, bool accept, bool fits, bool& allPassed) {
    const size_t li = size_t(y - tile.rect.y0) * TILE_SIZE + size_t(bx - tile.rect.x0);
    vi8 cov[S];
    uint32_t anyCovered = 0;
    for (int s = 0; s < S; ++s) {
      cov[s] = accept ? valid : (fits ? coverage32(c, e, s, valid) : coverage64(c, e, s, valid));
      anyCovered |= simd::bits(cov[s]);
    }
    for (int k = 0; k < 3; ++k) e[k] += t.edgeB[k];
    if (!anyCovered) {
      allPassed = false;
      return;
    }
    if (c.coverage) {
      for (int s = 0; s < S; ++s) {
        uint32_t* p = buf.count.data() + size_t(s) * TILE_PIXELS + li;
        simd::storeu(p, simd::loadu(p) + (vu8)(cov[s] & 1));
        tile.fragments += uint64_t(std::popcount(simd::bits(cov[s])));
      }
      return;
    }
    const float zRow = float(t.depth[0] + t.depth[1] * double(bx - t.originX) + t.depth[2] * double(y - t.originY));
    const vf8 zCentre = splat(zRow) + laneF * splat(c.depthDx);
    vi8 pass[S];
    vf8 z[S];
    uint32_t passBits[S];
    uint32_t anyPass = 0;
    for (int s = 0; s < S; ++s) {
      z[s] = simd::vmin(simd::vmax(zCentre + splat(c.depthOffset[s]), splat(zMin)), splat(zMax));
      const vf8 stored = simd::load(buf.depth.data() + size_t(s) * TILE_PIXELS + li);
      pass[s] = cov[s] & (z[s] > stored);
      const uint32_t b = simd::bits(pass[s]);
      passBits[s] = b;
      anyPass |= b;
      if (b != 0xFFu) allPassed = false;
    }
    if (!anyPass) return;
    if (!c.blend && !c.mask)
      for (int s = 0; s < S; ++s) {
        float* q = buf.depth.data() + size_t(s) * TILE_PIXELS + li;
        simd::store(q, simd::select(pass[s], z[s], simd::load(q)));
      }
    // A mostly covered row (large triangles) is shaded in place with contiguous stores; the
    // pixels of sparse rows are queued and shaded eight at a time.
    if (S == 1 && !c.blend && !c.mask && std::popcount(anyPass) > simd::LANES / 2) {
      Shaded sh;
      const vf8 fx = splat(float(bx - tile.rect.x0)) + laneF, fy = splat(float(y - tile.rect.y0));
      shadeLanes(c, fx, fy, anyPass, sh);
      const vu8 packed = packSrgba8x8(sh.rgba);
      uint32_t* colour = buf.colour.data() + li;
      simd::storeu(colour, simd::selectu(pass[0], packed, simd::loadu(colour)));
      uint32_t* vis = buf.vis.data() + li;
      simd::storeu(vis, simd::selectu(pass[0], vu8{0, 0, 0, 0, 0, 0, 0, 0} + NO_VISIBLE, simd::loadu(vis)));
      if (tile.view->writeIds) {
        uint32_t* id = buf.id.data() + li;
        const vu8 ids = vu8{0, 0, 0, 0, 0, 0, 0, 0} + t.primitiveId;
        simd::storeu(id, simd::selectu(pass[0], ids, simd::loadu(id)));
      }
      if (tile.surface)
        for (uint32_t m = anyPass; m; m &= m - 1) {
          const int j = std::countr_zero(m);
          writeSurface(tile, sh, j, li + size_t(j));
        }
      tile.fragments += uint64_t(std::popcount(anyPass));
      return;
    }
    // Queue the passing pixels; shading runs on eight queued pixels at a time.
    for (uint32_t m = anyPass; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      uint32_t samples = 0;
      for (int s = 0; s < S; ++s) samples |= ((passBits[s] >> j) & 1u) << s;
      queue.index[queue.count] = uint16_t(li + size_t(j));
      queue.samples[queue.count] = uint16_t(samples);
      if (++queue.count == simd::LANES) flush<S>(c, queue, tile, zMin, zMax);
    }
  };

  // A small triangle at most eight pixels wide (most of a detailed model) is one lane run per
  // row across its box: no block set-up, and no row split where it straddles two blocks.
  if (t.small && r.x1 - r.x0 <= simd::LANES) {
    int64_t e[3];
    for (int k = 0; k < 3; ++k)
      e[k] = t.edgeC[k] + int64_t(r.x0 - t.originX) * t.edgeA[k] + int64_t(r.y0 - t.originY) * t.edgeB[k];
    const vi8 valid = laneI < splati(r.x1 - r.x0);
    bool allPassed = false;
    for (int y = r.y0; y < r.y1; ++y) row(y, r.x0, e, valid, false, true, allPassed);
    if (queue.count) flush<S>(c, queue, tile, zMin, zMax);
    return;
  }
  const int blockX0 = r.x0 - r.x0 % BLOCK_SIZE;
  const int blockY0 = r.y0 - r.y0 % BLOCK_SIZE;
  // Trivial reject / accept per whole 8x8 block (a superset of the clipped part, so both stay
  // conservative), with the block-corner offsets of each edge precomputed; edge values stepped
  // from block to block.
  int64_t eRow[3], hiOff[3], loOff[3];
  for (int k = 0; k < 3; ++k) {
    eRow[k] = t.edgeC[k] + int64_t(blockX0 - t.originX) * t.edgeA[k] + int64_t(blockY0 - t.originY) * t.edgeB[k];
    const int64_t ax = t.edgeA[k] * (BLOCK_SIZE - 1), by = t.edgeB[k] * (BLOCK_SIZE - 1);
    hiOff[k] = (ax > 0 ? ax : 0) + (by > 0 ? by : 0) + reachTerm[k];
    loOff[k] = (ax < 0 ? ax : 0) + (by < 0 ? by : 0) - reachTerm[k];
  }
  for (int by = blockY0; by < r.y1; by += BLOCK_SIZE) {
    const int y0 = by > r.y0 ? by : r.y0;
    const int y1 = by + BLOCK_SIZE < r.y1 ? by + BLOCK_SIZE : r.y1;
    int64_t eBlock[3] = {eRow[0], eRow[1], eRow[2]};
    for (int k = 0; k < 3; ++k) eRow[k] += BLOCK_SIZE * t.edgeB[k];
    for (int bx = blockX0; bx < r.x1; bx += BLOCK_SIZE) {
      const int x0 = bx > r.x0 ? bx : r.x0;
      const int x1 = bx + BLOCK_SIZE < r.x1 ? bx + BLOCK_SIZE : r.x1;
      bool reject = false, accept = true, fits = t.small;
      int64_t e[3];  // at the centre of pixel (bx, y0); the block's lanes are bx .. bx+7
      for (int k = 0; k < 3; ++k) {
        reject |= eBlock[k] + hiOff[k] < 0;
        accept &= eBlock[k] + loOff[k] >= 0;
        e[k] = eBlock[k] + int64_t(y0 - by) * t.edgeB[k];
      }
      if (!fits) {
        fits = true;
        for (int k = 0; k < 3; ++k)
          fits &= absI(eBlock[k]) + 8 * (absI(t.edgeA[k]) + absI(t.edgeB[k])) + reachTerm[k] < (int64_t(1) << 30);
      }
      for (int k = 0; k < 3; ++k) eBlock[k] += BLOCK_SIZE * t.edgeA[k];
      if (reject) continue;
      const int block = ((by - tile.rect.y0) / BLOCK_SIZE) * (TILE_SIZE / BLOCK_SIZE) + (bx - tile.rect.x0) / BLOCK_SIZE;
      if (!c.coverage && zMax <= buf.blockMin[block]) {
        ++tile.blocksOccluded;
        continue;
      }
      const vi8 valid = (laneI >= splati(x0 - bx)) & (laneI < splati(x1 - bx));
      const bool fullBlock = accept && x0 == bx && x1 == bx + BLOCK_SIZE && y0 == by && y1 == by + BLOCK_SIZE;
      bool allPassed = fullBlock && !c.blend && !c.mask;

      for (int y = y0; y < y1; ++y) row(y, bx, e, valid, accept, fits, allPassed);
      // Every sample of the block now holds a depth >= this triangle's nearest-far bound.
      if (allPassed && zMin > buf.blockMin[block]) buf.blockMin[block] = zMin;
    }
  }
  if (queue.count) flush<S>(c, queue, tile, zMin, zMax);
}

// Triangles at most this many pixels wide (and small) skip the 8x8 block traversal of the deferred
// pass: 2CylinderEngine's block-path triangles are 58 % at most 16 px wide and 61 % at most 8 px
// tall, where per-block set-up and tests cost more than the rows they would skip. (callgrind per
// frame, engine: 106.8M blocks only, 104.6M at 16, 104.2M at 24, 104.0M at 32.)
constexpr int NARROW_RUN_PX = 24;

// Edge function k of t at the centre of pixel (x, y), sub-pixel^2 units (64 bits).
inline int64_t edgeAtPixel(const TriangleRecord& t, int x, int y, int k) noexcept {
  return t.edgeC[k] + int64_t(x - t.originX) * t.edgeA[k] + int64_t(y - t.originY) * t.edgeB[k];
}

// The deferred pass for a small triangle at most four pixels wide in the tile (slivers of a
// detailed model: cylinder sides; most of a million-triangle mesh): two rows per vector, lanes
// 0-3 in row y and 4-7 in row y + 1, half the row steps. Its own function: the other paths'
// set-up (and the stack frame they need) is not paid by these, the commonest calls. The sample
// is the pixel centre (the deferred pass runs at one sample: samplePattern(1) is the centre).
uint32_t rasterizeDeferredQuarter(const TriangleRecord& t, TileContext& tile, const PixelRect& r,
                                  uint32_t visIndex) noexcept {
  TileBuffers& buf = *tile.buffers;
  float* const depth = buf.depth.data();
  uint32_t* const vis = buf.vis.data();
  const vi8 laneI = simd::laneIndexi();
  const vi8 column = laneI & 3, rowOfLane = laneI >> 2;
  const vf8 columnF = __builtin_convertvector(column, vf8), rowF = __builtin_convertvector(rowOfLane, vf8);
  vi8 ev[3], step2[3];
  for (int k = 0; k < 3; ++k) {
    ev[k] = splati(int32_t(edgeAtPixel(t, r.x0, r.y0, k))) + column * int32_t(t.edgeA[k]) +
            rowOfLane * int32_t(t.edgeB[k]);
    step2[k] = splati(int32_t(2 * t.edgeB[k]));
  }
  const vi8 inColumns = column < splati(r.x1 - r.x0);
  const vf8 zStep = columnF * splat(float(t.depth[1])) + rowF * splat(float(t.depth[2]));
  const double zX = t.depth[0] + t.depth[1] * double(r.x0 - t.originX);
  const vf8 zMin = splat(t.depthMin), zMax = splat(t.depthMax);
  const vu8 visValue = vu8{0, 0, 0, 0, 0, 0, 0, 0} + visIndex;
  uint64_t fragments = 0;
  for (int y = r.y0; y < r.y1; y += 2) {
    const bool second = y + 1 < r.y1;
    const vi8 valid = inColumns & (second ? splati(-1) : (rowOfLane == 0));
    const vi8 cov = ((ev[0] | ev[1] | ev[2]) >= 0) & valid;
    for (int k = 0; k < 3; ++k) ev[k] += step2[k];
    const size_t li = size_t(y - tile.rect.y0) * TILE_SIZE + size_t(r.x0 - tile.rect.x0);
    const float zRow = float(zX + t.depth[2] * double(y - t.originY));
    // (No centre offset to add: the other paths' +0 there makes no difference after the clamp,
    // whose vmax turns a -0 into its bound either way.)
    const vf8 z = simd::vmin(simd::vmax(splat(zRow) + zStep, zMin), zMax);
    // Two rows of four: gather the halves, test, write them back (whether or not a lane is
    // covered or passes, as the other paths: then the same values; a branch on it mispredicts).
    // (Without a second row, lanes 4-7 read +inf depths: they never pass, and are not stored.)
    static constexpr float NO_ROW[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    float* d0 = depth + li;
    float* d1 = second ? d0 + TILE_SIZE : nullptr;
    const vf8 stored = simd::joinHalves(d0, d1 ? d1 : NO_ROW);
    const vi8 pass = cov & (z > stored);
    const uint32_t passBits = simd::bits(pass);
    simd::splitHalves(simd::select(pass, z, stored), d0, d1);
    uint32_t* v0 = vis + li;
    uint32_t* v1 = d1 ? v0 + TILE_SIZE : nullptr;
    simd::splitHalves(simd::selectu(pass, visValue, simd::joinHalves(v0, v1 ? v1 : v0)), v0, v1);
    fragments += uint64_t(std::popcount(passBits));
  }
  tile.fragments += fragments;
  return uint32_t(fragments);
}

// The deferred raster pass (one sample, opaque draws, lit): coverage and the depth test only,
// the nearest triangle's index into the visibility buffer; the tile's visible pixels are shaded
// once each when the tile is finished (resolveVisibility). Edge values run in 32-bit lanes
// stepped by one add per row wherever they fit (small triangles everywhere, others per 8x8
// block); row depths come from double, as in rasterizeSamples. Returns how many pixels passed
// the depth test (a bound on how many stay visible).
uint32_t rasterizeDeferred(const TriangleRecord& t, TileContext& tile, const PixelRect& r, uint32_t visIndex) noexcept {
  const ViewConstants& view = *tile.view;
  if (t.small && r.x1 - r.x0 <= simd::LANES / 2 && view.sampleReach == 0) return rasterizeDeferredQuarter(t, tile, r, visIndex);
  TileBuffers& buf = *tile.buffers;
  float* const depth = buf.depth.data();
  uint32_t* const vis = buf.vis.data();
  int32_t sampleOffset[3] = {0, 0, 0};  // edge change from the pixel centre to the sample
  if (view.sampleReach != 0)               // else the sample is the centre
    for (int k = 0; k < 3; ++k)
      sampleOffset[k] = t.edgeSubA[k] * view.sampleSubX[0] + t.edgeSubB[k] * view.sampleSubY[0];
  const float depthDx = float(t.depth[1]);
  // At the pixel centre (one sample, no offset) the offset is +-0, which the clamp to
  // [depthMin, depthMax] (> 0) makes no difference to: no double arithmetic for it.
  const vf8 depthOffset =
      view.sampleReach != 0 ? splat(float(t.depth[1] * view.sampleX[0] + t.depth[2] * view.sampleY[0])) : splat(0.0f);
  const vf8 laneF = simd::laneIndex();
  const vi8 laneI = simd::laneIndexi();
  const vf8 zLane = laneF * splat(depthDx);
  const vf8 zMin = splat(t.depthMin), zMax = splat(t.depthMax);
  const vu8 visValue = vu8{0, 0, 0, 0, 0, 0, 0, 0} + visIndex;
  uint64_t fragments = 0;
  // Depth test of the covered lanes of one row at tile-local index li; returns the passing lanes.
  // whole: every lane covered (a trivially accepted full block), where all eight usually pass
  // (overdraw of large triangles): then plain stores.
  auto depthRow = [&](size_t li, vi8 cov, float zRow, bool whole = false) -> uint32_t {
    const vf8 z = simd::vmin(simd::vmax(splat(zRow) + zLane + depthOffset, zMin), zMax);
    float* at = depth + li;
    const vf8 stored = simd::load(at);
    const vi8 pass = cov & (z > stored);
    const uint32_t b = simd::bits(pass);
    if (whole && b == 0xFFu) {
      simd::store(at, z);
      simd::storeu(vis + li, visValue);
      fragments += simd::LANES;
    } else {
      // Stored whether or not a lane passed (then the same values): whether one does is
      // unpredictable at a triangle's edges, and a mispredicted branch costs more.
      simd::store(at, simd::select(pass, z, stored));
      uint32_t* v = vis + li;
      simd::storeu(v, simd::selectu(pass, visValue, simd::loadu(v)));
      fragments += uint64_t(std::popcount(b));
    }
    return b;
  };

  // Lane j's edge offset j * A_k in 32 bits (wrapping arithmetic: only used where it fits), and
  // the row step, for the paths eight lanes wide (the four-wide path above steps two rows).
  vi8 laneA[3], rowB[3];
  for (int k = 0; k < 3; ++k) {
    laneA[k] = (vi8)((vu8)laneI * uint32_t(t.edgeA[k]));
    rowB[k] = splati(int32_t(t.edgeB[k]));
  }
  if (t.small && r.x1 - r.x0 <= simd::LANES) {
    // At most eight pixels wide (most of a detailed model): one lane run per row across its box.
    vi8 ev[3];
    for (int k = 0; k < 3; ++k)
      ev[k] = splati(int32_t(edgeAtPixel(t, r.x0, r.y0, k) + sampleOffset[k])) + laneA[k];
    const vi8 valid = laneI < splati(r.x1 - r.x0);
    const double zX = t.depth[0] + t.depth[1] * double(r.x0 - t.originX);
    size_t li = size_t(r.y0 - tile.rect.y0) * TILE_SIZE + size_t(r.x0 - tile.rect.x0);
    for (int y = r.y0; y < r.y1; ++y, li += TILE_SIZE) {
      const vi8 cov = ((ev[0] | ev[1] | ev[2]) >= 0) & valid;
      for (int k = 0; k < 3; ++k) ev[k] += rowB[k];
      depthRow(li, cov, float(zX + t.depth[2] * double(y - t.originY)));
    }
    tile.fragments += fragments;
    return uint32_t(fragments);
  }
  if (t.small && r.x1 - r.x0 <= NARROW_RUN_PX) {
    // Nine to NARROW_RUN_PX pixels wide (slivers of a detailed model; most span a few rows):
    // the block path's lane runs (8-aligned, so the row depths are the same values) row by row,
    // without the per-block set-up and tests. The hierarchical depth test only skips work, so
    // leaving it out changes no pixel.
    const int bx0 = r.x0 - r.x0 % BLOCK_SIZE;
    const int runs = (r.x1 - bx0 + simd::LANES - 1) / simd::LANES;
    constexpr int MAX_RUNS = NARROW_RUN_PX / simd::LANES + 1;  // an unaligned box spans one more
    vi8 ev[MAX_RUNS][3], valid[MAX_RUNS];
    double zX[MAX_RUNS];
    for (int j = 0; j < runs; ++j) {
      const int bx = bx0 + j * simd::LANES;
      for (int k = 0; k < 3; ++k)
        ev[j][k] = splati(int32_t(edgeAtPixel(t, bx, r.y0, k) + sampleOffset[k])) + laneA[k];
      valid[j] = (laneI >= splati(r.x0 - bx)) & (laneI < splati(r.x1 - bx));
      zX[j] = t.depth[0] + t.depth[1] * double(bx - t.originX);
    }
    size_t li = size_t(r.y0 - tile.rect.y0) * TILE_SIZE + size_t(bx0 - tile.rect.x0);
    for (int y = r.y0; y < r.y1; ++y, li += TILE_SIZE) {
      const double zY = t.depth[2] * double(y - t.originY);
      for (int j = 0; j < runs; ++j) {
        const vi8 cov = ((ev[j][0] | ev[j][1] | ev[j][2]) >= 0) & valid[j];
        for (int k = 0; k < 3; ++k) ev[j][k] += rowB[k];
        depthRow(li + size_t(j) * simd::LANES, cov, float(zX[j] + zY));
      }
    }
    tile.fragments += fragments;
    return uint32_t(fragments);
  }
  // Larger: 8x8 blocks with trivial reject / accept per whole block (a superset of the clipped
  // part, so both stay conservative; block-corner offsets of each edge precomputed; edge values
  // stepped from block to block) and the hierarchical depth test.
  int64_t reachTerm[3];
  for (int k = 0; k < 3; ++k)
    reachTerm[k] = (absI(t.edgeSubA[k]) + absI(t.edgeSubB[k])) * int64_t(view.sampleReach);
  const int blockX0 = r.x0 - r.x0 % BLOCK_SIZE;
  const int blockY0 = r.y0 - r.y0 % BLOCK_SIZE;
  // The three edges in the lanes of one 64-bit vector (lane 3 idle: 0, never rejects, always
  // accepts).
  using simd::vl4;
  vl4 eRow = {0, 0, 0, 0}, hiOff = {0, 0, 0, 0}, loOff = {0, 0, 0, 0}, blockStepX = {0, 0, 0, 0},
      blockStepY = {0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    eRow[k] = edgeAtPixel(t, blockX0, blockY0, k);
    const int64_t ax = t.edgeA[k] * (BLOCK_SIZE - 1), by = t.edgeB[k] * (BLOCK_SIZE - 1);
    hiOff[k] = (ax > 0 ? ax : 0) + (by > 0 ? by : 0) + reachTerm[k];
    loOff[k] = (ax < 0 ? ax : 0) + (by < 0 ? by : 0) - reachTerm[k];
    blockStepX[k] = BLOCK_SIZE * t.edgeA[k];
    blockStepY[k] = BLOCK_SIZE * t.edgeB[k];
  }
  const vl4 zero = {0, 0, 0, 0};
  const float zFar = t.depthMax, zNear = t.depthMin;
  // Blocks are aligned to the tile (tile origins are multiples of BLOCK_SIZE): local indices.
  static_assert(TILE_SIZE % BLOCK_SIZE == 0 && (BLOCK_SIZE & (BLOCK_SIZE - 1)) == 0, "block index by shifts");
  constexpr int BLOCK_SHIFT = std::countr_zero(unsigned(BLOCK_SIZE));
  for (int by = blockY0; by < r.y1; by += BLOCK_SIZE) {
    const int y0 = by > r.y0 ? by : r.y0;
    const int y1 = by + BLOCK_SIZE < r.y1 ? by + BLOCK_SIZE : r.y1;
    const bool fullRows = y0 == by && y1 == by + BLOCK_SIZE;
    const int blockRow = ((by - tile.rect.y0) >> BLOCK_SHIFT) * (TILE_SIZE / BLOCK_SIZE);
    vl4 eBlock = eRow;
    eRow += blockStepY;
    for (int bx = blockX0; bx < r.x1; bx += BLOCK_SIZE) {
      const vl4 here = eBlock;  // at the centre of pixel (bx, by)
      eBlock += blockStepX;
      if (simd::any((vl4)(here + hiOff < zero))) continue;  // outside an edge everywhere
      const bool accept = !simd::any((vl4)(here + loOff < zero));
      const int block = blockRow + ((bx - tile.rect.x0) >> BLOCK_SHIFT);
      if (zFar <= buf.blockMin[block]) {
        ++tile.blocksOccluded;
        continue;
      }
      int64_t e[3] = {here[0], here[1], here[2]};  // at (bx, y0) once moved down; lanes bx .. bx+7
      bool fits = t.small;
      if (!accept) {
        if (!fits) {
          fits = true;
          for (int k = 0; k < 3; ++k)
            fits &= absI(e[k]) + 8 * (absI(t.edgeA[k]) + absI(t.edgeB[k])) + reachTerm[k] < (int64_t(1) << 30);
        }
        if (y0 != by)
          for (int k = 0; k < 3; ++k) e[k] += int64_t(y0 - by) * t.edgeB[k];
      }
      const int x0 = bx > r.x0 ? bx : r.x0;
      const int x1 = bx + BLOCK_SIZE < r.x1 ? bx + BLOCK_SIZE : r.x1;
      const vi8 valid = (laneI >= splati(x0 - bx)) & (laneI < splati(x1 - bx));
      bool allPassed = accept && fullRows && x0 == bx && x1 == bx + BLOCK_SIZE;
      const double zX = t.depth[0] + t.depth[1] * double(bx - t.originX);
      size_t li = size_t(y0 - tile.rect.y0) * TILE_SIZE + size_t(bx - tile.rect.x0);
      if (accept) {
        const bool whole = x0 == bx && x1 == bx + BLOCK_SIZE;
        for (int y = y0; y < y1; ++y, li += TILE_SIZE)
          allPassed &= depthRow(li, valid, float(zX + t.depth[2] * double(y - t.originY)), whole) == 0xFFu;
      } else if (fits) {
        vi8 ev[3];
        for (int k = 0; k < 3; ++k) ev[k] = splati(int32_t(e[k] + sampleOffset[k])) + laneA[k];
        for (int y = y0; y < y1; ++y, li += TILE_SIZE) {
          const vi8 cov = ((ev[0] | ev[1] | ev[2]) >= 0) & valid;
          for (int k = 0; k < 3; ++k) ev[k] += rowB[k];
          allPassed &= depthRow(li, cov, float(zX + t.depth[2] * double(y - t.originY))) == 0xFFu;
        }
      } else {
        for (int y = y0; y < y1; ++y, li += TILE_SIZE) {
          vi8 cov = splati(0);
          for (int j = 0; j < simd::LANES; ++j) {
            bool in = true;
            for (int k = 0; k < 3; ++k) in &= e[k] + int64_t(j) * t.edgeA[k] + int64_t(sampleOffset[k]) >= 0;
            cov[j] = in ? -1 : 0;
          }
          cov &= valid;
          for (int k = 0; k < 3; ++k) e[k] += t.edgeB[k];
          if (!simd::bits(cov)) {
            allPassed = false;
            continue;
          }
          allPassed &= depthRow(li, cov, float(zX + t.depth[2] * double(y - t.originY))) == 0xFFu;
        }
      }
      // Every sample of the block now holds a depth >= this triangle's nearest-far bound.
      if (allPassed && zNear > buf.blockMin[block]) buf.blockMin[block] = zNear;
    }
  }
  tile.fragments += fragments;
  return uint32_t(fragments);
}

}  // namespace

void rasterizeInTile(const TriangleRecord& t, const DrawState& d, TileContext& tile) noexcept {
  const PixelRect r = intersect(tile.rect, t.bounds);
  if (r.empty()) return;
  TileBuffers& buf = *tile.buffers;
  const bool lit = tile.view->mode == ShadingMode::Lit;
  if (tile.view->samples == 1 && lit && d.alphaMode == AlphaMode::Opaque) {
    const uint32_t index = uint32_t(buf.visTriangles.size());
    buf.visTriangles.push_back(TileBuffers::Deferred{&t, &d, 0});
    buf.visTriangles.back().passed = rasterizeDeferred(t, tile, r, index);
    return;
  }
  // Blending reads the colour below: the deferred surfaces must be shaded first.
  if (d.alphaMode == AlphaMode::Blend && lit) resolveVisibility(tile);
  switch (tile.view->samples) {
    case 1: rasterizeSamples<1>(t, d, tile, r); break;
    case 4: rasterizeSamples<4>(t, d, tile, r); break;
    default: rasterizeSamples<16>(t, d, tile, r); break;
  }
}

namespace {

// Shades n (1..8) visible pixels of one deferred triangle, tile-local indices at `index` (LANES
// readable, rising), and writes their colour and id (and surface). Depth is already final.
void shadeVisible(const TriangleInTile& c, const uint32_t* index, int n, TileContext& tile) noexcept {
  TileBuffers& buf = *tile.buffers;
  const vi8 li = (vi8)simd::loadu(index);
  const vf8 fx = __builtin_convertvector(li & (TILE_SIZE - 1), vf8);
  const vf8 fy = __builtin_convertvector(li >> std::countr_zero(unsigned(TILE_SIZE)), vf8);
  const uint32_t active = (1u << n) - 1u;
  Shaded sh;
  shadeLanes(c, fx, fy, active, sh);
  const vu8 packed = packShaded(c, sh.rgba);
  const uint32_t id = c.t->primitiveId;
  if (tile.view->writeIds) {
    if (n == simd::LANES && index[simd::LANES - 1] - index[0] == simd::LANES - 1) {
      // Eight consecutive pixels: contiguous stores.
      simd::storeu(buf.colour.data() + index[0], packed);
      simd::storeu(buf.id.data() + index[0], vu8{0, 0, 0, 0, 0, 0, 0, 0} + id);
    } else {
      for (int j = 0; j < n; ++j) {
        buf.colour[index[j]] = packed[j];
        buf.id[index[j]] = id;
      }
    }
  } else if (n == simd::LANES && index[simd::LANES - 1] - index[0] == simd::LANES - 1) {
    simd::storeu(buf.colour.data() + index[0], packed);
  } else {
    for (int j = 0; j < n; ++j) buf.colour[index[j]] = packed[j];
  }
  if (tile.surface)
    for (int j = 0; j < n; ++j) writeSurface(tile, sh, j, index[j]);
}

// Eight rows of eight floats (rows[j][0..7]) as eight columns: out[i] lane j = rows[j][i].
inline void transpose8(const float* const rows[simd::LANES], vf8 out[simd::LANES]) noexcept {
#if defined(__AVX2__)
  __m256 r[8];
  for (int j = 0; j < 8; ++j) r[j] = _mm256_load_ps(rows[j]);
  __m256 t[8], u[8];
  for (int j = 0; j < 8; j += 2) {
    t[j] = _mm256_unpacklo_ps(r[j], r[j + 1]);
    t[j + 1] = _mm256_unpackhi_ps(r[j], r[j + 1]);
  }
  for (int j = 0; j < 8; j += 4) {
    u[j] = _mm256_shuffle_ps(t[j], t[j + 2], 0x44);
    u[j + 1] = _mm256_shuffle_ps(t[j], t[j + 2], 0xEE);
    u[j + 2] = _mm256_shuffle_ps(t[j + 1], t[j + 3], 0x44);
    u[j + 3] = _mm256_shuffle_ps(t[j + 1], t[j + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    out[i] = (vf8)_mm256_permute2f128_ps(u[i], u[i + 4], 0x20);
    out[i + 4] = (vf8)_mm256_permute2f128_ps(u[i], u[i + 4], 0x31);
  }
#else
  for (int i = 0; i < simd::LANES; ++i)
    for (int j = 0; j < simd::LANES; ++j) out[i][j] = rows[j][i];
#endif
}

// A deferred triangle with fewer visible pixels in a tile than this is shaded in mixed batches
// (shadeRecord + a transpose per lane: about 100 instructions a pixel, against about 560 for a
// group of eight from its own splats, plus about 150 to make them); so is the tail of a longer
// list when it has at most MIXED_TAIL_PIXELS pixels. (Measured with callgrind on tori-100k.)
constexpr uint32_t MIXED_LIST_PIXELS = 6;
// resolveVisibility's scan appends pixel by pixel in tiles whose triangles passed the depth test
// at fewer pixels than this on average. (Pinned one-thread A/B at 4, 8, 16, 32, 64 and always:
// 32 is fastest on tori-100k, tori-1m, 2CylinderEngine and the CAVE frame; tori-10k, whose
// triangles pass about 100 pixels a tile, is 5 % slower pixel by pixel.)
constexpr uint32_t SMALL_PASSED_PER_TRIANGLE = 32;
constexpr uint32_t MIXED_TAIL_PIXELS = 4;

// Up to eight visible pixels of several small triangles of one draw, shaded together, and the
// first pixels of the next batch (slots LANES.., from a triangle that filled this one). Slots
// past `count` hold valid indices (earlier entries, or pixel 0): their lanes are shaded, never
// stored.
struct MixedBatch {
  uint32_t index[2 * simd::LANES] = {};     // tile-local pixel
  uint32_t triangle[2 * simd::LANES] = {};  // index into visTriangles (and shadeRecords)
  int count = 0;

  // Appends m (1..LANES) pixels of triangle k from `from` (LANES readable) with whole-vector
  // copies: no per-pixel loop, whose exit after one to five pixels is unpredictable. Returns
  // whether the batch is full (then shadeMixed, then next()).
  bool append(const uint32_t* from, uint32_t m, uint32_t k) noexcept {
    const vi8 keep = simd::laneIndexi() < splati(int(m));
    simd::storeu(index + count, simd::selectu(keep, simd::loadu(from), vu8{0, 0, 0, 0, 0, 0, 0, 0}));
    simd::storeu(triangle + count, vu8{0, 0, 0, 0, 0, 0, 0, 0} + k);
    count += int(m);
    return count >= simd::LANES;
  }
  // After a full batch was shaded: its overflow becomes the next batch.
  void next(int overflow) noexcept {
    simd::storeu(index, simd::loadu(index + simd::LANES));
    simd::storeu(triangle, simd::loadu(triangle + simd::LANES));
    count = overflow;
  }
};

// Shades a mixed batch: c holds the draw's flags; each lane's shading fields are its triangle's
// record (blocks: shadeBlocks(c)). Per lane the same arithmetic as shadeVisible's splats, so a
// pixel's colour does not depend on which path shaded it.
void shadeMixed(TriangleInTile& c, uint32_t blocks, MixedBatch& batch, TileContext& tile) noexcept {
  TileBuffers& buf = *tile.buffers;
  const int n = batch.count < simd::LANES ? batch.count : simd::LANES;
  uint32_t index[simd::LANES], triangle[simd::LANES];
  std::memcpy(index, batch.index, sizeof index);
  std::memcpy(triangle, batch.triangle, sizeof triangle);
  batch.next(batch.count - n);
  const TileBuffers::ShadeRecord* records = buf.shadeRecords.data();
  for (uint32_t m = blocks; m; m &= m - 1) {
    const int b = std::countr_zero(m);
    const float* at[simd::LANES];
    for (int j = 0; j < simd::LANES; ++j) at[j] = records[triangle[j]].f + simd::LANES * b;
    transpose8(at, c.f + simd::LANES * b);
  }
  const vi8 li = (vi8)simd::loadu(index);
  const vf8 fx = __builtin_convertvector(li & (TILE_SIZE - 1), vf8);
  const vf8 fy = __builtin_convertvector(li >> std::countr_zero(unsigned(TILE_SIZE)), vf8);
  Shaded sh;
  shadeLanes(c, fx, fy, (1u << n) - 1u, sh);
  const vu8 packed = packShaded(c, sh.rgba);
  const vu8 ids = (vu8)c.f[F_ID];
  for (int j = 0; j < n; ++j) {
    const uint32_t i = index[j];
    buf.colour[i] = packed[j];
    if (tile.view->writeIds) buf.id[i] = ids[j];
    if (tile.surface) writeSurface(tile, sh, j, i);
  }
}

}  // namespace

void resolveVisibility(TileContext& tile) noexcept {
  TileBuffers& buf = *tile.buffers;
  const size_t n = buf.visTriangles.size();
  if (n == 0) return;
  // The tile's visible pixels sorted by triangle into lists, then each triangle's pixels shaded
  // eight at a time: every visible pixel exactly once, whatever the overdraw. A triangle's list
  // has room for every pixel it passed the depth test at (its visible ones are among them) and
  // LANES slots of slack, so the lists need no counting pass and a compressStore's unspecified
  // slots never reach the next list. The scan reads eight pixels at a time (columns past the
  // tile's width are never written: NO_VISIBLE) and handles the lanes of one triangle together:
  // the cost is per triangle present in a run of eight, not per pixel.
  buf.visStart.resize(n + 1);
  buf.visStart[0] = 0;
  for (size_t k = 0; k < n; ++k) buf.visStart[k + 1] = buf.visStart[k] + buf.visTriangles[k].passed + simd::LANES;
  const int w = tile.rect.x1 - tile.rect.x0, h = tile.rect.y1 - tile.rect.y0;
  const vu8 none = vu8{0, 0, 0, 0, 0, 0, 0, 0} + NO_VISIBLE;
  // fill[n]: a sink for lanes without a triangle (the per-pixel scan below), one slot past the
  // last list.
  buf.visFill.assign(buf.visStart.begin(), buf.visStart.end());
  // Grown, never shrunk: resizing up again would zero-fill the lists' storage every tile.
  if (buf.visPixels.size() < buf.visStart[n] + 1) buf.visPixels.resize(buf.visStart[n] + 1);
  uint32_t* pixels = buf.visPixels.data();
  uint32_t* fill = buf.visFill.data();
  const vu8 lane = (vu8)simd::laneIndexi();
  // Small triangles (runs of eight hold several: four to eight on a million-triangle mesh): a
  // run's pixels are appended one by one, each to its own triangle's list, without a branch on
  // how many triangles there are; runs of larger triangles, which hold one or two, move a
  // triangle's lanes together (one by one, consecutive appends to one list would wait on each
  // other's count). Chosen per tile by the pixels that passed the depth test per triangle, a
  // bound on the visible ones.
  // Calls run(li, v, used) for each run of eight pixels holding a triangle (tile-local index li,
  // their entries v, the lanes that do), leaving the visibility buffer empty behind it.
  auto forEachRun = [&](auto&& run) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; x += simd::LANES) {
        const uint32_t li = uint32_t(y * TILE_SIZE + x);
        uint32_t* at = buf.vis.data() + li;
        const vu8 v = simd::loadu(at);
        const uint32_t used = simd::bits((vi8)(v != none));
        if (!used) continue;
        simd::storeu(at, none);
        run(li, v, used);
      }
  };
  const uint32_t passedTotal = buf.visStart[n] - uint32_t(n) * simd::LANES;
  if (passedTotal < SMALL_PASSED_PER_TRIANGLE * n) {
    const vu8 sink = vu8{0, 0, 0, 0, 0, 0, 0, 0} + uint32_t(n);
    forEachRun([&](uint32_t li, vu8 v, uint32_t) {
      const vi8 live = (vi8)(v != none);
      uint32_t k[simd::LANES], step[simd::LANES];
      simd::storeu(k, simd::selectu(live, v, sink));
      simd::storeu(step, (vu8)live & 1u);
      for (int j = 0; j < simd::LANES; ++j) {
        pixels[fill[k[j]]] = li + uint32_t(j);
        fill[k[j]] += step[j];
      }
    });
  } else {
    forEachRun([&](uint32_t li, vu8 v, uint32_t used) {
      const vu8 index = lane + li;
      // The first two triangles of the run without a branch on how many there are (one or two,
      // unpredictably, at the edges of larger triangles): with one, the second store has an empty
      // mask and lands in the first's slack. Three or more (rare) loop. (Written out: the same
      // steps as one lambda ran about 1 % slower on tori-10k, pinned one-thread A/B.)
      const int j0 = std::countr_zero(used);
      const uint32_t k0 = v[j0];
      const uint32_t mine0 = simd::bits((vi8)(v == (vu8{0, 0, 0, 0, 0, 0, 0, 0} + k0)));
      fill[k0] += uint32_t(simd::compressStore(pixels + fill[k0], index, mine0));
      used &= ~mine0;
      // The highest lane left, or lane j0 (triangle k0) when none is: the lanes left are all
      // above j0. (A conditional on `used` here compiles to a branch, mispredicted at half the
      // runs of tori-10k.)
      const uint32_t k1 = v[31 - std::countl_zero(used | 1u << j0)];
      const uint32_t mine1 = simd::bits((vi8)(v == (vu8{0, 0, 0, 0, 0, 0, 0, 0} + k1))) & used;
      fill[k1] += uint32_t(simd::compressStore(pixels + fill[k1], index, mine1));
      used &= ~mine1;
      while (used) {
        const uint32_t k = v[std::countr_zero(used)];
        const uint32_t mine = simd::bits((vi8)(v == (vu8{0, 0, 0, 0, 0, 0, 0, 0} + k)));
        fill[k] += uint32_t(simd::compressStore(pixels + fill[k], index, mine));
        used &= ~mine;
      }
    });
  }
  // A triangle with at least MIXED_LIST_PIXELS visible pixels is shaded from its own splat
  // constants; the pixels of smaller ones (most of a detailed model's triangles cover one to
  // three) are batched eight at a time across the triangles of a draw, each lane with its
  // triangle's shading record: lanes are not left idle.
  if (buf.shadeRecords.size() < n) buf.shadeRecords.resize(n);
  LightVectors8 lights;
  const DrawState* drawOf = nullptr;  // the draw `lights` and `mixed` were made for
  TriangleInTile mixed;
  uint32_t blocks = 0;
  MixedBatch batch;
  for (size_t k = 0; k < n; ++k) {
    const uint32_t first = buf.visStart[k], last = buf.visFill[k];
    if (first == last) continue;
    const TriangleRecord& t = *buf.visTriangles[k].triangle;
    const DrawState& d = *buf.visTriangles[k].draw;
    if (&d != drawOf) {
      if (batch.count) shadeMixed(mixed, blocks, batch, tile);
      splatLights(d.shade, lights);
      drawOf = &d;
      prepareDrawInTile(d, *tile.view, mixed, &lights);
      mixed.t = nullptr;
      blocks = shadeBlocks(mixed);
    }
    // Whole groups of eight from the triangle's splats; a short list, or a list's last few
    // pixels, join the mixed batch (cheaper per pixel than a group of eight with idle lanes).
    uint32_t mixedFrom = first;
    float* record = buf.shadeRecords[k].f;
    if (last - first >= MIXED_LIST_PIXELS) {
      TriangleInTile c;
      prepareTriangleInTile<1>(t, d, tile, c, &lights, false, record);
      const uint32_t tail = (last - first) % uint32_t(simd::LANES);
      const uint32_t splatEnd = tail <= MIXED_TAIL_PIXELS ? last - tail : last;
      for (uint32_t i = first; i < splatEnd; i += simd::LANES)
        shadeVisible(c, pixels + i, splatEnd - i < uint32_t(simd::LANES) ? int(splatEnd - i) : simd::LANES, tile);
      if (splatEnd == last) continue;
      mixedFrom = splatEnd;
    } else {
      shadeRecord(t, tile, mixed, record);
    }
    if (batch.append(pixels + mixedFrom, last - mixedFrom, uint32_t(k))) shadeMixed(mixed, blocks, batch, tile);
  }
  if (batch.count) shadeMixed(mixed, blocks, batch, tile);
  buf.visTriangles.clear();
}

}  // namespace cavern::raster
