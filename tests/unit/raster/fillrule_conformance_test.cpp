// Fill-rule conformance in the style of the Khronos (dEQP) rasterization tests: meshes with shared
// edges, clipped meshes and random per-vertex w in [0.1, 4], counted per pixel (CoverageCount)
// against an exact union reference on the 1/256 grid: no pixel twice, no hole, nothing outside.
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

constexpr float NEAR_PLANE = 0.05f;

// ---------------------------------------------------------------------------------------------

struct Tally {
  uint64_t inside = 0;    // samples the reference covers
  uint64_t twice = 0;     // samples counted more than once
  uint64_t holes = 0;     // inside, not counted
  uint64_t spurious = 0;  // outside, counted
  std::string firstBad;   // where the first wrong sample is
};

Tally tallyUnion(const Target& t, int samples, const std::vector<Loop>& loops) {
  Tally r;
  const std::vector<IPoint> offsets = sampleOffsets(samples);
  UnionRows rows(loops);
  for (int s = 0; s < samples; ++s)
    for (int j = 0; j < t.height; ++j) {
      rows.row(pixelCentre(0, j).y + offsets[s].y);
      for (int i = 0; i < t.width; ++i) {
        const bool in = rows.covers(pixelCentre(i, j).x + offsets[s].x);
        const uint32_t got = t.count[(size_t(j) * t.width + i) * samples + s];
        r.inside += in;
        r.twice += got > 1;
        r.holes += in && got == 0;
        r.spurious += !in && got > 0;
        if (got != (in ? 1u : 0u) && r.firstBad.empty()) {
          std::ostringstream os;
          os << " first wrong: pixel " << i << "," << j << " sample " << s << " count " << got
             << " expected " << in;
          r.firstBad = os.str();
        }
      }
    }
  return r;
}

void expectExactUnion(const Target& t, int samples, const std::vector<Loop>& loops, const std::string& what,
                      uint64_t minInside = 1) {
  ASSERT_EQ(t.count.size(), size_t(t.width) * size_t(t.height) * size_t(samples)) << what;
  const Tally r = tallyUnion(t, samples, loops);
  EXPECT_EQ(r.twice, 0u) << what << r.firstBad;
  EXPECT_EQ(r.holes, 0u) << what << r.firstBad;
  EXPECT_EQ(r.spurious, 0u) << what << r.firstBad;
  EXPECT_EQ(totalCount(t), r.inside) << what;
  EXPECT_GE(r.inside, minInside) << what << ": the case covers too little to test anything";
}

// Where vertices may lie: anywhere on the 1/256 grid, on pixel centres and corners only (edges
// through pixel centres, vertices on them), or on pixel centres only.
enum class Lattice { Free, CentresAndCorners, Centres };

IPoint onLattice(double px, double py, Lattice lattice) {
  switch (lattice) {
    case Lattice::Free: return IPoint{int64_t(std::lround(px * SUB)), int64_t(std::lround(py * SUB))};
    case Lattice::CentresAndCorners:
      return IPoint{int64_t(std::lround(px * 2)) * SUB / 2, int64_t(std::lround(py * 2)) * SUB / 2};
    case Lattice::Centres:
      return IPoint{int64_t(std::floor(px)) * SUB + SUB / 2, int64_t(std::floor(py)) * SUB + SUB / 2};
  }
  return {};
}

// A non-convex polygon star-shaped around `centre` (pixels): k vertices at increasing angles,
// radii in [rMin, rMax].
Loop starPolygon(std::mt19937& rng, double cx, double cy, int k, double rMin, double rMax, Lattice lattice) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Loop loop;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.1 + 0.8 * unit(rng)) / k;
    const double r = rMin + (rMax - rMin) * unit(rng);
    loop.push_back(onLattice(cx + r * std::cos(a), cy + r * std::sin(a), lattice));
  }
  return loop;
}

