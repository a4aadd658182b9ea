// Orchestration of the rasterizer's stages over a batch of views: prepare (validate, cull,
// order), transform, set-up + binning, tiles (rasterize, shade, resolve), on a worker pool.
// Set-up of a survivor inline in the triangle loop (SetupKernel.h).
#include "cavern/raster/Rasterizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "Clip.h"
#include "Cull.h"
#include "PipelineTypes.h"
#include "Rasterize.h"
#include "Resolve.h"
#include "Setup.h"
#include "SetupKernel.h"
#include "Shade.h"
#include "Srgb.h"
#include "Transform.h"
#include "cavern/raster/SamplePattern.h"
#include "cavern/raster/VertexTransform.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace cavern::raster {

namespace {

using Clock = std::chrono::steady_clock;

uint64_t nsSince(Clock::time_point t0) noexcept {
  return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count());
}

bool finiteMatrix(const Mat3f& m) noexcept {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Everything that can be checked without touching the arrays.
bool drawHeaderValid(const DrawItem& d) noexcept {
  if (d.triangleCount == 0) return true;
  return d.positions != nullptr && d.indices != nullptr && d.vertexCount > 0 &&
         isFinite(d.eyeFromModel) && (!d.clipFromModel || isFinite(*d.clipFromModel)) &&
         (d.normals == nullptr || finiteMatrix(d.eyeNormalFromModel));
}

void addStats(Stats& to, const Stats& s) noexcept {
  to.drawsIn += s.drawsIn;
  to.drawsCulled += s.drawsCulled;
  to.drawsInvalid += s.drawsInvalid;
  to.trianglesIn += s.trianglesIn;
  to.trianglesBackfacing += s.trianglesBackfacing;
  to.trianglesOutside += s.trianglesOutside;
  to.trianglesClipped += s.trianglesClipped;
  to.trianglesDegenerate += s.trianglesDegenerate;
  to.trianglesRasterized += s.trianglesRasterized;
  to.fragmentsShaded += s.fragmentsShaded;
  to.tilesCovered += s.tilesCovered;
  to.tilesEmpty += s.tilesEmpty;
  to.blocksOccluded += s.blocksOccluded;
  to.nsFrontEnd += s.nsFrontEnd;
  to.nsRaster += s.nsRaster;
  to.nsResolve += s.nsResolve;
}

ClipVertex toClipVertex(const Vec4f& clip, const TransformedVertex& v) noexcept {
  ClipVertex c;
  c.x = clip.x;
  c.y = clip.y;
  c.z = clip.z;
  c.w = clip.w;
  for (int m = 0; m < VARYING_COUNT; ++m) c.varyings[m] = v.varyings[m];
  return c;
}

// An array of a trivially copyable type whose elements are not value-initialized: storage
// the stages write in full before reading (growing a vector would first zero megabytes, in
// the first frames). The types are aggregates, so malloc'd storage holds their objects once
// written (implicit object creation).
template <class T>
class RawArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
  T* data() const noexcept { return mData.get(); }
  size_t size() const noexcept { return mSize; }
  T& operator[](size_t i) const noexcept { return mData.get()[i]; }
  // At least n elements; the first size() keep their values, the rest are unspecified.
  void grow(size_t n) {
    if (n <= mSize) return;
    void* p;
    if constexpr (alignof(T) <= alignof(std::max_align_t)) {
      p = std::realloc(mData.get(), n * sizeof(T));
      if (!p) throw std::bad_alloc();
      mData.release();
    } else {
      static_assert(sizeof(T) % alignof(T) == 0);
      p = std::aligned_alloc(alignof(T), n * sizeof(T));
      if (!p) throw std::bad_alloc();
      if (mSize) std::memcpy(p, mData.get(), mSize * sizeof(T));
    }
    mData.reset(static_cast<T*>(p));
    mSize = n;
  }

private:
  struct Free {
    void operator()(T* p) const noexcept { std::free(p); }
  };
  std::unique_ptr<T, Free> mData;
  size_t mSize = 0;
};

// The record storage of one thread for one render: the records of every chunk it sets up,
// contiguous per chunk and packed chunk after chunk, in blocks of 2 MB pages kept between
// renders (each chunk had its own array of CHUNK_TRIANGLES slots, in 4 KB pages, before). A
// view's records are 160 MB on tori-1m, read back by the tiles in sparse order. Packed in 4 KB
// pages, tori-1m was ~1 ms slower than with the per-chunk arrays; 2 MB pages made it faster
// (one thread, pinned, alternated: tori-1m 55.3 -> 53.9 ms median, engine 9.48 -> 9.33,
// cave-engine 22.8 -> 22.4). The chunks share the blocks: a block per chunk would back 2 MB for
// a chunk's ~0.7 MB of records (tori-1m's resident memory 230 -> 580 MB when tried).
class RecordArena {
public:
  // Every record of the last render may be overwritten.
  void reset() noexcept {
    mBlock = 0;
    mUsed = 0;
  }
  // A chunk's records start at the current position, with room for at least `slots`.
  TriangleRecord* begin(size_t slots, size_t& capacity) {
    if (mBlock == mBlocks.size() || mBlocks[mBlock].slots - mUsed < slots) nextBlock(slots);
    capacity = mBlocks[mBlock].slots - mUsed;
    return mBlocks[mBlock].data.get() + mUsed;
  }
  // The `count` records at `records` (the chunk begun last) need room for `slots`: moved to the
  // start of another block. Blocks are large, so this is rare (once per block, at most).
  TriangleRecord* grow(TriangleRecord* records, size_t count, size_t slots, size_t& capacity) {
    nextBlock(slots);
    TriangleRecord* to = mBlocks[mBlock].data.get();
    if (count) std::memcpy(static_cast<void*>(to), records, count * sizeof(TriangleRecord));
    capacity = mBlocks[mBlock].slots;
    return to;
  }
  // The chunk begun last keeps its first `count` records.
  void commit(size_t count) noexcept { mUsed += count; }

private:
  static constexpr size_t PAGE_BYTES = size_t(2) << 20;
  static constexpr size_t BLOCK_SLOTS = 16 * PAGE_BYTES / sizeof(TriangleRecord);

  struct Free {
    void operator()(TriangleRecord* p) const noexcept { std::free(p); }
  };
  struct Block {
    std::unique_ptr<TriangleRecord, Free> data;
    size_t slots = 0;
  };

