// Guard band and overflow: slivers of one sub-pixel unit, edges tens of thousands of pixels long
// in MAX_VIEWPORT_PX viewports (64-bit edge set-up), triangles a million pixels away and vertices
// behind the eye, against exact 64-bit or long-double references: no crash, no NaN, counts exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <sstream>
#include <string>

#include "RasterTestUtil.h"
#include "UnionReference.h"

namespace rastertest {
namespace {

// Per-pixel tallies of a comparison with a reference, and where it first went wrong.
struct Mismatch {
  uint64_t wrong = 0, twice = 0, covered = 0;
  std::string first;
  void add(int i, int j, uint32_t got, bool expected) {
    covered += expected;
    twice += got > 1;
    if (got != (expected ? 1u : 0u)) {
      if (wrong++ == 0) {
        std::ostringstream os;
        os << " first wrong: pixel " << i << "," << j << " count " << got << " expected " << expected;
        first = os.str();
      }
    }
  }
};

// Counts every wrong pixel of t against the union of `loops`.
Mismatch compareUnion(const Target& t, const std::vector<Loop>& loops) {
  Mismatch mm;
  UnionRows rows(loops);
  for (int j = 0; j < t.height; ++j) {
    rows.row(pixelCentre(0, j).y);
    for (int i = 0; i < t.width; ++i) mm.add(i, j, t.count[size_t(j) * t.width + i], rows.covers(pixelCentre(i, j).x));
  }
  return mm;
}

// Counts every wrong pixel of t against triangle (a, b, c) by the edge-function rule (pixels
// outside its bounding box are expected empty without asking).
Mismatch compareTriangle(const Target& t, IPoint a, IPoint b, IPoint c) {
  Mismatch mm;
  const int64_t x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
  const int64_t y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
  for (int j = 0; j < t.height; ++j)
    for (int i = 0; i < t.width; ++i) {
      const IPoint p = pixelCentre(i, j);
      const bool inBox = p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
      mm.add(i, j, t.count[size_t(j) * t.width + i], inBox && triangleCovers(a, b, c, p));
    }
  return mm;
}

// A vertex on sub-pixel grid point p with clip w = 2^k, k in [-3, 2]: in a viewport whose sides
// are powers of two, every grid point inside the guard band is then exact in float, so the
// rasterizer snaps it to p whatever it computes in between.
uint32_t addExactVertex(Mesh& m, IPoint p, int width, int height, std::mt19937& rng) {
  const double w = std::ldexp(1.0, std::uniform_int_distribution<int>(-3, 2)(rng));
  return addPixelVertex(m, double(p.x) / SUB, double(p.y) / SUB, w, width, height);
}

Target render(const Mesh& mesh, int width, int height, Stats* stats = nullptr, float nearPlane = 0.05f,
              ShadingMode mode = ShadingMode::CoverageCount) {
  const View view = makeView(width, height, mode, identityLikeClipFromEye(nearPlane));
  DrawItem draw = mesh.draw();
  draw.material.doubleSided = true;
  Target target;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), target, stats);
  return target;
}