// A Delaunay-like triangulation of a random star polygon with 10 to 130 random inner points.
Triangulation randomPolygonTriangulation(std::mt19937& rng, int width, int height, Lattice lattice, Loop& outline) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Triangulation t;
  for (;;) {
    const double cx = width * (0.4 + 0.2 * unit(rng)), cy = height * (0.4 + 0.2 * unit(rng));
    const int k = 8 + int(unit(rng) * 30);
    const double rMax = 0.45 * std::min(width, height);
    outline = starPolygon(rng, cx, cy, k, rMax * (0.15 + 0.3 * unit(rng)), rMax, lattice);
    if (fanTriangulation(onLattice(cx, cy, lattice), outline, t)) break;
  }
  int64_t x0 = INT64_MAX, y0 = INT64_MAX, x1 = INT64_MIN, y1 = INT64_MIN;
  for (const IPoint& p : outline) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const int interior = 10 + int(unit(rng) * 120);
  for (int n = 0; n < interior; ++n)
    insertPoint(t, onLattice((x0 + (x1 - x0) * unit(rng)) / SUB, (y0 + (y1 - y0) * unit(rng)) / SUB, lattice));
  lawsonFlips(t);
  return t;
}

// ---------------------------------------------------------------------------------------------
// Meshes through the production path (identity-like view: clip = (x, y, n, -z)).

// Per-vertex clip w: 1; random powers of two in [1/8, 4] (positions stay exact in float); or
// uniform in [0.1, 4] with the position jittered by < 0.3 sub-pixel (it still snaps to its
// grid point). x, y and z are multiplied by w, so the projected mesh is the same.
enum class WMode { One, PowerOfTwo, Uniform };
// Triangle winding as given, all reversed, or reversed at random (CoverageCount culls nothing).
enum class Winding { AsGiven, Reversed, Mixed };

const char* name(WMode m) { return m == WMode::One ? "w=1" : m == WMode::PowerOfTwo ? "w=2^k" : "w uniform"; }
const char* name(Winding w) { return w == Winding::AsGiven ? "as given" : w == Winding::Reversed ? "reversed" : "mixed"; }

double drawW(WMode mode, std::mt19937& rng) {
  if (mode == WMode::One) return 1.0;
  if (mode == WMode::PowerOfTwo) return std::ldexp(1.0, std::uniform_int_distribution<int>(-3, 2)(rng));
  return std::uniform_real_distribution<double>(0.1, 4.0)(rng);
}

Mesh buildMesh(const std::vector<IPoint>& points, const std::vector<std::array<uint32_t, 3>>& triangles,
               int width, int height, WMode wMode, Winding winding, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Mesh m;
  for (const IPoint& p : points) {
    const double jx = wMode == WMode::Uniform ? jitter(rng) : 0.0, jy = wMode == WMode::Uniform ? jitter(rng) : 0.0;
    addPixelVertex(m, (double(p.x) + jx) / SUB, (double(p.y) + jy) / SUB, drawW(wMode, rng), width, height);
  }
  for (const auto& tri : triangles) {
    const bool reverse = winding == Winding::Reversed || (winding == Winding::Mixed && (rng() & 1));
    if (reverse)
      m.addTriangle(tri[0], tri[2], tri[1]);
    else
      m.addTriangle(tri[0], tri[1], tri[2]);
  }
  return m;
}

Target render(const Mesh& mesh, int width, int height, Stats* stats = nullptr, float nearPlane = NEAR_PLANE) {
  const View view = makeView(width, height, ShadingMode::CoverageCount, identityLikeClipFromEye(nearPlane));
  const DrawItem draw = mesh.draw();
  Target target;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), target, stats);
  return target;
}