  // The next block, made (or replaced by a larger one) when it has fewer than `slots`.
  void nextBlock(size_t slots) {
    const size_t next = mBlock == mBlocks.size() ? mBlock : mBlock + 1;
    if (next == mBlocks.size() || mBlocks[next].slots < slots) {
      static_assert(PAGE_BYTES % alignof(TriangleRecord) == 0);
      const size_t bytes = (std::max(slots, BLOCK_SLOTS) * sizeof(TriangleRecord) + PAGE_BYTES - 1) / PAGE_BYTES * PAGE_BYTES;
      void* p = std::aligned_alloc(PAGE_BYTES, bytes);
      if (!p) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
      madvise(p, bytes, MADV_HUGEPAGE);  // advice only: 4 KB pages if refused
#endif
      Block b;
      b.data.reset(static_cast<TriangleRecord*>(p));
      b.slots = bytes / sizeof(TriangleRecord);
      if (next == mBlocks.size())
        mBlocks.push_back(std::move(b));
      else
        mBlocks[next] = std::move(b);
    }
    mBlock = next;
    mUsed = 0;
  }

  std::vector<Block> mBlocks;
  size_t mBlock = 0, mUsed = 0;  // the current block and its slots taken
};

// Phases of one view's work; each phase is a list of independent jobs.
enum Phase : uint32_t { PREPARE = 0, TRANSFORM, SETUP, TILES, DONE };

struct TransformJob {
  uint32_t draw;                    // index into ViewWork::order
  uint32_t firstVertex, vertexCount;
  size_t firstIndex, indexCount;
};

// Triangles [first, first + count) of ordered draw `draw`.
struct Segment {
  uint32_t draw, first, count;
};

// One set-up + binning job: its triangles' records, binned by tile (counting sort).
struct Chunk {
  std::vector<Segment> segments;
  // Slots in the arena of the thread that set the chunk up; [0, recordCount) hold this render's
  // records (written whole by set-up). (size_t counts: the uint32_t stores of set-up and binning
  // cannot alias them, so they stay in registers.)
  TriangleRecord* records = nullptr;
  size_t recordSlots = 0, recordCount = 0;
  RecordArena* arena = nullptr;
  // (tile, record) before sorting: [0, pairCount) of arrays kept at their size between renders
  // (written by index, no push_back: capacity is checked once per record for all its tiles).
  RawArray<uint32_t> pairTile, pairRecord;
  size_t pairCount = 0;
  std::vector<uint32_t> tileStart;             // tileCount + 1 offsets into tileRecords
  std::vector<uint32_t> tileRecords;
  Stats stats;
};

}  // namespace

// All the state of one view of a batch; kept between renders so buffers keep their capacity.
struct ViewWork {
  ViewJob job;
  ViewConstants constants;
  uint32_t clearColour = 0;
  bool clearOnly = false;
  std::vector<uint32_t> order;        // indices into job.draws: drawn, opaque first, blended back to front
  std::vector<DrawState> states;      // per ordered draw
  std::vector<size_t> vertexOffset;   // per ordered draw, into vertices
  std::vector<uint8_t> invalid;       // per ordered draw, set by transform jobs
  RawArray<TransformedVertex> vertices;  // written whole by the transform jobs
  std::vector<TransformJob> transformJobs;
  std::vector<Chunk> chunks;
  uint32_t chunkCount = 0;
  int tilesX = 0, tilesY = 0;
  Stats prepared;  // counts of the prepare phase

  std::atomic<uint64_t> state{0};  // phase << 32 | next job
  std::atomic<uint32_t> remaining{0};
  uint32_t jobCount[DONE] = {};
  std::atomic<uint64_t> fragments{0}, blocksOccluded{0}, tilesCovered{0}, tilesEmpty{0};
  std::atomic<uint64_t> nsFrontEnd{0}, nsRaster{0}, nsResolve{0};

  void prepare();
  void transform(uint32_t job) noexcept;
  void setup(uint32_t chunk, RecordArena& arena) noexcept;
  void tile(uint32_t tile) noexcept;
  void finish() noexcept;
};

namespace {

ViewConstants makeViewConstants(const View& view) noexcept {
  ViewConstants c;
  c.clipFromEye = view.clipFromEye;
  c.width = view.width;
  c.height = view.height;
  // |px - W/2| = |x/w| W/2 <= GUARD_BAND_PX.
  c.guardX = 2.0 * GUARD_BAND_PX / view.width;
  c.guardY = 2.0 * GUARD_BAND_PX / view.height;
  c.eyePlanes = frustumPlanesInEye(Mat4d(view.clipFromEye));
  c.mode = view.mode;
  c.writeSurface = view.writeSurface && view.mode == ShadingMode::Lit;
  c.writeIds = view.writeIds;
  const std::span<const Vec2f> pattern = samplePattern(view.samples);
  c.samples = pattern.empty() ? 1 : int(pattern.size());
  c.sampleReach = 0;
  for (size_t s = 0; s < pattern.size(); ++s) {
    c.sampleX[s] = pattern[s].x;
    c.sampleY[s] = pattern[s].y;
    c.sampleSubX[s] = int32_t(std::lround(pattern[s].x * SUBPIXEL_ONE));
    c.sampleSubY[s] = int32_t(std::lround(pattern[s].y * SUBPIXEL_ONE));
    c.sampleReach = std::max({c.sampleReach, std::abs(c.sampleSubX[s]), std::abs(c.sampleSubY[s])});
  }
  return c;
}

bool viewportValid(const View& v) noexcept {
  return v.width >= 1 && v.width <= MAX_VIEWPORT_PX && v.height >= 1 && v.height <= MAX_VIEWPORT_PX;
}

}  // namespace

