// Anti-aliased coverage (4 and 16 samples): the fill rule per sample position, counted per sample
// (CoverageCount) against an exact union reference on the 1/256 grid: watertight meshes, thin
// fans and clipped meshes cover every sample inside exactly once and nothing outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "RasterTestUtil.h"
#include "UnionReference.h"
#include "cavern/raster/SamplePattern.h"

namespace rastertest {
namespace {

constexpr int SAMPLE_COUNTS[] = {4, 16};

// Compares every sample of the count buffer with covers(sample position); setRow(y) is called
// before the samples of each row y.
template <class SetRow, class Covers>
void expectPerSample(const Target& t, int samples, SetRow&& setRow, Covers&& covers, const std::string& what,
                     uint64_t minInside = 1) {
  ASSERT_EQ(t.count.size(), size_t(t.width) * size_t(t.height) * size_t(samples)) << what;
  const std::vector<IPoint> offsets = sampleOffsets(samples);
  ASSERT_EQ(offsets.size(), size_t(samples));
  uint64_t inside = 0, twice = 0, holes = 0, spurious = 0;
  std::string first;
  for (int s = 0; s < samples; ++s)
    for (int j = 0; j < t.height; ++j) {
      const int64_t y = pixelCentre(0, j).y + offsets[s].y;
      setRow(y);
      for (int i = 0; i < t.width; ++i) {
        const bool in = covers(IPoint{pixelCentre(i, j).x + offsets[s].x, y});
        const uint32_t got = t.count[(size_t(j) * t.width + i) * samples + s];
        inside += in;
        twice += got > 1;
        holes += in && got == 0;
        spurious += !in && got > 0;
        if (got != (in ? 1u : 0u) && first.empty()) {
          std::ostringstream os;
          os << " first wrong: pixel " << i << "," << j << " sample " << s << " count " << got << " expected " << in;
          first = os.str();
        }
      }
    }
  EXPECT_EQ(twice, 0u) << what << first;
  EXPECT_EQ(holes, 0u) << what << first;
  EXPECT_EQ(spurious, 0u) << what << first;
  EXPECT_GE(inside, minInside) << what << ": the case covers too little to test anything";
}

void expectUnionPerSample(const Target& t, int samples, const std::vector<Loop>& loops, const std::string& what,
                          uint64_t minInside = 1) {
  UnionRows rows(loops);
  expectPerSample(t, samples, [&](int64_t y) { rows.row(y); }, [&](IPoint p) { return rows.covers(p.x); }, what,
                  minInside);
}

// A grid point nearest (px, py) pixels on a lattice of `step` sub-pixels through pixel centres:
// step 1 is the whole grid, 16 the lattice of every sample position of both patterns.
IPoint onLattice(double px, double py, int64_t step) {
  auto one = [&](double v) { return SUB / 2 + step * int64_t(std::lround((v * SUB - SUB / 2) / double(step))); };
  return IPoint{one(px), one(py)};
}

// ---------------------------------------------------------------------------------------------
// Meshes.

// Vertices on their grid points; w = 1, random powers of two, or uniform in [0.1, 4] with the
// position jittered by < 0.3 sub-pixel (x, y, z multiplied by w: the same projected mesh).
enum class WMode { One, PowerOfTwo, Uniform };

Mesh buildMesh(const std::vector<IPoint>& points, const std::vector<std::array<uint32_t, 3>>& triangles,
               int width, int height, WMode wMode, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), wUniform(0.1, 4.0);
  Mesh m;
  for (const IPoint& p : points) {
    const double jx = wMode == WMode::Uniform ? jitter(rng) : 0.0, jy = wMode == WMode::Uniform ? jitter(rng) : 0.0;
    const double w = wMode == WMode::One          ? 1.0
                     : wMode == WMode::PowerOfTwo ? std::ldexp(1.0, int(rng() % 6) - 3)
                                                  : wUniform(rng);
    addPixelVertex(m, (double(p.x) + jx) / SUB, (double(p.y) + jy) / SUB, w, width, height);
  }
  for (const auto& tri : triangles) {  // random winding: CoverageCount culls nothing
    if (rng() & 1)
      m.addTriangle(tri[0], tri[1], tri[2]);
    else
      m.addTriangle(tri[0], tri[2], tri[1]);
  }
  return m;
}

Target render(const Mesh& mesh, int width, int height, int samples, Stats* stats = nullptr, float nearPlane = 0.05f) {
  View view = makeView(width, height, ShadingMode::CoverageCount, identityLikeClipFromEye(nearPlane));
  view.samples = samples;
  const DrawItem draw = mesh.draw();
  Target target;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), target, stats);
  return target;
}

// ---------------------------------------------------------------------------------------------