// Stats of one draw of `triangles` triangles that every stage saw once.
void expectSaneStats(const Stats& s, uint64_t triangles, const Target& t, const std::string& what) {
  EXPECT_EQ(s.drawsIn, 1u) << what;
  EXPECT_EQ(s.drawsInvalid, 0u) << what;
  EXPECT_EQ(s.drawsCulled, 0u) << what;
  EXPECT_EQ(s.trianglesIn, triangles) << what;
  EXPECT_EQ(s.trianglesBackfacing, 0u) << what;
  EXPECT_LE(s.trianglesOutside + s.trianglesDegenerate + s.trianglesRasterized, triangles) << what;
  EXPECT_LE(s.trianglesClipped, triangles) << what;
  if (!t.count.empty()) {
    EXPECT_EQ(s.fragmentsShaded, totalCount(t)) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Slivers.

// Strips of slivers of area 1/2 sub-pixel^2 (edge vectors (1, 0) and (L, +-1): |cross| = 1),
// 2N of them tiling a parallelogram one sub-pixel high and L pixels long, in viewports
// MAX_VIEWPORT_PX long. Its top row of grid points lies on pixel centres (covered, a top edge)
// or its bottom row does (nothing covered): exact union reference, one count per centre.
TEST(GuardBandOverflow, SliverStripsInMaxViewport) {
  struct StripCase {
    int64_t lengthPx;  // L; negative: the long edges lean left
    int64_t x0Px;      // where the short edges start, pixels
    int dy;            // +1: the strip hangs below the centre row; -1: above it
  };
  const StripCase cases[] = {{3, 500, 1},          {1000, 9000, 1},       {-1000, 700, -1},
                             {40000, 12, 1},       {-40000, 16300, 1},    {40000, 30, -1},
                             {-24000, 15000, -1},  {38000, 2000, 1}};
  constexpr int64_t N = 3 * SUB + 77;  // grid steps along the short edges
  int tested = 0;
  for (bool vertical : {false, true}) {
    const int W = vertical ? 8 : MAX_VIEWPORT_PX, H = vertical ? MAX_VIEWPORT_PX : 8;
    for (const StripCase& sc : cases) {
      std::mt19937 rng(uint32_t(tested + 1));
      // In strip coordinates: along = x, across = y; vertical strips swap them.
      auto point = [&](int64_t along, int64_t across) {
        return vertical ? IPoint{across, along} : IPoint{along, across};
      };
      const int64_t a0 = sc.x0Px * SUB, c0 = 3 * SUB + SUB / 2;  // centre row 3
      Mesh m;
      std::vector<IPoint> grid;
      for (int64_t k = 0; k <= N; ++k) grid.push_back(point(a0 + k, c0));                               // top: 0..N
      for (int64_t k = 0; k <= N; ++k) grid.push_back(point(a0 + sc.lengthPx * SUB + k, c0 + sc.dy));  // bottom
      for (const IPoint& p : grid) addExactVertex(m, p, W, H, rng);
      for (uint32_t k = 0; k < uint32_t(N); ++k) {
        const uint32_t t0 = k, t1 = k + 1, b0 = uint32_t(N) + 1 + k, b1 = b0 + 1;
        m.addTriangle(t0, t1, b0);
        m.addTriangle(t1, b1, b0);
      }
      for (size_t k = 0; k < m.indices.size(); k += 3)  // the construction: every sliver has |cross| = 1
        ASSERT_EQ(std::llabs(cross(grid[m.indices[k]], grid[m.indices[k + 1]], grid[m.indices[k + 2]])), 1);
      const Loop outline{grid[0], grid[N], grid[2 * N + 1], grid[N + 1]};
      Stats stats;
      const Target t = render(m, W, H, &stats);
      const std::string what = std::string(vertical ? "vertical" : "horizontal") + " strip L " +
                               std::to_string(sc.lengthPx) + " x0 " + std::to_string(sc.x0Px) + " dy " +
                               std::to_string(sc.dy);
      const Mismatch mm = compareUnion(t, {outline});
      EXPECT_EQ(mm.wrong, 0u) << what << mm.first;
      EXPECT_EQ(mm.covered, sc.dy > 0 ? 3u : 0u) << what;  // the 3.3 px top edge from a pixel corner: 3 centres
      expectSaneStats(stats, uint64_t(2 * N), t, what);
      EXPECT_EQ(stats.trianglesDegenerate, 0u) << what;
      EXPECT_EQ(stats.trianglesClipped, 0u) << what << " (the strip is inside the guard band)";
      ++tested;
    }
  }
  EXPECT_EQ(tested, 16);
}

// Single slivers of area 1/2 sub-pixel^2 with Fibonacci edge vectors (up to 36000 px long, in
// every direction) and needles (an edge through up to 120 pixel centres, the third vertex one
// grid step off it), with a vertex on a pixel centre: exact per-pixel comparison with the
// edge-function rule over the whole MAX_VIEWPORT_PX-long viewport.
TEST(GuardBandOverflow, SliversAndNeedlesMatchExactReference) {
  std::vector<int64_t> fib{1, 1};
  while (fib.back() < 9000000) fib.push_back(fib[fib.size() - 1] + fib[fib.size() - 2]);
  int checked = 0, covering = 0;
  for (bool vertical : {false, true}) {
    const int W = vertical ? 8 : MAX_VIEWPORT_PX, H = vertical ? MAX_VIEWPORT_PX : 8;
    std::mt19937 rng(vertical ? 17 : 18);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // The guard band: |p - centre| <= GUARD_BAND_PX each way.
    auto inGuard = [&](IPoint p) {
      return std::llabs(p.x - int64_t(W) * SUB / 2) <= int64_t(GUARD_BAND_PX) * SUB &&
             std::llabs(p.y - int64_t(H) * SUB / 2) <= int64_t(GUARD_BAND_PX) * SUB;
    };
    for (int trial = 0; trial < 36; ++trial) {
      const IPoint a = pixelCentre(int(unit(rng) * W), int(unit(rng) * H));
      IPoint u, v;
      if (trial % 2 == 0) {  // Fibonacci sliver: cross(u, v) = +-1
        const size_t n = 3 + size_t(unit(rng) * double(fib.size() - 4));
        u = {fib[n + 1], fib[n]};
        v = {fib[n], fib[n - 1]};
      } else {  // needle: u through pixel centres, v one step off u (cross(u, v) = +-256 m)
        const int64_t p = 1 + int64_t(unit(rng) * 5), q = int64_t(unit(rng) * 5);
        const int64_t m = 1 + int64_t(unit(rng) * std::min(120.0, 30000.0 / double(p + q)));
        u = {m * p * SUB, m * q * SUB};
        // Bezout: p y - q x = 1 with small x, y (p, q small: brute force).
        IPoint step{0, 0};
        for (int64_t x = -6; x <= 6 && step.x == 0 && step.y == 0; ++x)
          for (int64_t y = -6; y <= 6; ++y)
            if (p * y - q * x == 1) {
              step = {x, y};
              break;
            }
        if (step.x == 0 && step.y == 0) continue;  // p, q not coprime
        v = {u.x + step.x, u.y + step.y};
      }
      // A random symmetry of the grid (swap, mirror), then place.
      if (rng() & 1) std::swap(u.x, u.y), std::swap(v.x, v.y);
      if (rng() & 1) u.x = -u.x, v.x = -v.x;
      if (rng() & 1) u.y = -u.y, v.y = -v.y;
      const IPoint b{a.x + u.x, a.y + u.y}, c{a.x + v.x, a.y + v.y};
      if (!inGuard(b) || !inGuard(c)) continue;
      std::mt19937 wRng{uint32_t(trial)};
      Mesh m;
      addExactVertex(m, a, W, H, wRng);
      addExactVertex(m, b, W, H, wRng);
      addExactVertex(m, c, W, H, wRng);
      m.addTriangle(0, 1, 2);
      Stats stats;
      const Target t = render(m, W, H, &stats);
      const Mismatch mm = compareTriangle(t, a, b, c);
      EXPECT_EQ(mm.wrong, 0u) << "trial " << trial << (vertical ? " vertical" : " horizontal") << mm.first;
      expectSaneStats(stats, 1, t, "sliver");
      EXPECT_EQ(stats.trianglesDegenerate, 0u) << "trial " << trial;
      covering += mm.covered > 0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 45);
  EXPECT_GT(covering, 5);  // the rule at the centre vertex and along needles includes some
}

// ---------------------------------------------------------------------------------------------
// Long edges: 64-bit set-up.

// The largest |edge function| (sub-pixel units squared) of triangle (a, b, c) over the viewport's
// pixel centres: beyond 2^31 a 32-bit set-up would overflow.
int64_t largestEdgeValue(IPoint a, IPoint b, IPoint c, int width, int height) {
  int64_t best = 0;
  const IPoint v[3] = {a, b, c};
  for (IPoint p : {pixelCentre(0, 0), pixelCentre(width - 1, 0), pixelCentre(0, height - 1),
                   pixelCentre(width - 1, height - 1)})
    for (int k = 0; k < 3; ++k) best = std::max<int64_t>(best, std::llabs(cross(v[k], v[(k + 1) % 3], p)));
  return best;
}

// Random triangles with vertices anywhere in the guard band around MAX_VIEWPORT_PX-long
// viewports (edges up to 90000 px, edge functions up to 2^48 at the pixels): exact per-pixel
// comparison with the edge-function rule.
TEST(GuardBandOverflow, GuardBandSizedTrianglesMatchExactReference) {
  int overflowing = 0, tested = 0;
  for (bool vertical : {false, true}) {
    const int W = vertical ? 8 : MAX_VIEWPORT_PX, H = vertical ? MAX_VIEWPORT_PX : 8;
    std::mt19937 rng(vertical ? 5 : 6);
    const int64_t g = int64_t(GUARD_BAND_PX) * SUB;
    std::uniform_int_distribution<int64_t> gx(int64_t(W) * SUB / 2 - g, int64_t(W) * SUB / 2 + g);
    std::uniform_int_distribution<int64_t> gy(int64_t(H) * SUB / 2 - g, int64_t(H) * SUB / 2 + g);
    for (int trial = 0; trial < 20; ++trial) {
      IPoint v[3];
      for (IPoint& p : v) p = {gx(rng), gy(rng)};
      if (trial % 4 == 1) v[2] = pixelCentre(int(rng() % W), int(rng() % H));  // a vertex inside, on a centre
      if (trial % 4 == 2) {  // an edge along a row (column) of pixel centres, the viewport's length
        v[0] = pixelCentre(0, int(rng() % H));
        if (vertical) v[0] = pixelCentre(int(rng() % W), 0);
        v[1] = vertical ? IPoint{v[0].x, v[0].y + 16383 * SUB} : IPoint{v[0].x + 16383 * SUB, v[0].y};
      }
      if (cross(v[0], v[1], v[2]) == 0) continue;
      Mesh m;
      for (const IPoint& p : v) addExactVertex(m, p, W, H, rng);
      m.addTriangle(0, 1, 2);
      Stats stats;
      const Target t = render(m, W, H, &stats);
      const Mismatch mm = compareTriangle(t, v[0], v[1], v[2]);
      EXPECT_EQ(mm.wrong, 0u) << "trial " << trial << (vertical ? " vertical" : " horizontal") << mm.first;
      EXPECT_EQ(stats.trianglesClipped, 0u) << "trial " << trial << " (inside the guard band: no clipping)";
      expectSaneStats(stats, 1, t, "guard-band triangle");
      overflowing += largestEdgeValue(v[0], v[1], v[2], W, H) > (int64_t(1) << 31);
      ++tested;
    }
  }
  EXPECT_GT(tested, 34);
  EXPECT_GT(overflowing, tested * 3 / 4);  // most cases have edge values beyond 32 bits
}

// A jittered grid mesh spanning the whole guard band of a MAX_VIEWPORT_PX-long viewport, cells
// ~5000 px, split along random diagonals: its long shared edges are watertight (exact union).
TEST(GuardBandOverflow, GuardBandSizedMeshIsWatertight) {
  for (bool vertical : {false, true}) {
    const int W = vertical ? 8 : MAX_VIEWPORT_PX, H = vertical ? MAX_VIEWPORT_PX : 8;
    std::mt19937 rng(vertical ? 41 : 42);
    std::uniform_int_distribution<int64_t> jitter(-1500 * SUB, 1500 * SUB);
    const int n = 12;
    const int64_t g = int64_t(GUARD_BAND_PX - 2000) * SUB;
    std::vector<IPoint> points;
    Mesh m;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool border = i == 0 || j == 0 || i == n || j == n;
        IPoint p{int64_t(W) * SUB / 2 - g + 2 * g * i / n, int64_t(H) * SUB / 2 - g + 2 * g * j / n};
        if (!border) p = {p.x + jitter(rng), p.y + jitter(rng)};
        else if (j > 0 && j < n) p.y += jitter(rng) / 3;  // border vertices stay on the border lines
        else if (i > 0 && i < n) p.x += jitter(rng) / 3;
        points.push_back(p);
        addExactVertex(m, p, W, H, rng);
      }
    auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        // Either diagonal whose two triangles keep the quad's orientation (both when convex).
        auto same = [&](uint32_t p, uint32_t q, uint32_t r) { return cross(points[p], points[q], points[r]) > 0; };
        const bool acOk = same(a, b, c) && same(a, c, d), bdOk = same(a, b, d) && same(b, c, d);
        ASSERT_TRUE(acOk || bdOk);
        if (acOk && (!bdOk || (rng() & 1)))
          m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        else
          m.indices.insert(m.indices.end(), {a, b, d, b, c, d});
      }
    Loop outline;
    for (int i = 0; i < n; ++i) outline.push_back(points[at(i, 0)]);
    for (int j = 0; j < n; ++j) outline.push_back(points[at(n, j)]);
    for (int i = n; i > 0; --i) outline.push_back(points[at(i, n)]);
    for (int j = n; j > 0; --j) outline.push_back(points[at(0, j)]);
    Stats stats;
    const Target t = render(m, W, H, &stats);
    const Mismatch mm = compareUnion(t, {outline});
    EXPECT_EQ(mm.wrong, 0u) << (vertical ? "vertical" : "horizontal") << mm.first;
    EXPECT_EQ(mm.covered, uint64_t(W) * H);
    expectSaneStats(stats, m.indices.size() / 3, t, "guard-band mesh");
    EXPECT_EQ(stats.trianglesClipped, 0u);
  }
}

// ---------------------------------------------------------------------------------------------
// Far outside the viewport.

// Pixel position of a stored vertex (identity-like view), long double.
struct LPoint {
  long double x = 0, y = 0;
};
LPoint storedPixel(const Mesh& m, uint32_t v, int width, int height) {
  const long double x = m.positions[3 * v], y = m.positions[3 * v + 1], w = -(long double)m.positions[3 * v + 2];
  return {(x / w + 1) * 0.5L * width, (1 - y / w) * 0.5L * height};
}
// Signed distance of p from the line a -> b, pixels (positive on the left in y-down pixels).
long double lineDistance(LPoint a, LPoint b, LPoint p) {
  const long double ex = b.x - a.x, ey = b.y - a.y;
  return (ex * (p.y - a.y) - ey * (p.x - a.x)) / std::hypot(ex, ey);
}

// Margin for edges cut by the guard band: each clipped vertex is snapped (up to 0.71 grid step
// off the true edge), so centres closer than one grid step are not judged.
constexpr long double CLIP_MARGIN_PX = 1.0L / SUB;

// Random triangles with vertices about a million pixels away (random directions, w from 1e-3 to
// 10): entirely outside, or partly overlapping the viewport through their size. Per pixel
// against the stored geometry in long double; nothing counted twice, stats add up.
TEST(GuardBandOverflow, TrianglesAMillionPixelsAway) {
  constexpr int W = 64, H = 48;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0, outside = 0, partial = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // A third on one side of the viewport, a third in random directions (some around it), a
    // third with an edge through a random point of the viewport (partly overlapping it).
    Mesh m;
    const double base = 2 * std::numbers::pi * unit(rng);
    const double spread = trial % 3 == 0 ? 0.3 : 2 * std::numbers::pi;
    double px[3], py[3];
    for (int k = 0; k < 3; ++k) {
      const double a = base + spread * unit(rng), r = 5e5 + 1e6 * unit(rng);
      px[k] = W / 2.0 + r * std::cos(a), py[k] = H / 2.0 + r * std::sin(a);
    }
    if (trial % 3 == 2) {
      const double qx = W * unit(rng), qy = H * unit(rng), r = 5e5 + 1e6 * unit(rng);
      px[1] = qx - (px[0] - qx) * r / std::hypot(px[0] - qx, py[0] - qy);
      py[1] = qy - (py[0] - qy) * r / std::hypot(px[0] - qx, py[0] - qy);
    }
    for (int k = 0; k < 3; ++k) addPixelVertex(m, px[k], py[k], std::pow(10.0, -3 + 4 * unit(rng)), W, H);
    m.addTriangle(0, 1, 2);
    Stats stats;
    const Target t = render(m, W, H, &stats, 1e-4f);
    const LPoint v[3] = {storedPixel(m, 0, W, H), storedPixel(m, 1, W, H), storedPixel(m, 2, W, H)};
    const long double orient = lineDistance(v[0], v[1], v[2]) > 0 ? 1 : -1;
    uint64_t inside = 0, outsidePixels = 0;
    int wrong = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const LPoint p{i + 0.5L, j + 0.5L};
        long double d = INFINITY;
        for (int k = 0; k < 3; ++k) d = std::min(d, orient * lineDistance(v[k], v[(k + 1) % 3], p));
        const uint32_t got = t.count[size_t(j) * W + i];
        ASSERT_LE(got, 1u) << "trial " << trial;
        if (d > CLIP_MARGIN_PX) wrong += got != 1, ++inside;
        if (d < -CLIP_MARGIN_PX) wrong += got != 0, ++outsidePixels;
      }
    EXPECT_EQ(wrong, 0) << "trial " << trial;
    partial += inside > 0 && outsidePixels > 0;
    expectSaneStats(stats, 1, t, "trial " + std::to_string(trial));
    if (inside > 0) {
      ++overlapping;
      EXPECT_EQ(stats.trianglesClipped, 1u) << "trial " << trial;
    }
    if (totalCount(t) == 0) ++outside;
  }
  EXPECT_GT(overlapping, 80);
  EXPECT_GT(partial, 60);
  EXPECT_GT(outside, 80);
}