void ViewWork::prepare() {
  const View& view = *job.view;
  Target& target = *job.target;
  prepared = Stats{};
  prepared.drawsIn = job.draws.size();
  order.clear();
  transformJobs.clear();
  chunkCount = 0;
  clearOnly = false;
  if (!viewportValid(view)) {
    target.resize(0, 0);
    target.count.clear();
    target.surface.clear();
    prepared.drawsInvalid = job.draws.size();
    clearOnly = true;
    tilesX = tilesY = 0;
    return;
  }
  constants = makeViewConstants(view);
  clearColour = packSrgba8(view.clearColour);
  const size_t n = size_t(view.width) * size_t(view.height);
  // Only the buffers the view asks for (growing a cleared one would zero it every frame).
  target.width = view.width;
  target.height = view.height;
  target.colour.resize(n);
  if (view.writeDepth) target.depth.resize(n); else target.depth.clear();
  if (view.writeIds) target.id.resize(n); else target.id.clear();
  if (view.mode == ShadingMode::CoverageCount)
    target.count.resize(n * size_t(constants.samples));
  else
    target.count.clear();
  if (constants.writeSurface)
    target.surface.assign(n, SurfaceSample{});
  else
    target.surface.clear();
  tilesX = (view.width + TILE_SIZE - 1) / TILE_SIZE;
  tilesY = (view.height + TILE_SIZE - 1) / TILE_SIZE;
  if (!isFinite(view.clipFromEye) || samplePattern(view.samples).empty()) {
    prepared.drawsInvalid = job.draws.size();
    clearOnly = true;
    return;
  }

  // Draws to render: valid headers, not culled; blended ones after the rest, back to front.
  std::vector<std::pair<double, uint32_t>> blended;
  for (uint32_t i = 0; i < job.draws.size(); ++i) {
    const DrawItem& d = job.draws[i];
    if (d.triangleCount == 0) continue;
    if (!drawHeaderValid(d)) {
      ++prepared.drawsInvalid;
      continue;
    }
    if (sphereOutsideFrustum(d, constants.eyePlanes)) {
      ++prepared.drawsCulled;
      continue;
    }
    if (d.material.alphaMode == AlphaMode::Blend && view.mode == ShadingMode::Lit) {
      const Vec3d centre = transformPoint(Mat4d(d.eyeFromModel), Vec3d(d.boundsCentre));
      blended.emplace_back(-glm::length(centre), i);  // farthest first
    } else {
      order.push_back(i);
    }
  }
  std::stable_sort(blended.begin(), blended.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& b : blended) order.push_back(b.second);

  states.resize(order.size());
  vertexOffset.resize(order.size());
  invalid.assign(order.size(), 0);
  size_t vertexTotal = 0;
  for (uint32_t k = 0; k < order.size(); ++k) {
    const DrawItem& d = job.draws[order[k]];
    DrawState& s = states[k];
    s.shade = makeShadeContext(view.lights, d.material, d.uvs != nullptr);
    s.shading = view.shadingOverride ? *view.shadingOverride : d.material.shading;
    s.alphaMode = view.mode == ShadingMode::Lit ? d.material.alphaMode : AlphaMode::Opaque;
    s.alphaCutoff = d.material.alphaCutoff;
    s.filter = view.filterOverride ? *view.filterOverride
                                   : (s.shade.texture ? s.shade.texture->filter : TextureFilter::Trilinear);
    s.flatNormals = d.normals == nullptr;
    s.mirrored = d.mirrored;
    vertexOffset[k] = vertexTotal;
    vertexTotal += d.vertexCount;
    // Transform jobs: vertices and the index check split alike.
    const uint32_t pieces = std::max<uint32_t>(1, (d.vertexCount + TRANSFORM_JOB_VERTICES - 1) / TRANSFORM_JOB_VERTICES);
    const size_t indexCount = 3 * size_t(d.triangleCount);
    for (uint32_t p = 0; p < pieces; ++p) {
      TransformJob j;
      j.draw = k;
      j.firstVertex = uint32_t(uint64_t(d.vertexCount) * p / pieces);
      j.vertexCount = uint32_t(uint64_t(d.vertexCount) * (p + 1) / pieces) - j.firstVertex;
      j.firstIndex = indexCount * p / pieces;
      j.indexCount = indexCount * (p + 1) / pieces - j.firstIndex;
      transformJobs.push_back(j);
    }
  }
  vertices.grow(vertexTotal);

  // Set-up chunks of about CHUNK_TRIANGLES triangles, in draw order.
  auto newChunk = [&]() -> Chunk& {
    if (chunks.size() <= chunkCount) chunks.emplace_back();
    Chunk& c = chunks[chunkCount++];
    c.segments.clear();
    return c;
  };
  uint32_t inChunk = CHUNK_TRIANGLES;
  for (uint32_t k = 0; k < order.size(); ++k) {
    const uint32_t triangles = job.draws[order[k]].triangleCount;
    for (uint32_t first = 0; first < triangles;) {
      if (inChunk >= CHUNK_TRIANGLES) {
        newChunk();
        inChunk = 0;
      }
      const uint32_t take = std::min(triangles - first, CHUNK_TRIANGLES - inChunk);
      chunks[chunkCount - 1].segments.push_back(Segment{k, first, take});
      first += take;
      inChunk += take;
    }
  }
}

void ViewWork::transform(uint32_t index) noexcept {
  const TransformJob& j = transformJobs[index];
  const DrawItem& d = job.draws[order[j.draw]];
  bool ok = true;
  uint32_t largest = 0;
  for (size_t i = j.firstIndex; i < j.firstIndex + j.indexCount; ++i) largest = std::max(largest, d.indices[i]);
  ok &= j.indexCount == 0 || largest < d.vertexCount;
  ok &= transformVertices(d, constants, j.firstVertex, j.vertexCount, vertices.data() + vertexOffset[j.draw]);
  if (!ok) std::atomic_ref<uint8_t>(invalid[j.draw]).store(1, std::memory_order_relaxed);
}