// The buffer holds width * height * samples counts; a quad over the viewport counts each once.
TEST(MsaaCoverage, EverySampleOfACoveredPixelCountsOnce) {
  constexpr int W = 37, H = 23;
  Mesh m;
  addPixelVertex(m, -3, -2, 1, W, H);
  addPixelVertex(m, W + 4, -2, 0.5, W, H);
  addPixelVertex(m, W + 4, H + 5, 2, W, H);
  addPixelVertex(m, -3, H + 5, 1, W, H);
  m.indices = {0, 1, 2, 0, 2, 3};
  for (int samples : SAMPLE_COUNTS) {
    Stats stats;
    const Target t = render(m, W, H, samples, &stats);
    ASSERT_EQ(t.count.size(), size_t(W) * H * samples) << samples;
    for (uint32_t c : t.count) ASSERT_EQ(c, 1u) << samples;
    EXPECT_EQ(stats.fragmentsShaded, uint64_t(W) * H * samples) << samples;
  }
}

// Random triangles (anywhere on the grid, on the sample lattice, slivers, sub-pixel ones), each
// sample against the edge-function rule at its position.
TEST(MsaaCoverage, RandomTrianglesMatchTopLeftRulePerSample) {
  constexpr int W = 40, H = 32;
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int samples : SAMPLE_COUNTS)
    for (int trial = 0; trial < 150; ++trial) {
      IPoint v[3];
      const int64_t step = trial % 3 == 0 ? 16 : 1;
      for (IPoint& p : v) p = onLattice(-3 + (W + 6) * unit(rng), -3 + (H + 6) * unit(rng), step);
      if (trial % 5 == 1)  // small
        for (int k = 1; k < 3; ++k) v[k] = onLattice(v[0].x / double(SUB) + 3 * (unit(rng) - 0.5), v[0].y / double(SUB) + 3 * (unit(rng) - 0.5), step);
      if (trial % 5 == 2)  // sliver: the third vertex near the first edge
        v[2] = IPoint{v[0].x + int64_t(0.37 * double(v[1].x - v[0].x)) + 1, v[0].y + int64_t(0.37 * double(v[1].y - v[0].y))};
      if (cross(v[0], v[1], v[2]) == 0) continue;
      const Mesh m = buildMesh({v[0], v[1], v[2]}, {{0, 1, 2}}, W, H, WMode(trial % 3), rng);
      const Target t = render(m, W, H, samples);
      expectPerSample(t, samples, [](int64_t) {}, [&](IPoint p) { return triangleCovers(v[0], v[1], v[2], p); },
                      "samples " + std::to_string(samples) + " trial " + std::to_string(trial), 0);
    }
}

// Delaunay-like triangulations of random star polygons with vertices on the sample lattice
// (edges through sample positions, vertices on them) or anywhere: watertight per sample.
TEST(MsaaCoverage, DelaunayLikeMeshesWatertightPerSample) {
  constexpr int W = 64, H = 56;
  for (int samples : SAMPLE_COUNTS)
    for (uint32_t seed = 1; seed <= 8; ++seed) {
      std::mt19937 rng(seed * 7 + uint32_t(samples));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const int64_t step = seed % 2 ? 16 : 1;
      const double cx = W * (0.4 + 0.2 * unit(rng)), cy = H * (0.4 + 0.2 * unit(rng));
      Triangulation t;
      Loop rim;
      do {
        rim.clear();
        const int k = 8 + int(unit(rng) * 25);
        for (int i = 0; i < k; ++i) {
          const double a = 2 * std::numbers::pi * (i + 0.1 + 0.8 * unit(rng)) / k, r = (0.15 + 0.3 * unit(rng)) * W;
          rim.push_back(onLattice(cx + r * std::cos(a), cy + r * std::sin(a), step));
        }
      } while (!fanTriangulation(onLattice(cx, cy, step), rim, t));
      for (int n = 0; n < 80; ++n) insertPoint(t, onLattice(W * unit(rng), H * unit(rng), step));
      lawsonFlips(t);
      const Mesh m = buildMesh(t.points, t.triangles, W, H, WMode(seed % 3), rng);
      const Target target = render(m, W, H, samples);
      expectUnionPerSample(target, samples, {rim},
                           "samples " + std::to_string(samples) + " seed " + std::to_string(seed), 500);
    }
}