// Renders the mesh under every w mode and winding (or three combinations covering each once)
// and checks each against the union.
void checkAllWays(const std::vector<IPoint>& points, const std::vector<std::array<uint32_t, 3>>& triangles,
                  const std::vector<Loop>& loops, int width, int height, std::mt19937& rng, const std::string& what,
                  uint64_t minInside = 1, bool everyCombination = true) {
  for (WMode w : {WMode::One, WMode::PowerOfTwo, WMode::Uniform})
    for (Winding wd : {Winding::AsGiven, Winding::Reversed, Winding::Mixed}) {
      if (w != WMode::Uniform && wd == Winding::Reversed) continue;  // enough combinations
      if (!everyCombination && int(w) != int(wd)) continue;
      Stats stats;
      const Mesh m = buildMesh(points, triangles, width, height, w, wd, rng);
      const Target t = render(m, width, height, &stats);
      expectExactUnion(t, 1, loops, what + ", " + name(w) + ", " + name(wd), minInside);
      EXPECT_EQ(stats.trianglesIn, triangles.size()) << what;
      EXPECT_EQ(stats.trianglesClipped, 0u) << what;
      EXPECT_EQ(stats.fragmentsShaded, totalCount(t)) << what;
    }
}

// ---------------------------------------------------------------------------------------------
// The reference itself.

// The shifted-point rule agrees with the edge-function form of the top-left rule (the one the
// other tests use) on single triangles, at every grid point near them, vertices included.
TEST(FillRuleConformance, ReferenceRuleMatchesEdgeFunctionRule) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int64_t> coord(-6, 6);
  int checked = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    IPoint v[3];
    for (IPoint& p : v) p = IPoint{coord(rng), coord(rng)};
    if (cross(v[0], v[1], v[2]) == 0) continue;
    UnionRows rows({{v[0], v[1], v[2]}});
    for (int64_t y = -7; y <= 7; ++y) {
      rows.row(y);
      for (int64_t x = -7; x <= 7; ++x) {
        ASSERT_EQ(rows.covers(x), triangleCovers(v[0], v[1], v[2], IPoint{x, y}))
            << "trial " << trial << " at " << x << "," << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200000);

  // On whole meshes: the triangles' edge-function coverages partition the union's (each grid
  // point of the outline's interior in exactly one triangle, none outside), so the union is
  // what a rasterizer obeying the rule must draw.
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    std::mt19937 meshRng(seed);
    Loop outline;
    const Triangulation t = randomPolygonTriangulation(meshRng, 3, 3, seed % 2 ? Lattice::Free : Lattice::CentresAndCorners, outline);
    constexpr int64_t lo = -SUB, hi = 4 * SUB, n = hi - lo + 1;  // the outline lies within
    std::vector<int> sum(size_t(n * n), 0);
    for (const auto& tri : t.triangles) {
      const IPoint &a = t.points[tri[0]], &b = t.points[tri[1]], &c = t.points[tri[2]];
      for (int64_t y = std::min({a.y, b.y, c.y}); y <= std::max({a.y, b.y, c.y}); ++y)
        for (int64_t x = std::min({a.x, b.x, c.x}); x <= std::max({a.x, b.x, c.x}); ++x)
          sum[size_t((y - lo) * n + (x - lo))] += triangleCovers(a, b, c, {x, y});
    }
    UnionRows rows({outline});
    for (int64_t y = lo; y <= hi; ++y) {
      rows.row(y);
      for (int64_t x = lo; x <= hi; ++x)
        ASSERT_EQ(sum[size_t((y - lo) * n + (x - lo))], rows.covers(x) ? 1 : 0) << "mesh " << seed << " at " << x << "," << y;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Meshes with shared edges.

// Random non-convex polygons, Delaunay-like triangulated with random inner points: on the free
// grid, with vertices on pixel centres and corners (edges through centres, outline vertices on
// centres), and on pixel centres only.
TEST(FillRuleConformance, DelaunayLikePolygonTriangulations) {
  constexpr int W = 96, H = 80;
  int meshes = 0;
  for (Lattice lattice : {Lattice::Free, Lattice::CentresAndCorners, Lattice::Centres})
    for (uint32_t seed = 1; seed <= 5; ++seed) {
      std::mt19937 rng(seed * 31 + uint32_t(lattice));
      Loop outline;
      const Triangulation t = randomPolygonTriangulation(rng, W, H, lattice, outline);
      ASSERT_GT(t.triangles.size(), 20u);
      checkAllWays(t.points, t.triangles, {outline}, W, H, rng,
                   "polygon lattice " + std::to_string(int(lattice)) + " seed " + std::to_string(seed), 200);
      ++meshes;
    }
  EXPECT_EQ(meshes, 15);
}

// Rings: the region between two star polygons (a hole), quads split along either diagonal.
TEST(FillRuleConformance, RingsWithHoles) {
  constexpr int W = 128, H = 112;
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed + 500);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Lattice lattice = seed % 3 == 0 ? Lattice::Free : seed % 3 == 1 ? Lattice::CentresAndCorners : Lattice::Centres;
    const int k = 12 + int(seed) * 5;
    const double cx = 64.2, cy = 55.7;
    Loop outer, inner;
    std::vector<IPoint> points;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * std::numbers::pi * (i + 0.2 + 0.6 * unit(rng)) / k;
      const double rIn = 8 + 14 * unit(rng), rOut = rIn + 3 + 25 * unit(rng);
      inner.push_back(onLattice(cx + rIn * std::cos(a), cy + rIn * std::sin(a), lattice));
      outer.push_back(onLattice(cx + rOut * std::cos(a), cy + rOut * std::sin(a), lattice));
    }
    std::vector<std::array<uint32_t, 3>> triangles;
    for (int i = 0; i < k; ++i) {
      const uint32_t j = uint32_t((i + 1) % k);
      const uint32_t oi = uint32_t(i), oj = j, ii = uint32_t(k + i), ij = uint32_t(k) + j;
      // Quad (inner i, outer i, outer j, inner j), split by the diagonal whose triangles are
      // both positive (either when the quad is convex).
      const std::array<uint32_t, 3> a1{ii, oi, oj}, a2{ii, oj, ij}, b1{ii, oi, ij}, b2{oi, oj, ij};
      auto pos = [&](const std::array<uint32_t, 3>& tr) {
        auto at = [&](uint32_t v) { return v < uint32_t(k) ? outer[v] : inner[v - k]; };
        return cross(at(tr[0]), at(tr[1]), at(tr[2])) > 0;
      };
      const bool aOk = pos(a1) && pos(a2), bOk = pos(b1) && pos(b2);
      ASSERT_TRUE(aOk || bOk) << "seed " << seed;
      if (aOk && (!bOk || (rng() & 1)))
        triangles.insert(triangles.end(), {a1, a2});
      else
        triangles.insert(triangles.end(), {b1, b2});
    }
    points = outer;
    points.insert(points.end(), inner.begin(), inner.end());
    checkAllWays(points, triangles, {outer, inner}, W, H, rng, "ring seed " + std::to_string(seed), 300);
  }
}