namespace {

// Tiles [tx0, tx1] x [ty0, ty1] of a record's bounding box (inside the viewport, non-negative:
// unsigned division is a shift).
struct TileRange {
  int tx0, ty0, tx1, ty1;
  explicit TileRange(const TriangleRecord& t) noexcept
      : tx0(int(unsigned(t.bounds.x0) / TILE_SIZE)), ty0(int(unsigned(t.bounds.y0) / TILE_SIZE)),
        tx1(int(unsigned(t.bounds.x1 - 1) / TILE_SIZE)), ty1(int(unsigned(t.bounds.y1 - 1) / TILE_SIZE)) {}
  uint32_t count() const noexcept { return uint32_t(tx1 - tx0 + 1) * uint32_t(ty1 - ty0 + 1); }
};

// The tiles of a record's range that none of its edges excludes entirely (a range of one tile is
// emitted without the test: the record has samples in its bounding box).
template <class Emit>
[[gnu::noinline]] void binRecord(const TriangleRecord& t, const TileRange& r, const ViewConstants& view, int tilesX,
                                 Emit&& emit) {
  if (r.tx0 == r.tx1 && r.ty0 == r.ty1) {
    emit(uint32_t(r.ty0 * tilesX + r.tx0));
    return;
  }
#if defined(__AVX2__)
  // The three edges in the lanes of 64-bit vectors (lane 3, the next field's bytes, is ignored).
  // E_k at a tile's first pixel and its steps across the tile: the products of edgeA = edgeSubA
  // ONE (edgeB = edgeSubB ONE) and pixel offsets are those of the 32-bit sub-pixel steps and the
  // offsets times ONE (< 2^23), exact in vpmuldq; the sums are the scalar loop's integers.
  static_assert(offsetof(TriangleRecord, edgeSubB) + 16 <= sizeof(TriangleRecord));
  const __m256i edgeC = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t.edgeC));
  const __m128i subA32 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t.edgeSubA));
  const __m128i subB32 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t.edgeSubB));
  const __m256i subA = _mm256_cvtepi32_epi64(subA32), subB = _mm256_cvtepi32_epi64(subB32);
  const __m256i reach = _mm256_mul_epi32(_mm256_cvtepi32_epi64(_mm_add_epi32(_mm_abs_epi32(subA32), _mm_abs_epi32(subB32))),
                                         _mm256_set1_epi64x(view.sampleReach));
  const __m256i zero = _mm256_setzero_si256();
  const auto positive = [&](__m256i v) { return _mm256_and_si256(v, _mm256_cmpgt_epi64(v, zero)); };
  for (int ty = r.ty0; ty <= r.ty1; ++ty) {
    const int y0 = std::max(ty * TILE_SIZE, t.bounds.y0), y1 = std::min((ty + 1) * TILE_SIZE, t.bounds.y1) - 1;
    const __m256i row = _mm256_add_epi64(_mm256_add_epi64(edgeC, reach),
                                         _mm256_mul_epi32(subB, _mm256_set1_epi64x(int64_t(y0 - t.originY) * SUBPIXEL_ONE)));
    const __m256i down = positive(_mm256_mul_epi32(subB, _mm256_set1_epi64x(int64_t(y1 - y0) * SUBPIXEL_ONE)));
    for (int tx = r.tx0; tx <= r.tx1; ++tx) {
      const int x0 = std::max(tx * TILE_SIZE, t.bounds.x0), x1 = std::min((tx + 1) * TILE_SIZE, t.bounds.x1) - 1;
      const __m256i e = _mm256_add_epi64(row, _mm256_mul_epi32(subA, _mm256_set1_epi64x(int64_t(x0 - t.originX) * SUBPIXEL_ONE)));
      const __m256i across = positive(_mm256_mul_epi32(subA, _mm256_set1_epi64x(int64_t(x1 - x0) * SUBPIXEL_ONE)));
      const __m256i most = _mm256_add_epi64(_mm256_add_epi64(e, across), down);
      if ((_mm256_movemask_pd(_mm256_castsi256_pd(most)) & 7) == 0) emit(uint32_t(ty * tilesX + tx));
    }
  }
#else
  for (int ty = r.ty0; ty <= r.ty1; ++ty)
    for (int tx = r.tx0; tx <= r.tx1; ++tx) {
      const int x0 = std::max(tx * TILE_SIZE, t.bounds.x0), x1 = std::min((tx + 1) * TILE_SIZE, t.bounds.x1) - 1;
      const int y0 = std::max(ty * TILE_SIZE, t.bounds.y0), y1 = std::min((ty + 1) * TILE_SIZE, t.bounds.y1) - 1;
      bool outside = false;
      for (int k = 0; k < 3 && !outside; ++k) {
        const int64_t e = t.edgeC[k] + int64_t(x0 - t.originX) * t.edgeA[k] + int64_t(y0 - t.originY) * t.edgeB[k];
        const int64_t dx = t.edgeA[k] * int64_t(x1 - x0), dy = t.edgeB[k] * int64_t(y1 - y0);
        const int64_t reach = (std::abs(int64_t(t.edgeSubA[k])) + std::abs(int64_t(t.edgeSubB[k]))) * view.sampleReach;
        outside = e + (dx > 0 ? dx : 0) + (dy > 0 ? dy : 0) + reach < 0;
      }
      if (!outside) emit(uint32_t(ty * tilesX + tx));
    }
#endif
}

// A view's transformed vertices (tens of MB for a dense mesh, written by the transform phase)
// are mostly out of the caches when set-up reads them through the index list: the triangle
// loop asks for the vertices of the triangle this many ahead. (tori-1m, one thread: the
// front end 21.7 -> 20.5 ms per frame; 8 and 32 measured alike.)
constexpr uint32_t VERTEX_PREFETCH_TRIANGLES = 16;
// Record slots are fresh memory each frame (a view's records are 100+ MB on tori-1m): each kept
// record asks for ownership of the slot this many records ahead, so its stores do not wait for
// the lines (tori-1m front end a further 20.5 -> 19.3 ms; 2 ahead was slower, 8 and 16 alike).
constexpr size_t RECORD_PREFETCH_AHEAD = 4;
// The least room a chunk's records start with, and grow by when they move (96 KB).
constexpr size_t RECORD_SLOTS_GROWTH = 256;

// Sets up a draw's triangles into a chunk's records (several for a clipped polygon). The cheap
// rejections (outside, clipped, zero area, back face) run in one tight loop; survivors are set
// up in place in the chunk's record slots, which keep their storage between renders (a record
// is written whole by set-up, never cleared first).
class TriangleSetup {
public:
  TriangleSetup(const ViewConstants& view, int tilesX, const DrawItem& draw, const DrawState& state, uint32_t drawIndex,
                const TransformedVertex* vertices, Chunk& chunk) noexcept
      : mView(view), mTilesX(tilesX), mDraw(draw), mState(state), mDrawIndex(drawIndex), mVertices(vertices), mChunk(chunk),
        mStats(chunk.stats), mCoverage(view.mode == ShadingMode::CoverageCount),
        mSingleSided(!mCoverage && !draw.material.doubleSided), mFrontSign(frontScreenSign(draw.mirrored)),
        mPerTriangleLight(!mCoverage && state.shading != ShadingModel::Phong), mFlatNormals(state.flatNormals),
        mFirstPrimitiveId(draw.firstPrimitiveId) {
    takeCursor();
  }