// Fans of huge triangles: the hub a million pixels away, the rim beyond the viewport on the other
// side, so the shared spokes cross the viewport cut by the guard band at both ends. Inside the
// union every centre counts once, also right on the shared spokes; only the two outer spokes
// (the union's boundary) get the clipping margin.
TEST(GuardBandOverflow, HugeFansWithSharedEdgesAcrossTheViewport) {
  constexpr int W = 80, H = 64;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const double a = 2 * std::numbers::pi * unit(rng), r = 1e6 * (0.5 + unit(rng));
    const double hx = W / 2.0 + r * std::cos(a), hy = H / 2.0 + r * std::sin(a);
    // Spokes through random points near the viewport, sorted by angle around the hub.
    std::vector<std::pair<double, double>> through;
    for (int k = 0; k < 14; ++k) through.push_back({-40 + (W + 80) * unit(rng), -40 + (H + 80) * unit(rng)});
    // Angle around the hub from its direction to the viewport centre (no wrap-around there).
    const double cx = W / 2.0 - hx, cy = H / 2.0 - hy;
    auto angle = [&](std::pair<double, double> p) {
      const double dx = p.first - hx, dy = p.second - hy;
      return std::atan2(cx * dy - cy * dx, cx * dx + cy * dy);
    };
    std::sort(through.begin(), through.end(), [&](auto p, auto q) { return angle(p) < angle(q); });
    Mesh m;
    auto drawW = [&] { return 0.1 + 3.9 * unit(rng); };
    const uint32_t hub = addPixelVertex(m, hx, hy, drawW(), W, H);
    for (const auto& [x, y] : through) addPixelVertex(m, 2 * x - hx, 2 * y - hy, drawW(), W, H);
    for (uint32_t k = 1; k + 1 < uint32_t(through.size()) + 1; ++k) {
      if (rng() & 1)
        m.addTriangle(hub, k, k + 1);
      else
        m.addTriangle(hub, k + 1, k);
    }
    Stats stats;
    const Target t = render(m, W, H, &stats);
    // The union: the polygon hub, rim 1 .. rim n; judged by the distance to its boundary.
    const uint32_t n = uint32_t(through.size());
    std::vector<LPoint> poly{storedPixel(m, hub, W, H)};
    for (uint32_t k = 1; k <= n; ++k) poly.push_back(storedPixel(m, k, W, H));
    int wrong = 0, inside = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const LPoint p{i + 0.5L, j + 0.5L};
        long double d = INFINITY;  // distance to the union's boundary lines
        bool in = false;
        for (size_t k = 0; k < poly.size(); ++k)
          d = std::min(d, std::fabs(lineDistance(poly[k], poly[(k + 1) % poly.size()], p)));
        // Even-odd crossing test in long double.
        for (size_t k = 0; k < poly.size(); ++k) {
          const LPoint u = poly[k], v = poly[(k + 1) % poly.size()];
          if ((u.y > p.y) != (v.y > p.y) && p.x < u.x + (p.y - u.y) * (v.x - u.x) / (v.y - u.y)) in = !in;
        }
        const uint32_t got = t.count[size_t(j) * W + i];
        ASSERT_LE(got, 1u) << "trial " << trial << " pixel " << i << "," << j;
        inside += in;
        if (d > CLIP_MARGIN_PX) wrong += got != (in ? 1u : 0u);
      }
    EXPECT_EQ(wrong, 0) << "trial " << trial;
    EXPECT_GT(inside, 0) << "trial " << trial;
    expectSaneStats(stats, n - 1, t, "fan " + std::to_string(trial));
    EXPECT_GT(stats.trianglesClipped, 0u);
  }
}