// Quad grids, axis-aligned and skewed (cells along two integer grid vectors), each cell split
// along one diagonal, the other, or both (four triangles around its centre). Grids on pixel
// centres have every edge through pixel centres and every vertex on one.
TEST(FillRuleConformance, QuadGridsSplitEveryWay) {
  constexpr int W = 128, H = 128;
  struct GridCase {
    const char* name;
    IPoint origin, u, v;  // sub-pixels; u and v even so cell centres are on the grid
    int nu, nv;
  };
  const GridCase cases[] = {
      {"axis, corners", {10 * SUB, 12 * SUB}, {6 * SUB, 0}, {0, 5 * SUB}, 16, 20},
      {"axis, centres", pixelCentre(7, 9), {8 * SUB, 0}, {0, 6 * SUB}, 13, 18},
      {"axis, half pixels", {9 * SUB + 128, 11 * SUB}, {3 * SUB, 0}, {0, 7 * SUB}, 30, 14},
      {"skewed, centres", pixelCentre(30, 4), {7 * SUB, 3 * SUB}, {-3 * SUB, 8 * SUB}, 10, 11},
      {"skewed, free", {40 * SUB + 37, 6 * SUB + 201}, {1270, 410}, {-566, 1638}, 9, 12},
      {"skewed, steep", {20 * SUB + 3, 2 * SUB + 99}, {202, 1790}, {1536, -98}, 12, 7},
      {"skewed, shallow", {3 * SUB + 66, 40 * SUB + 7}, {2560, -6}, {30, 600}, 4, 20},
  };
  for (const GridCase& g : cases) {
    std::mt19937 rng(uint32_t(g.nu * 131 + g.nv));
    std::vector<IPoint> points;
    auto gridPoint = [&](int i, int j) {
      return uint32_t(j * (g.nu + 1) + i);
    };
    for (int j = 0; j <= g.nv; ++j)
      for (int i = 0; i <= g.nu; ++i)
        points.push_back({g.origin.x + i * g.u.x + j * g.v.x, g.origin.y + i * g.u.y + j * g.v.y});
    const int sign = cross(IPoint{0, 0}, g.u, g.v) > 0 ? 1 : -1;
    std::vector<std::array<uint32_t, 3>> triangles;
    auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
      if (sign > 0)
        triangles.push_back({a, b, c});
      else
        triangles.push_back({a, c, b});
    };
    for (int j = 0; j < g.nv; ++j)
      for (int i = 0; i < g.nu; ++i) {
        const uint32_t a = gridPoint(i, j), b = gridPoint(i + 1, j), c = gridPoint(i + 1, j + 1), d = gridPoint(i, j + 1);
        switch (rng() % 3) {
          case 0: add(a, b, c), add(a, c, d); break;
          case 1: add(a, b, d), add(b, c, d); break;
          default: {
            const IPoint centre{(points[a].x + points[c].x) / 2, (points[a].y + points[c].y) / 2};
            const uint32_t e = uint32_t(points.size());
            points.push_back(centre);
            add(a, b, e), add(b, c, e), add(c, d, e), add(d, a, e);
          }
        }
      }
    const Loop outline{points[gridPoint(0, 0)], points[gridPoint(g.nu, 0)], points[gridPoint(g.nu, g.nv)],
                       points[gridPoint(0, g.nv)]};
    checkAllWays(points, triangles, {outline}, W, H, rng, g.name, 1000);
  }
}