  // Triangles [first, first + count) of the draw.
  void triangles(uint32_t first, uint32_t count) {
    Rejected rejected;
    uint32_t index = first;
    // (An AVX2 version rejecting eight triangles at a time, their vertices' outcodes and snapped
    // positions gathered, ran 20 % fewer instructions through set-up but took longer on this
    // machine, an AMD Zen 5: tori-1m's front end 24.6 ms against 21.9 ms per frame on one thread;
    // its gathers are slow. The scalar loop stays.)
    const uint32_t* idx = mDraw.indices + 3 * size_t(index);
    const uint32_t end = first + count;
    if (count > VERTEX_PREFETCH_TRIANGLES)
      for (; index < end - VERTEX_PREFETCH_TRIANGLES; ++index, idx += 3) {
        // Both lines a vertex may straddle (80 bytes); the draw's indices were checked.
        const uint32_t* ahead = idx + 3 * VERTEX_PREFETCH_TRIANGLES;
        for (int k = 0; k < 3; ++k) {
          const char* v = reinterpret_cast<const char*>(mVertices + ahead[k]);
          __builtin_prefetch(v);
          __builtin_prefetch(v + sizeof(TransformedVertex) - 1);
        }
        one(index, idx, rejected);
      }
    for (; index < end; ++index, idx += 3) one(index, idx, rejected);
    putCursor();
    mStats.trianglesOutside += rejected.outside;
    mStats.trianglesDegenerate += rejected.degenerate;
    mStats.trianglesBackfacing += rejected.backfacing;
  }

private:
  struct Rejected {
    uint64_t outside = 0, degenerate = 0, backfacing = 0;
  };

  // Triangle `index` (its indices at idx): the cheap rejections, then set-up of the survivor.
  [[gnu::always_inline]] void one(uint32_t index, const uint32_t* idx, Rejected& rejected) {
    const TransformedVertex& a = mVertices[idx[0]];
    const TransformedVertex& b = mVertices[idx[1]];
    const TransformedVertex& c = mVertices[idx[2]];
    if (a.outcode & b.outcode & c.outcode & OUT_REJECT_MASK) {
      ++rejected.outside;
      return;
    }
    const uint32_t clipPlanes = (a.outcode | b.outcode | c.outcode) & OUT_CLIP_MASK;
    if (clipPlanes) {
      clipped(index, idx, a, b, c, clipPlanes);
      return;
    }
    // Facing and zero area from the snapped positions first: back faces (half the triangles
    // of a closed mesh) are dropped before anything else is gathered.
    const int64_t area = (int64_t(b.sx) - a.sx) * (int64_t(c.sy) - a.sy) - (int64_t(c.sx) - a.sx) * (int64_t(b.sy) - a.sy);
    if (area == 0) {
      ++rejected.degenerate;
      return;
    }
    const int screenSign = area > 0 ? 1 : -1;
    if (mSingleSided && screenSign != mFrontSign) {
      ++rejected.backfacing;
      return;
    }
    unclipped(index, a, b, c, area, screenSign);
  }

  // Facing and area accepted; the record is kept when some sample is in its bounding box.
  [[gnu::always_inline]] void unclipped(uint32_t index, const TransformedVertex& a, const TransformedVertex& b, const TransformedVertex& c,
                 int64_t area, int screenSign) {
    TriangleRecord& t = slot();
    SetupResult r;
    if (mFlatNormals) [[unlikely]] {
      // The varyings as transformed, but for the face normal.
      const TransformedVertex* in[3] = {&a, &b, &c};
      float va[3][VARYING_COUNT];
      SetupVertex sv[3];
      for (int i = 0; i < 3; ++i) {
        for (int m = 0; m < VARYING_COUNT; ++m) va[i][m] = in[i]->varyings[m];
        sv[i] = SetupVertex{in[i]->sx, in[i]->sy, in[i]->px, in[i]->py, in[i]->invW, in[i]->depth, va[i]};
      }
      flatNormal(a, b, c, va);
      int found = 0;
      r = setupTriangle(sv[0], sv[1], sv[2], 0, mView, found, t);
    } else {
      int screenSignFound = 0;  // = screenSign
      r = setup_kernel::setupWithArea(a, b, c, area, 0, mView, screenSignFound, t);  // setupTransformedTriangle, inline
    }
    if (r != SetupResult::Ok) return;  // NoSamples
    finishRecord(t, mFirstPrimitiveId + index, screenSign != mFrontSign);
    ++mStats.trianglesRasterized;
  }