// Thousands of slivers meeting at a hub on a sample position (a fan over a square rim walked one
// grid step at a time), and a grid of quads split four ways with every vertex on the sample
// lattice.
TEST(MsaaCoverage, ThinFansAndSplitGridsPerSample) {
  constexpr int W = 48, H = 48;
  const std::vector<IPoint> offsets = sampleOffsets(16);
  for (int samples : SAMPLE_COUNTS) {
    std::mt19937 rng{uint32_t(samples)};
    // Fan: rim the square from pixel corner (10, 9), 14 px a side; hub on sample 3 of (18, 16).
    const IPoint c0{10 * SUB, 9 * SUB};
    const int64_t side = 14 * SUB;
    std::vector<IPoint> points;
    const int64_t dirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    IPoint p = c0;
    for (const auto& d : dirs)
      for (int64_t k = 0; k < side; ++k) {
        points.push_back(p);
        p = {p.x + d[0], p.y + d[1]};
      }
    const IPoint hub{pixelCentre(18, 16).x + offsets[3].x, pixelCentre(18, 16).y + offsets[3].y};
    const uint32_t h = uint32_t(points.size());
    points.push_back(hub);
    std::vector<std::array<uint32_t, 3>> tris;
    for (uint32_t k = 0; k < h; ++k) tris.push_back({h, k, (k + 1) % h});
    for (auto& tr : tris)
      if (cross(points[tr[0]], points[tr[1]], points[tr[2]]) < 0) std::swap(tr[1], tr[2]);
    const Loop square{c0, {c0.x + side, c0.y}, {c0.x + side, c0.y + side}, {c0.x, c0.y + side}};
    for (WMode w : {WMode::One, WMode::Uniform}) {
      const Target t = render(buildMesh(points, tris, W, H, w, rng), W, H, samples);
      expectUnionPerSample(t, samples, {square}, "thin fan, samples " + std::to_string(samples), 500);
    }

    // Grid: origin and cell vectors on the 1/16 lattice, each cell split four ways.
    const IPoint o{3 * SUB + 48, 4 * SUB + 16}, u{5 * SUB + 32, 1 * SUB + 16}, v{-1 * SUB - 64, 4 * SUB + 112};
    const int nu = 6, nv = 8;
    std::vector<IPoint> gp;
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) gp.push_back({o.x + i * u.x + j * v.x, o.y + i * u.y + j * v.y});
    std::vector<std::array<uint32_t, 3>> gt;
    auto at = [&](int i, int j) { return uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        const uint32_t e = uint32_t(gp.size());
        gp.push_back({(gp[a].x + gp[c].x) / 2, (gp[a].y + gp[c].y) / 2});
        for (auto tri : {std::array<uint32_t, 3>{a, b, e}, {b, c, e}, {c, d, e}, {d, a, e}}) {
          if (cross(gp[tri[0]], gp[tri[1]], gp[tri[2]]) < 0) std::swap(tri[1], tri[2]);
          gt.push_back(tri);
        }
      }
    const Loop outline{gp[at(0, 0)], gp[at(nu, 0)], gp[at(nu, nv)], gp[at(0, nv)]};
    for (WMode w : {WMode::PowerOfTwo, WMode::Uniform}) {
      const Target t = render(buildMesh(gp, gt, W, H, w, rng), W, H, samples);
      expectUnionPerSample(t, samples, {outline}, "split grid, samples " + std::to_string(samples), 1000);
    }
  }
}

// A near-clipped mesh: a rim around the viewport centre closed by an inner fan and an outer fan
// whose hub is straight behind the eye (see fillrule_conformance_test: the outer fan covers
// exactly the outside of the rim; near plane 1e-4 so its cut lies far outside). Every sample of
// the outside once for the outer fan; every sample once for both.
TEST(MsaaCoverage, NearClippedFansPerSample) {
  constexpr int W = 63, H = 49;
  constexpr float NEAR = 1e-4f;
  for (int samples : SAMPLE_COUNTS)
    for (uint32_t seed = 1; seed <= 4; ++seed) {
      std::mt19937 rng(seed + 77 * uint32_t(samples));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const IPoint centre{W * SUB / 2, H * SUB / 2};
      Triangulation inner;
      Loop rim;
      do {
        rim.clear();
        const int k = 6 + int(unit(rng) * 20);
        for (int i = 0; i < k; ++i) {
          const double a = 2 * std::numbers::pi * (i + 0.1 + 0.8 * unit(rng)) / k, r = (0.15 + 0.35 * unit(rng)) * W;
          rim.push_back(onLattice(W / 2.0 + r * std::cos(a), H / 2.0 + r * std::sin(a), seed % 2 ? 16 : 1));
        }
      } while (!fanTriangulation(centre, rim, inner));
      const uint32_t k = uint32_t(rim.size());
      Mesh m = buildMesh(inner.points, {}, W, H, seed % 2 ? WMode::PowerOfTwo : WMode::Uniform, rng);
      const double c = 0.1 + 10 * unit(rng);
      const uint32_t behind = m.addVertex(0.0, 0.0, c);  // eye (0, 0, c): clip w = -c
      Mesh outer = m, both = m;
      for (uint32_t i = 0; i < k; ++i) {
        outer.addTriangle(behind, i, (i + 1) % k);
        both.addTriangle(behind, (i + 1) % k, i);
        both.addTriangle(k, i, (i + 1) % k);  // vertex k: the centre (fan kernel)
      }
      const Loop box{{-SUB, -SUB}, {(W + 1) * SUB, -SUB}, {(W + 1) * SUB, (H + 1) * SUB}, {-SUB, (H + 1) * SUB}};
      const std::string what = "samples " + std::to_string(samples) + " seed " + std::to_string(seed);
      Stats stats;
      Target t = render(outer, W, H, samples, &stats, NEAR);
      expectUnionPerSample(t, samples, {rim, box}, what + " outer fan", 100);
      EXPECT_GT(stats.trianglesClipped, 0u) << what;
      t = render(both, W, H, samples, nullptr, NEAR);
      expectUnionPerSample(t, samples, {box}, what + " both fans", uint64_t(W) * H * samples);
    }
}

}  // namespace
}  // namespace rastertest