// Thousands of slivers meeting at one vertex: fans whose rims are closed lattice polygons walked
// one grid step at a time (each triangle one step wide, tens of pixels long), the hub on a pixel
// centre (so spokes run through pixel centres), off the grid centre, or on the outline itself.
TEST(FillRuleConformance, ThinTrianglesMeetingAtOneVertex) {
  constexpr int W = 96, H = 96;
  struct Side {
    int64_t dx, dy;  // one grid step (primitive vector)
    int64_t steps;
  };
  struct FanCase {
    const char* name;
    IPoint start;
    std::vector<Side> sides;  // closed: the steps sum to zero
    IPoint hub;
  };
  const int64_t s = 14 * SUB;
  const std::vector<Side> square{{1, 0, s}, {0, 1, s}, {-1, 0, s}, {0, -1, s}};
  const std::vector<Side> diamond{{1, 1, s / 2}, {-1, 1, s / 2}, {-1, -1, s / 2}, {1, -1, s / 2}};
  const std::vector<Side> tilted{{2, 1, s / 3}, {-1, 2, s / 3}, {-2, -1, s / 3}, {1, -2, s / 3}};
  const std::vector<Side> octagon{{1, 0, s / 3}, {1, 1, s / 4}, {0, 1, s / 3}, {-1, 1, s / 4},
                                  {-1, 0, s / 3}, {-1, -1, s / 4}, {0, -1, s / 3}, {1, -1, s / 4}};
  // The U: three sides of a square; the hub closes it on the fourth side's midpoint.
  const std::vector<Side> uShape{{0, 1, s}, {1, 0, s}, {0, -1, s}};
  const IPoint a = pixelCentre(30, 31);
  const std::vector<FanCase> cases{
      {"square, hub on a pixel centre", a, square, pixelCentre(42, 40)},
      {"square, hub off-grid", a, square, {a.x + 11 * SUB + 77, a.y + 13 * SUB + 3}},
      {"diamond, hub on a pixel centre", pixelCentre(20, 48), diamond, pixelCentre(23, 57)},
      {"tilted square, hub on a pixel centre", pixelCentre(40, 20), tilted, pixelCentre(44, 32)},
      {"octagon, hub on a pixel centre", pixelCentre(36, 18), octagon, pixelCentre(40, 28)},
      {"U, hub on the top side at a pixel centre", a, uShape, {a.x + s / 2, a.y}},
      {"U, hub on the top side off centre", a, uShape, {a.x + s / 2 + 1, a.y}},
  };
  // The U with its hub on the centre mirrored (hub on the bottom side) and turned (left, right).
  std::vector<FanCase> all = cases;
  for (const FanCase& f : cases)
    if (f.sides.size() == 3 && f.hub.x == a.x + s / 2) {
      FanCase bottom = f, left = f, right = f;
      bottom.name = "U, hub on the bottom side";
      for (Side& sd : bottom.sides) sd.dy = -sd.dy;
      bottom.start = {a.x, a.y + s};
      bottom.hub = {f.hub.x, a.y + s};
      left.name = "U, hub on the left side";
      for (Side& sd : left.sides) std::swap(sd.dx, sd.dy);
      left.hub = {a.x, f.hub.x - a.x + a.y};
      right.name = "U, hub on the right side";
      for (Side& sd : right.sides) std::swap(sd.dx, sd.dy), sd.dx = -sd.dx;
      right.start = {a.x + s, a.y};
      right.hub = {a.x + s, f.hub.x - a.x + a.y};
      all.insert(all.end(), {bottom, left, right});
    }
  for (const FanCase& f : all) {
    std::vector<IPoint> points;
    Loop corners;
    IPoint p = f.start;
    for (const Side& sd : f.sides) {
      corners.push_back(p);
      for (int64_t k = 0; k < sd.steps; ++k) {
        points.push_back(p);
        p = IPoint{p.x + sd.dx, p.y + sd.dy};
      }
    }
    const bool closed = p.x == f.start.x && p.y == f.start.y;
    if (!closed) {  // the U ends at its last corner; the hub closes the outline
      points.push_back(p);
      corners.push_back(p);
      corners.push_back(f.hub);
    }
    const uint32_t hub = uint32_t(points.size());
    points.push_back(f.hub);
    std::vector<std::array<uint32_t, 3>> triangles;
    const uint32_t rim = hub;
    int positive = 0, negative = 0;
    for (uint32_t k = 0; k + (closed ? 0 : 1) < rim; ++k) {
      std::array<uint32_t, 3> tri{hub, k, (k + 1) % rim};
      const int64_t area = cross(points[tri[0]], points[tri[1]], points[tri[2]]);
      positive += area > 0, negative += area < 0;
      if (area < 0) std::swap(tri[1], tri[2]);
      triangles.push_back(tri);
    }
    ASSERT_GT(triangles.size(), 2000u) << f.name;
    ASSERT_TRUE(positive == 0 || negative == 0) << f.name << ": the hub must see the whole rim";
    std::mt19937 rng(uint32_t(triangles.size()));
    checkAllWays(points, triangles, {corners}, W, H, rng, f.name, 80, false);
  }
}