  // Part of the triangle is outside the near plane or the guard band: its facing comes from
  // the homogeneous orientation (projected areas mean nothing across w = 0), and every piece
  // of the clipped polygon must keep it (a piece flipped by snapping is a sliver: dropped).
  [[gnu::noinline]] void clipped(uint32_t index, const uint32_t* idx, const TransformedVertex& a,
                                 const TransformedVertex& b, const TransformedVertex& c, uint32_t clipPlanes) {
    ++mStats.trianglesClipped;
    // The clip-frame positions exactly as the transform stage computed them.
    if (!mClipFromModel) mClipFromModel = drawClipFromModel(mDraw, mView.clipFromEye);
    Vec4f clip[3];
    for (int i = 0; i < 3; ++i) {
      const float* p = mDraw.positions + 3 * size_t(idx[i]);
      clip[i] = clipFromModelPoint(*mClipFromModel, Vec3f(p[0], p[1], p[2]));
    }
    const double orientation = homogeneousOrientation(clip[0], clip[1], clip[2]);
    if (orientation == 0.0 || !std::isfinite(orientation)) {
      ++mStats.trianglesDegenerate;
      return;
    }
    const int screenSign = orientation > 0.0 ? -1 : 1;  // CCW in NDC is negative in pixels
    if (mSingleSided && screenSign != mFrontSign) {
      ++mStats.trianglesBackfacing;
      return;
    }
    ClipVertex poly[CLIP_CAPACITY];
    poly[0] = toClipVertex(clip[0], a);
    poly[1] = toClipVertex(clip[1], b);
    poly[2] = toClipVertex(clip[2], c);
    if (mState.flatNormals) {
      const Vec3f n = faceNormal(a, b, c);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) poly[i].varyings[VARYING_EYE_NORMAL + k] = n[k];
    }
    const int count = clipPolygon(poly, 3, clipPlanes, mView);
    if (count < 3) {
      ++mStats.trianglesOutside;
      return;
    }
    float va[CLIP_CAPACITY][VARYING_COUNT];
    SetupVertex sv[CLIP_CAPACITY];
    for (int i = 0; i < count; ++i)
      if (!setupVertexFromClip(poly[i], mView, va[i], sv[i])) {
        ++mStats.trianglesDegenerate;
        return;
      }
    const uint32_t primitiveId = mDraw.firstPrimitiveId + index;
    bool any = false, anyDegenerate = false;
    for (int i = 1; i + 1 < count; ++i) {
      TriangleRecord& t = slot();
      int found = 0;
      const SetupResult r = setupTriangle(sv[0], sv[i], sv[i + 1], screenSign, mView, found, t);
      if (r != SetupResult::Ok) {
        anyDegenerate |= r != SetupResult::NoSamples;
        continue;
      }
      finishRecord(t, primitiveId, screenSign != mFrontSign);
      any = true;
    }
    if (any)
      ++mStats.trianglesRasterized;
    else if (anyDegenerate)
      ++mStats.trianglesDegenerate;
  }

  // The chunk's record slots and (tile, record) pairs, written through raw pointers and counts
  // kept here (pointers and size_t: the uint32_t and int stores of set-up and binning cannot
  // alias them, so they stay in registers); put back into the chunk before anything that may
  // throw and at the end.
  void takeCursor() noexcept {
    Chunk& c = mChunk;
    mRecords = c.records;
    mRecordSlots = c.recordSlots;
    mRecordCount = c.recordCount;
    mPairTile = c.pairTile.data();
    mPairRecord = c.pairRecord.data();
    mPairSlots = c.pairTile.size();
    mPairCount = c.pairCount;
    mTileCounts = c.tileStart.data() + 1;
  }
  void putCursor() noexcept {
    mChunk.recordCount = mRecordCount;
    mChunk.pairCount = mPairCount;
  }

  // The next record slot (kept only by finishRecord).
  TriangleRecord& slot() {
    if (mRecordCount == mRecordSlots) [[unlikely]] addSlot();
    return mRecords[mRecordCount];
  }
  // More slots (the arena's block is full: the chunk's records move to another).
  [[gnu::noinline]] void addSlot() {
    putCursor();
    Chunk& c = mChunk;
    c.records = c.arena->grow(c.records, c.recordCount, c.recordCount + RECORD_SLOTS_GROWTH, c.recordSlots);
    takeCursor();
  }

  // Not noexcept: growing the pair arrays may throw (ViewWork::setup drops the chunk then).
  void finishRecord(TriangleRecord& t, uint32_t primitiveId, bool backFacing) {
    t.primitiveId = primitiveId;
    t.draw = mDrawIndex;
    t.backFacing = backFacing;
    if (mPerTriangleLight)
      lightTriangle(mState, t);
    else
      t.colour[0] = t.colour[1] = t.colour[2] = Vec4f(0.0f);  // unread; not left from an earlier record
    {
      // (An address, not a pointer: the slot may lie past the chunk's storage; prefetches do not fault.)
      const uintptr_t ahead = reinterpret_cast<uintptr_t>(&t) + RECORD_PREFETCH_AHEAD * sizeof(TriangleRecord);
      for (size_t line = 0; line < sizeof(TriangleRecord); line += 64) __builtin_prefetch(reinterpret_cast<const void*>(ahead + line), 1);
    }
    // Binned while the record is in the cache: (tile, record) pairs in record order, counted per
    // tile. Most records lie in one tile (its corners' pixel coordinates agree above the tile bits).
    const uint32_t x0 = uint32_t(t.bounds.x0), y0 = uint32_t(t.bounds.y0);
    const uint32_t x1 = uint32_t(t.bounds.x1 - 1), y1 = uint32_t(t.bounds.y1 - 1);
    if (((x0 ^ x1) | (y0 ^ y1)) < uint32_t(TILE_SIZE) && mPairCount < mPairSlots) [[likely]] {
      addPair(y0 / TILE_SIZE * uint32_t(mTilesX) + x0 / TILE_SIZE, uint32_t(mRecordCount++));
      return;
    }
    binTiles(t);
  }

  // One (tile, record) pair, counted for its tile (room is checked by the caller).
  void addPair(uint32_t tile, uint32_t record) noexcept {
    mPairTile[mPairCount] = tile;
    mPairRecord[mPairCount] = record;
    ++mPairCount;
    ++mTileCounts[tile];
  }

  // finishRecord's binning for a record over several tiles (or when the pair arrays are full).
  [[gnu::noinline]] void binTiles(const TriangleRecord& t) {
    const TileRange range(t);
    const uint32_t most = range.count();
    if (mPairCount + most > mPairSlots) growPairs(most);
    const uint32_t record = uint32_t(mRecordCount++);
    binRecord(t, range, mView, mTilesX, [&](uint32_t tile) { addPair(tile, record); });
  }

  // Room for `more` pairs past the count (doubling, so a chunk grows its arrays a few times at most).
  [[gnu::noinline]] void growPairs(uint32_t more) {
    putCursor();
    const size_t size = std::max<size_t>({2 * mChunk.pairTile.size(), mPairCount + more, 2 * size_t(CHUNK_TRIANGLES)});
    mChunk.pairTile.grow(size);
    mChunk.pairRecord.grow(size);
    takeCursor();
  }

  Vec3f faceNormal(const TransformedVertex& a, const TransformedVertex& b, const TransformedVertex& c) const noexcept {
    const auto position = [](const TransformedVertex& v) {
      return Vec3d(v.varyings[VARYING_EYE_POSITION], v.varyings[VARYING_EYE_POSITION + 1], v.varyings[VARYING_EYE_POSITION + 2]);
    };
    Vec3d n = glm::cross(position(b) - position(a), position(c) - position(a));
    if (mDraw.mirrored) n = -n;
    return Vec3f(n);
  }

  // A draw without normals shades each triangle with its geometric normal (front side).
  void flatNormal(const TransformedVertex& a, const TransformedVertex& b, const TransformedVertex& c,
                  float (*va)[VARYING_COUNT]) const noexcept {
    const Vec3f n = faceNormal(a, b, c);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) va[i][VARYING_EYE_NORMAL + k] = n[k];
  }

  const ViewConstants& mView;
  int mTilesX;
  const DrawItem& mDraw;
  const DrawState& mState;
  uint32_t mDrawIndex;
  const TransformedVertex* mVertices;
  std::optional<Mat4f> mClipFromModel;  // computed by the first clipped triangle
  Chunk& mChunk;
  Stats& mStats;
  bool mCoverage, mSingleSided;
  int mFrontSign;
  bool mPerTriangleLight, mFlatNormals;
  uint32_t mFirstPrimitiveId;
  TriangleRecord* mRecords = nullptr;
  size_t mRecordSlots = 0, mRecordCount = 0;
  uint32_t* mPairTile = nullptr;
  uint32_t* mPairRecord = nullptr;
  size_t mPairSlots = 0, mPairCount = 0;
  uint32_t* mTileCounts = nullptr;  // tileStart + 1
};

// A view's records (megabytes, written by set-up before any tile starts) are long gone from the
// caches when a tile reads them, a sparse subset in increasing order that the hardware
// prefetcher cannot follow: each tile asks for its next few records while rasterizing one, in
// two steps: into L2 from further ahead (more misses in flight than the L1's miss buffers hold:
// six lines a record), then into L1. (tori-1m, one thread, alternated: 4 ahead into L1 53.3 ms,
// 8 into L2 + 2 into L1 52.4 ms (11 of 12 pairs faster); engine, tori-10k, cave-engine alike;
// L2 alone at 6, 8 or 12 ahead no better on tori-1m and slower on engine.)
constexpr uint32_t PREFETCH_RECORDS_L2 = 8, PREFETCH_RECORDS_L1 = 2;