// ---------------------------------------------------------------------------------------------
// Behind the eye.

// Whether segment p0 p1 misses the box |x| <= hx, |y| <= hy (Liang-Barsky).
bool segmentMissesBox(LPoint p0, LPoint p1, long double hx, long double hy) {
  long double t0 = 0, t1 = 1;
  const long double dx = p1.x - p0.x, dy = p1.y - p0.y;
  const long double p[4] = {-dx, dx, -dy, dy}, q[4] = {p0.x + hx, hx - p0.x, p0.y + hy, hy - p0.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return true;
      continue;
    }
    const long double r = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return true;
  }
  return false;
}

// A rim star-shaped around the viewport centre, closed by an inner fan (hub at the centre, in
// front) and an outer fan whose hub is straight behind the eye at w = -c, c from 1e-6 to 1e6:
// every outer triangle crosses w = 0 and is cut by the near plane (n = 1e-9, so the cut lies
// min(c, w) / n rim radii out, beyond the viewport: checked) and by the guard band. Exact
// reference: the outer fan covers the outside of the rim, both fans every pixel once. Rims of
// grid vertices out to the guard band, in MAX_VIEWPORT_PX-long viewports; Lit mode too (depth
// finite and positive, an id at every pixel).
TEST(GuardBandOverflow, VerticesBehindTheEye) {
  constexpr float NEAR = 1e-9f;
  int cases = 0, withOutside = 0;
  for (int shape = 0; shape < 3; ++shape) {
    const int W = shape == 0 ? 256 : shape == 1 ? MAX_VIEWPORT_PX : 8;
    const int H = shape == 0 ? 128 : shape == 1 ? 8 : MAX_VIEWPORT_PX;
    const std::vector<double> hubs = shape == 0 ? std::vector<double>{1e-6, 1e-3, 1.0, 1e3, 1e6}
                                                : std::vector<double>{1e-6, 1.0, 1e6};
    for (double c : hubs) {
      std::mt19937 rng(uint32_t(shape * 10 + cases));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      // Rim radii per axis: from inside the viewport to the guard band.
      const double rx = std::min(30000.0, W * (0.1 + 0.8 * unit(rng))), ry = std::min(30000.0, H * (0.1 + 0.8 * unit(rng)));
      const IPoint centre{int64_t(W) * SUB / 2, int64_t(H) * SUB / 2};
      Loop rim;
      for (;;) {
        rim.clear();
        const int k = 5 + int(unit(rng) * 40);
        for (int i = 0; i < k; ++i) {
          const double a = 2 * std::numbers::pi * (i + 0.1 + 0.8 * unit(rng)) / k, s = 0.3 + 0.7 * unit(rng);
          rim.push_back({centre.x + std::llround(rx * s * std::cos(a) * SUB), centre.y + std::llround(ry * s * std::sin(a) * SUB)});
        }
        bool star = true;
        for (int i = 0; i < k; ++i) star &= cross(centre, rim[i], rim[(i + 1) % k]) > 0;
        if (star) break;
      }
      const uint32_t k = uint32_t(rim.size());
      Mesh m;
      for (const IPoint& p : rim) addExactVertex(m, p, W, H, rng);
      const uint32_t front = addExactVertex(m, centre, W, H, rng);
      const uint32_t behind = m.addVertex(0.0, 0.0, c);  // eye (0, 0, c): clip w = -c
      Mesh outer = m, both = m;
      for (uint32_t i = 0; i < k; ++i) outer.addTriangle(behind, i, (i + 1) % k);
      for (uint32_t i = 0; i < k; ++i) {
        const uint32_t j = (i + 1) % k;
        const bool flip = rng() & 1;
        both.addTriangle(behind, flip ? j : i, flip ? i : j);
        both.addTriangle(front, flip ? i : j, flip ? j : i);
      }
      // Construction check: the near cut of every outer triangle misses the viewport.
      bool cutsMiss = true;
      const long double hubW = -c;
      for (uint32_t i = 0; i < k; ++i) {
        LPoint cut[2];
        for (int e = 0; e < 2; ++e) {
          const uint32_t v = (i + e) % k;
          const long double x = m.positions[3 * v], y = m.positions[3 * v + 1], w = -(long double)m.positions[3 * v + 2];
          const long double s = (w - NEAR) / (w - hubW);
          const long double cx = x * (1 - s), cy = y * (1 - s), cw = w + (hubW - w) * s;
          cut[e] = {cx / cw * W / 2, cy / cw * H / 2};  // pixels from the centre
        }
        cutsMiss &= segmentMissesBox(cut[0], cut[1], W / 2.0L + 2, H / 2.0L + 2);
      }
      const std::string what = "viewport " + std::to_string(W) + "x" + std::to_string(H) + " hub w " + std::to_string(-c);
      ASSERT_TRUE(cutsMiss) << what << ": the construction, not the rasterizer";

      const Loop box{{-SUB, -SUB}, {(W + 1) * SUB, -SUB}, {(W + 1) * SUB, (H + 1) * SUB}, {-SUB, (H + 1) * SUB}};
      Stats stats;
      Target t = render(outer, W, H, &stats, NEAR);
      const Mismatch mm = compareUnion(t, {rim, box});
      EXPECT_EQ(mm.wrong, 0u) << what << " outer fan" << mm.first;
      withOutside += mm.covered > 0;
      expectSaneStats(stats, k, t, what);
      EXPECT_EQ(stats.trianglesClipped + stats.trianglesOutside, k) << what;

      Stats bothStats;
      t = render(both, W, H, &bothStats, NEAR);
      uint64_t notOnce = 0;
      for (uint32_t v : t.count) notOnce += v != 1;
      EXPECT_EQ(notOnce, 0u) << what << " both fans";
      expectSaneStats(bothStats, 2 * k, t, what);

      if (shape == 0 || c == 1.0) {
        const Target lit = render(both, W, H, nullptr, NEAR, ShadingMode::Lit);
        uint64_t bad = 0;
        for (size_t p = 0; p < lit.depth.size(); ++p)
          bad += !(std::isfinite(lit.depth[p]) && lit.depth[p] > 0.0f && lit.depth[p] <= 1.0f) ||
                 lit.id[p] >= 2 * k;
        EXPECT_EQ(bad, 0u) << what << " lit";
      }
      ++cases;
    }
  }
  EXPECT_EQ(cases, 11);
  EXPECT_GT(withOutside, 7);  // cases whose rim leaves some of the viewport to the outer fan
}