// ---------------------------------------------------------------------------------------------
// Clipped meshes.

// A rim polygon star-shaped around the viewport centre (the NDC origin), closed by two fans: an
// inner one, a Delaunay-like triangulation of the rim in front of the eye, and an outer one
// whose hub is straight behind the eye (eye (0, 0, c), clip w = -c). An outer triangle spans
// w = 0; with w > 0 its image is the region between its rim edge and the rays from the edge's
// ends straight away from the centre (whatever the rim vertices' w), and the near plane cuts it
// off at about min(c, w) / n times the rim's radius: with n = 1e-4, far outside the viewport
// (checked). So in the viewport the outer fan covers exactly the outside of the rim, the inner
// one the inside; the rim edges, shared by both, are exact grid edges: the reference is exact.
constexpr float EYE_FAN_NEAR = 1e-4f;

// A clip-space point (x, y, w) in long double (z is n throughout).
struct H3 {
  long double x = 0, y = 0, w = 0;  // homogeneous NDC-space point (clip x, y, w)
};
H3 operator+(H3 a, H3 b) { return {a.x + b.x, a.y + b.y, a.w + b.w}; }
H3 operator-(H3 a, H3 b) { return {a.x - b.x, a.y - b.y, a.w - b.w}; }
H3 operator*(H3 a, long double s) { return {a.x * s, a.y * s, a.w * s}; }