template <int Locality>
void prefetchRecord(const TriangleRecord& t) noexcept {
  static_assert(alignof(TriangleRecord) == 64 && sizeof(TriangleRecord) % 64 == 0);
  const char* p = reinterpret_cast<const char*>(&t);
  for (size_t line = 0; line < sizeof(TriangleRecord); line += 64) __builtin_prefetch(p + line, 0, Locality);
}

}  // namespace

void ViewWork::setup(uint32_t index, RecordArena& arena) noexcept {
  Chunk& c = chunks[index];
  c.stats = Stats{};
  c.recordCount = 0;
  c.pairCount = 0;
  const size_t tileCount = size_t(tilesX) * size_t(tilesY);
  try {
    c.arena = &arena;
    c.records = arena.begin(RECORD_SLOTS_GROWTH, c.recordSlots);
    c.tileStart.assign(tileCount + 1, 0);  // counts per tile (at t + 1) while binning
    for (const Segment& s : c.segments) {
      if (invalid[s.draw]) continue;
      const DrawItem& d = job.draws[order[s.draw]];
      TriangleSetup ts(constants, tilesX, d, states[s.draw], s.draw, vertices.data() + vertexOffset[s.draw], c);
      ts.triangles(s.first, s.count);
    }
    for (size_t t = 0; t < tileCount; ++t) c.tileStart[t + 1] += c.tileStart[t];
    c.tileRecords.resize(c.pairCount);
    thread_local std::vector<uint32_t> fill;
    fill.assign(c.tileStart.begin(), c.tileStart.end() - 1);
    uint32_t* const cursor = fill.data();
    uint32_t* const sorted = c.tileRecords.data();
    const uint32_t* const pairTile = c.pairTile.data();
    const uint32_t* const pairRecord = c.pairRecord.data();
    for (size_t p = 0; p < c.pairCount; ++p) sorted[cursor[pairTile[p]]++] = pairRecord[p];
    arena.commit(c.recordCount);
  } catch (...) {
    // Out of memory while binning: this chunk draws nothing (counted as degenerate).
    c.stats.trianglesDegenerate += c.recordCount;
    c.recordCount = 0;
    c.tileStart.assign(tileCount + 1, 0);
    c.tileRecords.clear();
  }
}

void ViewWork::tile(uint32_t index) noexcept {
  const int tx = int(index % uint32_t(tilesX)), ty = int(index / uint32_t(tilesX));
  PixelRect rect{tx * TILE_SIZE, ty * TILE_SIZE, std::min((tx + 1) * TILE_SIZE, constants.width),
                 std::min((ty + 1) * TILE_SIZE, constants.height)};
  const auto t0 = Clock::now();
  bool covered = false;
  if (!clearOnly)
    for (uint32_t k = 0; k < chunkCount && !covered; ++k)
      covered = chunks[k].tileStart[index + 1] > chunks[k].tileStart[index];
  if (!covered) {
    clearTargetTile(constants, clearColour, rect, *job.target);
    tilesEmpty.fetch_add(1, std::memory_order_relaxed);
    nsResolve.fetch_add(nsSince(t0), std::memory_order_relaxed);
    return;
  }
  thread_local TileBuffers buffers;
  clearTileBuffers(constants, clearColour, rect, buffers);
  TileContext tc;
  tc.rect = rect;
  tc.view = &constants;
  tc.buffers = &buffers;
  tc.surface = job.target->surface.empty() ? nullptr : job.target->surface.data();
  const DrawState* const drawStates = states.data();
  for (uint32_t k = 0; k < chunkCount; ++k) {
    const Chunk& c = chunks[k];
    // Locals the per-record call cannot change (the chunk's vectors are reloaded otherwise).
    const TriangleRecord* const records = c.records;
    const uint32_t* const list = c.tileRecords.data() + c.tileStart[index];
    const uint32_t n = c.tileStart[index + 1] - c.tileStart[index];
    for (uint32_t i = 0; i < n && i < PREFETCH_RECORDS_L2; ++i) prefetchRecord<1>(records[list[i]]);
    for (uint32_t i = 0; i < n && i < PREFETCH_RECORDS_L1; ++i) prefetchRecord<3>(records[list[i]]);
    for (uint32_t i = 0; i < n; ++i) {
      if (i + PREFETCH_RECORDS_L2 < n) prefetchRecord<1>(records[list[i + PREFETCH_RECORDS_L2]]);
      if (i + PREFETCH_RECORDS_L1 < n) prefetchRecord<3>(records[list[i + PREFETCH_RECORDS_L1]]);
      const TriangleRecord& t = records[list[i]];
      rasterizeInTile(t, drawStates[t.draw], tc);
    }
  }
  resolveVisibility(tc);
  const auto t1 = Clock::now();
  resolveTile(constants, rect, buffers, *job.target);
  nsRaster.fetch_add(uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count()),
                     std::memory_order_relaxed);
  nsResolve.fetch_add(nsSince(t1), std::memory_order_relaxed);
  tilesCovered.fetch_add(1, std::memory_order_relaxed);
  fragments.fetch_add(tc.fragments, std::memory_order_relaxed);
  blocksOccluded.fetch_add(tc.blocksOccluded, std::memory_order_relaxed);
}

void ViewWork::finish() noexcept {
  Stats s = prepared;
  for (uint32_t k = 0; k < order.size(); ++k) {
    if (invalid[k])
      ++s.drawsInvalid;
    else
      s.trianglesIn += job.draws[order[k]].triangleCount;
  }
  for (uint32_t k = 0; k < chunkCount; ++k) addStats(s, chunks[k].stats);
  s.fragmentsShaded += fragments.load();
  s.blocksOccluded += blocksOccluded.load();
  s.tilesCovered += tilesCovered.load();
  s.tilesEmpty += tilesEmpty.load();
  s.nsFrontEnd += nsFrontEnd.load();
  s.nsRaster += nsRaster.load();
  s.nsResolve += nsResolve.load();
  if (job.stats) addStats(*job.stats, s);
}