// Triangles entirely behind the eye draw nothing; vertices on the eye plane (w = 0, +-0) or at
// w = -1e-30 next to ones in front draw at most once per pixel and never produce NaN depths.
TEST(GuardBandOverflow, TrianglesBehindAndOnTheEyePlane) {
  constexpr int W = 64, H = 64;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Mesh m;
    const bool allBehind = trial % 4 == 0;
    for (int k = 0; k < 3; ++k) {
      double w;
      if (allBehind)
        w = -std::pow(10.0, 6 * unit(rng));
      else if (k == 0)
        w = trial % 4 == 1 ? 0.0 : trial % 4 == 2 ? -0.0 : -1e-30;
      else
        w = std::pow(10.0, 2 * unit(rng));
      m.addVertex(unit(rng) * 3, unit(rng) * 3, -w);
    }
    m.addTriangle(0, 1, 2);
    for (ShadingMode mode : {ShadingMode::CoverageCount, ShadingMode::Lit}) {
      Stats stats;
      const Target t = render(m, W, H, &stats, 1e-3f, mode);
      const std::string what = "trial " + std::to_string(trial);
      expectSaneStats(stats, 1, t, what);
      if (mode == ShadingMode::CoverageCount) {
        for (uint32_t v : t.count) ASSERT_LE(v, 1u) << what;
        if (allBehind) {
          EXPECT_EQ(totalCount(t), 0u) << what;
          EXPECT_EQ(stats.trianglesOutside, 1u) << what;
        }
      } else {
        for (float d : t.depth) ASSERT_TRUE(std::isfinite(d) && d >= 0.0f && d <= 1.0f) << what;
      }
    }
  }
}

}  // namespace
}  // namespace rastertest