void runEyeFans(uint32_t seed, Lattice lattice, double hubBehind, WMode wMode, Winding winding) {
  constexpr int W = 127, H = 97;  // odd: the centre (63.5, 48.5) is a pixel centre
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const IPoint centre{W * SUB / 2, H * SUB / 2};
  Triangulation inner;
  Loop rim;
  do {
    const int k = 6 + int(unit(rng) * 30);
    const double rMax = (0.3 + unit(rng)) * W / 2;
    rim = starPolygon(rng, W / 2.0, H / 2.0, k, rMax * (0.2 + 0.5 * unit(rng)), rMax, lattice);
  } while (!fanTriangulation(centre, rim, inner));
  for (int n = 0; n < 60; ++n) insertPoint(inner, onLattice(W * unit(rng), H * unit(rng), lattice));
  lawsonFlips(inner);

  Mesh mesh = buildMesh(inner.points, {}, W, H, wMode, winding, rng);
  const uint32_t hub = mesh.addVertex(0.0, 0.0, hubBehind);
  const uint32_t rimCount = uint32_t(rim.size());
  auto addOuter = [&](Mesh& m) {
    for (uint32_t k = 0; k < rimCount; ++k) {
      const bool reverse = winding == Winding::Reversed || (winding == Winding::Mixed && (rng() & 1));
      m.addTriangle(hub, reverse ? (k + 1) % rimCount : k, reverse ? k : (k + 1) % rimCount);
    }
  };
  const std::string what = "eye fans seed " + std::to_string(seed) + " lattice " + std::to_string(int(lattice)) +
                           " hub w " + std::to_string(-hubBehind) + ", " + name(wMode) + ", " + name(winding);
  const Loop box{{-SUB, -SUB}, {(W + 1) * SUB, -SUB}, {(W + 1) * SUB, (H + 1) * SUB}, {-SUB, (H + 1) * SUB}};

  // Construction check: the near plane cuts each outer triangle along a segment between its
  // two edges from the hub; that segment must miss the viewport by a margin.
  auto clipAt = [&](uint32_t v) {
    return H3{mesh.positions[3 * v], mesh.positions[3 * v + 1], -(long double)mesh.positions[3 * v + 2]};
  };
  const H3 hubClip = clipAt(hub);
  long double nearestCut = INFINITY;
  for (uint32_t k = 0; k < rimCount; ++k) {
    long double px[2], py[2];
    for (int e = 0; e < 2; ++e) {
      const H3 r = clipAt((k + e) % rimCount);
      const long double s = (r.w - EYE_FAN_NEAR) / (r.w - hubClip.w);
      const H3 cut = r + (hubClip - r) * s;
      px[e] = (cut.x / cut.w) * W / 2, py[e] = (cut.y / cut.w) * H / 2;  // from the centre
    }
    const long double ex = px[1] - px[0], ey = py[1] - py[0];
    long double u = -(px[0] * ex + py[0] * ey) / (ex * ex + ey * ey);
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    nearestCut = std::min(nearestCut, std::hypot(px[0] + u * ex, py[0] + u * ey));
  }
  ASSERT_GT(nearestCut, std::hypot(W, H) / 2 + 2) << what << ": the construction, not the rasterizer";

  // The outer fan alone: the outside of the rim.
  Mesh outer = mesh;
  addOuter(outer);
  Stats stats;
  Target t = render(outer, W, H, &stats, EYE_FAN_NEAR);
  expectExactUnion(t, 1, {rim, box}, what + ", outer fan", 500);
  EXPECT_GT(stats.trianglesClipped, 0u) << what;
  EXPECT_EQ(stats.trianglesClipped + stats.trianglesOutside, rimCount) << what;
  EXPECT_EQ(stats.fragmentsShaded, totalCount(t)) << what;

  // Both fans: every pixel once.
  Mesh both = mesh;
  for (const auto& tri : inner.triangles) {
    const bool reverse = winding == Winding::Reversed || (winding == Winding::Mixed && (rng() & 1));
    both.addTriangle(tri[0], reverse ? tri[2] : tri[1], reverse ? tri[1] : tri[2]);
  }
  addOuter(both);
  t = render(both, W, H, nullptr, EYE_FAN_NEAR);
  expectExactUnion(t, 1, {box}, what + ", both fans", uint64_t(W) * H);
}