// The persistent pool and the batch being rendered.
struct Rasterizer::Pool {
  std::vector<std::thread> workers;
  // Record storage per thread: [0] the thread that calls render, [i] worker i - 1.
  std::vector<std::unique_ptr<RecordArena>> arenas;
  std::mutex mutex;
  std::condition_variable wake, done;
  uint64_t generation = 0;
  size_t finished = 0;
  bool stop = false;
  std::vector<std::unique_ptr<ViewWork>> views;
  size_t viewCount = 0;
  std::atomic<size_t> viewsDone{0};
  // Bumped whenever new jobs appear (a phase opens, a view finishes): a worker that finds no job
  // sleeps on it (futex) instead of spinning, which would take the core from its SMT sibling.
  std::atomic<uint32_t> epoch{0};

  void announce() noexcept {
    epoch.fetch_add(1, std::memory_order_acq_rel);
    epoch.notify_all();
  }

  void open(ViewWork& v, uint32_t phase) noexcept {
    while (phase < DONE && v.jobCount[phase] == 0) ++phase;
    if (phase == DONE) {
      v.finish();
      v.state.store(uint64_t(DONE) << 32, std::memory_order_release);
      viewsDone.fetch_add(1, std::memory_order_acq_rel);
      announce();
      return;
    }
    v.remaining.store(v.jobCount[phase], std::memory_order_relaxed);
    v.state.store(uint64_t(phase) << 32, std::memory_order_release);
    // One job is taken by this thread right away; wake the others only when there are more.
    if (v.jobCount[phase] > 1) announce();
  }

  void run(ViewWork& v, uint32_t phase, uint32_t index, RecordArena& arena) noexcept {
    switch (phase) {
      case PREPARE:
        try {
          v.prepare();
        } catch (...) {
          // Allocation failed: nothing is drawn; the target is left as it is (maybe unsized).
          v.order.clear();
          v.transformJobs.clear();
          v.chunkCount = 0;
          v.prepared = Stats{};
          v.prepared.drawsIn = v.prepared.drawsInvalid = v.job.draws.size();
          v.clearOnly = true;
          if (v.job.target->colour.size() != size_t(v.job.target->width) * size_t(v.job.target->height))
            v.tilesX = v.tilesY = 0;
        }
        v.jobCount[TRANSFORM] = uint32_t(v.transformJobs.size());
        v.jobCount[SETUP] = v.chunkCount;
        v.jobCount[TILES] = uint32_t(v.tilesX * v.tilesY);
        break;
      case TRANSFORM: {
        const auto t0 = Clock::now();
        v.transform(index);
        v.nsFrontEnd.fetch_add(nsSince(t0), std::memory_order_relaxed);
        break;
      }
      case SETUP: {
        const auto t0 = Clock::now();
        v.setup(index, arena);
        v.nsFrontEnd.fetch_add(nsSince(t0), std::memory_order_relaxed);
        break;
      }
      default:
        v.tile(index);
    }
  }

  // Takes jobs from the earliest views first until every view of the batch is done.
  void work(RecordArena& arena) noexcept {
    size_t first = 0;
    while (viewsDone.load(std::memory_order_acquire) < viewCount) {
      const uint32_t seenEpoch = epoch.load(std::memory_order_acquire);
      bool ran = false;
      for (size_t i = first; i < viewCount && !ran; ++i) {
        ViewWork& v = *views[i];
        const uint64_t seen = v.state.load(std::memory_order_acquire);
        const uint32_t seenPhase = uint32_t(seen >> 32);
        if (seenPhase >= DONE) {
          if (i == first) ++first;
          continue;
        }
        if (uint32_t(seen) >= v.jobCount[seenPhase]) continue;
        const uint64_t got = v.state.fetch_add(1, std::memory_order_acq_rel);
        const uint32_t phase = uint32_t(got >> 32), index = uint32_t(got);
        if (phase >= DONE || index >= v.jobCount[phase]) continue;
        run(v, phase, index, arena);
        if (v.remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) open(v, phase + 1);
        ran = true;
      }
      if (!ran && viewsDone.load(std::memory_order_acquire) < viewCount) epoch.wait(seenEpoch, std::memory_order_acquire);
    }
  }

  void workerLoop(size_t thread) {
    uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return stop || generation != seen; });
        if (stop) return;
        seen = generation;
      }
      work(*arenas[thread]);
      std::lock_guard lock(mutex);
      if (++finished == workers.size()) done.notify_one();
    }
  }

  void render(std::span<const ViewJob> jobs) {
    while (views.size() < jobs.size()) views.push_back(std::make_unique<ViewWork>());
    viewCount = jobs.size();
    viewsDone.store(0);
    for (size_t i = 0; i < jobs.size(); ++i) {
      ViewWork& v = *views[i];
      v.job = jobs[i];
      for (uint32_t& c : v.jobCount) c = 0;
      v.jobCount[PREPARE] = 1;
      v.fragments = v.blocksOccluded = v.tilesCovered = v.tilesEmpty = 0;
      v.nsFrontEnd = v.nsRaster = v.nsResolve = 0;
      v.remaining.store(1);
      v.state.store(uint64_t(PREPARE) << 32);
    }
    // The last render's records are done with (every thread is idle).
    for (auto& a : arenas) a->reset();
    if (workers.empty()) {
      work(*arenas[0]);
      return;
    }
    {
      std::lock_guard lock(mutex);
      finished = 0;
      ++generation;
    }
    wake.notify_all();
    work(*arenas[0]);
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return finished == workers.size(); });
  }
};

Rasterizer::Rasterizer() : Rasterizer(RasterizerOptions{}) {}

Rasterizer::Rasterizer(RasterizerOptions options)
    : mPool(std::make_unique<Pool>()), mThreads(options.threads > 1 ? options.threads : 1) {
  for (int i = 0; i < mThreads; ++i) mPool->arenas.push_back(std::make_unique<RecordArena>());
  for (int i = 1; i < mThreads; ++i) mPool->workers.emplace_back([this, i] { mPool->workerLoop(size_t(i)); });
}

Rasterizer::~Rasterizer() {
  {
    std::lock_guard lock(mPool->mutex);
    mPool->stop = true;
  }
  mPool->wake.notify_all();
  for (auto& t : mPool->workers) t.join();
}

int Rasterizer::threads() const noexcept { return mThreads; }

void Rasterizer::render(std::span<const ViewJob> jobs) {
  std::vector<ViewJob> valid;
  valid.reserve(jobs.size());
  for (const ViewJob& j : jobs)
    if (j.view && j.target) valid.push_back(j);
  mPool->render(valid);
}

void Rasterizer::render(const View& view, std::span<const DrawItem> draws, Target& target, Stats* stats) {
  const ViewJob job{&view, draws, &target, stats};
  render(std::span<const ViewJob>(&job, 1));
}

}  // namespace cavern::raster