TEST(FillRuleConformance, NearClippedFansAroundTheEye) {
  uint32_t seed = 1;
  for (Lattice lattice : {Lattice::Free, Lattice::CentresAndCorners, Lattice::Centres})
    for (double c : {0.05, 0.5, 4.0, 300.0}) {
      runEyeFans(seed, lattice, c, WMode::Uniform, Winding::Mixed);
      runEyeFans(seed + 100, lattice, c, seed % 2 ? WMode::PowerOfTwo : WMode::One,
                 seed % 2 ? Winding::AsGiven : Winding::Reversed);
      ++seed;
    }
}

// A Delaunay-like triangulation of a star polygon 2e4 to 1e6 px around the viewport, with a few
// inner vertices in the viewport and the rest beyond the guard band: the shared edges crossing
// the viewport are cut by the guard band at one or both ends. Every pixel covered once.
TEST(FillRuleConformance, GuardBandClippedMeshCoversViewportOnce) {
  constexpr int W = 96, H = 96;
  const Loop box{{-SUB, -SUB}, {(W + 1) * SUB, -SUB}, {(W + 1) * SUB, (H + 1) * SUB}, {-SUB, (H + 1) * SUB}};
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed + 900);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
    const double cx = W * (0.3 + 0.4 * unit(rng)), cy = H * (0.3 + 0.4 * unit(rng));
    Triangulation t;
    Loop rim;
    do {
      rim.clear();
      const int k = 8 + int(unit(rng) * 20);
      for (int i = 0; i < k; ++i) {
        const double a = 2 * std::numbers::pi * (i + 0.1 + 0.8 * unit(rng)) / k, r = logUniform(2e4, 1e6);
        rim.push_back(onLattice(cx + r * std::cos(a), cy + r * std::sin(a), Lattice::Free));
      }
    } while (!fanTriangulation(onLattice(cx, cy, Lattice::Free), rim, t));
    for (int n = 0; n < 120; ++n) {  // a few in the viewport, the rest beyond the guard band
      const double a = 2 * std::numbers::pi * unit(rng), r = n < 10 ? logUniform(0.5, 60) : logUniform(4e4, 1e6);
      insertPoint(t, onLattice(cx + r * std::cos(a), cy + r * std::sin(a), Lattice::Free));
    }
    lawsonFlips(t);
    for (auto [wMode, winding] : {std::pair{WMode::One, Winding::AsGiven}, std::pair{WMode::Uniform, Winding::Mixed}}) {
      Stats stats;
      const Mesh m = buildMesh(t.points, t.triangles, W, H, wMode, winding, rng);
      const Target target = render(m, W, H, &stats);
      const std::string what = "guard-band mesh seed " + std::to_string(seed) + ", " + name(wMode);
      expectExactUnion(target, 1, {box}, what, uint64_t(W) * H);
      EXPECT_GT(stats.trianglesClipped, 0u) << what;
    }
  }
}

}  // namespace
}  // namespace rastertest
