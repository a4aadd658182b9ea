// Watertightness and exact coverage: fans, jittered grids, random triangles, near-clipped meshes,
// counted in the additive coverage buffer against exact integer references.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

constexpr float NEAR_PLANE = 0.05f;

// A vertex of a test mesh: its intended snapped position (sub-pixels) and its clip w.
struct GridVertex {
  IPoint snapped;
  double w = 1;
};

// A random offset below 0.3 sub-pixel, so the spec's snapping of the vertex is known exactly.
double jitter(std::mt19937& rng) { return std::uniform_real_distribution<double>(-0.3, 0.3)(rng); }

// Builds the mesh of vertices placed (through the identity-like view) on their snapped positions.
Mesh buildMesh(const std::vector<GridVertex>& vertices, const std::vector<uint32_t>& indices,
               int width, int height, std::mt19937& rng) {
  Mesh m;
  for (const GridVertex& v : vertices)
    addPixelVertex(m, (double(v.snapped.x) + jitter(rng)) / SUB,
                   (double(v.snapped.y) + jitter(rng)) / SUB, v.w, width, height);
  m.indices = indices;
  return m;
}

Target renderCoverage(const Mesh& mesh, int width, int height, Stats* stats = nullptr) {
  const View view = makeView(width, height, ShadingMode::CoverageCount, identityLikeClipFromEye(NEAR_PLANE));
  const DrawItem draw = mesh.draw();
  Target target;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), target, stats);
  return target;
}

// Compares the count buffer with the union polygon pixel by pixel (exact), and the total with
// the polygon's area.
void expectUnionCoverage(const Target& target, const std::vector<IPoint>& outline, const char* what) {
  uint64_t expectedTotal = 0;
  int wrong = 0, overdrawn = 0, holes = 0;
  for (int j = 0; j < target.height; ++j)
    for (int i = 0; i < target.width; ++i) {
      const bool inside = polygonCovers(outline, pixelCentre(i, j));
      const uint32_t got = target.count[size_t(j) * target.width + i];
      expectedTotal += inside;
      overdrawn += got > 1;
      holes += inside && got == 0;
      wrong += got != (inside ? 1u : 0u);
    }
  EXPECT_EQ(overdrawn, 0) << what;
  EXPECT_EQ(holes, 0) << what;
  EXPECT_EQ(wrong, 0) << what;
  EXPECT_EQ(totalCount(target), expectedTotal) << what;
  std::vector<std::pair<double, double>> poly;
  for (const IPoint& p : outline) poly.emplace_back(double(p.x) / SUB, double(p.y) / SUB);
  EXPECT_NEAR(double(totalCount(target)), shoelaceArea(poly), perimeter(poly) + 4.0) << what;
}

// A snapped point not on a pixel centre in both coordinates (outline vertices must not be).
IPoint offCentre(IPoint p) {
  if (p.x % SUB == SUB / 2 && p.y % SUB == SUB / 2) p.x += 1;
  return p;
}

struct FanCase {
  const char* name;
  bool centreOnPixel;   // fan centre exactly on a pixel centre
  bool spokesOnPixels;  // rim points chosen so spokes run along pixel-centre rows/columns/diagonals
  bool reversed;        // clockwise instead of counter-clockwise
};

void runFan(const FanCase& fc, uint32_t seed) {
  constexpr int W = 160, H = 144, SPOKES = 72;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> wDist(0.1, 4.0);
  IPoint centre{int64_t(80.3 * SUB) + int64_t(unit(rng) * SUB), int64_t(70.6 * SUB) + int64_t(unit(rng) * SUB)};
  if (fc.centreOnPixel) centre = pixelCentre(80, 71);
  std::vector<GridVertex> vertices{{centre, wDist(rng)}};
  std::vector<IPoint> outline;
  for (int k = 0; k < SPOKES; ++k) {
    IPoint rim;
    if (fc.spokesOnPixels && k % 9 == 0) {
      // Every 45 degrees (72 spokes of 5 degrees) a spoke along an axis or a diagonal: from a
      // centre on a pixel centre it runs through pixel centres; the rim point ends half a step
      // further, on a pixel edge or corner.
      static const int dirs[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
      const int d = k / 9;
      const int64_t steps = 20 + int64_t(unit(rng) * 30);
      rim = IPoint{centre.x + dirs[d][0] * (2 * steps + 1) * SUB / 2,
                   centre.y + dirs[d][1] * (2 * steps + 1) * SUB / 2};
    } else {
      const double radius = 25 + 40 * unit(rng);
      const double a = 2 * std::numbers::pi * (k + (fc.spokesOnPixels ? 0.1 + 0.8 * unit(rng) : 0.8 * unit(rng))) / SPOKES;
      rim = IPoint{centre.x + int64_t(std::lround(radius * std::cos(a) * SUB)),
                   centre.y + int64_t(std::lround(radius * std::sin(a) * SUB))};
    }
    rim = offCentre(rim);
    vertices.push_back({rim, wDist(rng)});
    outline.push_back(rim);
  }
  std::vector<uint32_t> indices;
  for (int k = 0; k < SPOKES; ++k) {
    const uint32_t a = 1 + k, b = 1 + (k + 1) % SPOKES;
    if (fc.reversed) {
      indices.insert(indices.end(), {0, b, a});
    } else {
      indices.insert(indices.end(), {0, a, b});
    }
  }
  const Target t = renderCoverage(buildMesh(vertices, indices, W, H, rng), W, H);
  expectUnionCoverage(t, outline, fc.name);
}

TEST(Watertight, FanRoundRandomSubpixelCentre) {
  for (uint32_t seed = 1; seed <= 6; ++seed) runFan({"fan random centre", false, false, false}, seed);
}

TEST(Watertight, FanRoundRandomSubpixelCentreClockwise) {
  for (uint32_t seed = 11; seed <= 16; ++seed) runFan({"fan random centre cw", false, false, true}, seed);
}

TEST(Watertight, FanCentredOnPixelCentreWithSpokesThroughCentres) {
  for (uint32_t seed = 21; seed <= 26; ++seed) {
    runFan({"fan on pixel centre", true, true, false}, seed);
    runFan({"fan on pixel centre cw", true, true, true}, seed);
  }
}

// The fan centre on a pixel centre is covered exactly once, by one of the 72 triangles.
TEST(Watertight, FanCentrePixelCoveredOnce) {
  constexpr int W = 64, H = 64, SPOKES = 64;
  std::mt19937 rng(5);
  const IPoint centre = pixelCentre(31, 30);
  std::vector<GridVertex> vertices{{centre, 1.7}};
  std::vector<uint32_t> indices;
  for (int k = 0; k < SPOKES; ++k) {
    const double a = 2 * std::numbers::pi * k / SPOKES;  // includes exact axis directions
    vertices.push_back({offCentre(IPoint{centre.x + int64_t(std::lround(20.25 * std::cos(a) * SUB)),
                                         centre.y + int64_t(std::lround(20.25 * std::sin(a) * SUB))}),
                        0.5 + k * 0.05});
    indices.insert(indices.end(), {0u, uint32_t(1 + k), uint32_t(1 + (k + 1) % SPOKES)});
  }
  const Target t = renderCoverage(buildMesh(vertices, indices, W, H, rng), W, H);
  EXPECT_EQ(t.count[30 * W + 31], 1u);
  for (int j = 26; j <= 34; ++j)
    for (int i = 27; i <= 35; ++i) EXPECT_EQ(t.count[size_t(j) * W + i], 1u) << i << "," << j;
}

// Jittered quad grids with random diagonals and per-vertex w in [0.1, 4]: the union is the
// outer ring of the grid.
TEST(Watertight, JitteredGridMeshesWithRandomW) {
  constexpr int W = 200, H = 180;
  for (uint32_t seed = 100; seed < 106; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int nx = 9 + int(seed % 4), ny = 8 + int(seed % 3);
    const double cell = 14.0, x0 = 12.3, y0 = 9.7;
    std::vector<GridVertex> vertices;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const double jx = (unit(rng) - 0.5) * 0.7 * cell, jy = (unit(rng) - 0.5) * 0.7 * cell;
        const IPoint p{int64_t(std::lround((x0 + i * cell + jx) * SUB)),
                       int64_t(std::lround((y0 + j * cell + jy) * SUB))};
        vertices.push_back({offCentre(p), 0.1 + 3.9 * unit(rng)});
      }
    auto at = [&](int i, int j) { return uint32_t(j * (nx + 1) + i); };
    std::vector<uint32_t> indices;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        if (unit(rng) < 0.5)
          indices.insert(indices.end(), {a, b, c, a, c, d});
        else
          indices.insert(indices.end(), {a, b, d, b, c, d});
        if (seed % 2)  // the other winding for half the grids
          std::swap(indices[indices.size() - 1], indices[indices.size() - 2]),
              std::swap(indices[indices.size() - 4], indices[indices.size() - 5]);
      }
    std::vector<IPoint> outline;
    for (int i = 0; i < nx; ++i) outline.push_back(vertices[at(i, 0)].snapped);
    for (int j = 0; j < ny; ++j) outline.push_back(vertices[at(nx, j)].snapped);
    for (int i = nx; i > 0; --i) outline.push_back(vertices[at(i, ny)].snapped);
    for (int j = ny; j > 0; --j) outline.push_back(vertices[at(0, j)].snapped);
    const Target t = renderCoverage(buildMesh(vertices, indices, W, H, rng), W, H);
    expectUnionCoverage(t, outline, "jittered grid");
  }
}

// A grid whose vertices sit exactly on pixel centres and pixel corners: every shared edge runs
// through pixel centres.
TEST(Watertight, GridOnPixelCentres) {
  constexpr int W = 96, H = 96;
  std::mt19937 rng(7);
  std::vector<GridVertex> vertices;
  const int n = 8;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      IPoint p = pixelCentre(10 + 9 * i, 12 + 8 * j);
      const bool border = i == 0 || j == 0 || i == n || j == n;
      if (border) p.x -= SUB / 2;  // outline vertices off centres
      vertices.push_back({p, 0.25 + 0.4 * ((i * 7 + j * 3) % 9)});
    }
  auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  std::vector<uint32_t> indices;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2)
        indices.insert(indices.end(), {a, b, c, a, c, d});
      else
        indices.insert(indices.end(), {a, d, b, b, d, c});
    }
  std::vector<IPoint> outline;
  for (int i = 0; i < n; ++i) outline.push_back(vertices[at(i, 0)].snapped);
  for (int j = 0; j < n; ++j) outline.push_back(vertices[at(n, j)].snapped);
  for (int i = n; i > 0; --i) outline.push_back(vertices[at(i, n)].snapped);
  for (int j = n; j > 0; --j) outline.push_back(vertices[at(0, j)].snapped);
  const Target t = renderCoverage(buildMesh(vertices, indices, W, H, rng), W, H);
  expectUnionCoverage(t, outline, "grid on centres");
}

// Random single triangles, including slivers and sub-pixel ones: the covered pixels are exactly
// those the top-left rule gives (dEQP STRICT: no missing FULL, no drawn NONE pixel).
TEST(Watertight, RandomTrianglesMatchTopLeftRuleExactly) {
  constexpr int W = 48, H = 40;
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int64_t> coordX(-4 * SUB, (W + 4) * SUB), coordY(-4 * SUB, (H + 4) * SUB);
  std::uniform_real_distribution<double> wDist(0.1, 4.0), unit(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    IPoint v[3];
    for (IPoint& p : v) p = IPoint{coordX(rng), coordY(rng)};
    if (trial % 4 == 1) {  // sliver: third vertex near the first edge
      const double t = unit(rng);
      v[2] = IPoint{v[0].x + int64_t(t * double(v[1].x - v[0].x)) + int64_t(unit(rng) * 3),
                    v[0].y + int64_t(t * double(v[1].y - v[0].y))};
    } else if (trial % 4 == 2) {  // small: within a few pixels
      for (int k = 1; k < 3; ++k)
        v[k] = IPoint{v[0].x + int64_t((unit(rng) - 0.5) * 3 * SUB), v[0].y + int64_t((unit(rng) - 0.5) * 3 * SUB)};
    } else if (trial % 4 == 3) {  // vertices on pixel centres and edges through them
      for (IPoint& p : v) p = pixelCentre(int(coordX(rng) / SUB), int(coordY(rng) / SUB));
    }
    std::vector<GridVertex> vertices{{v[0], wDist(rng)}, {v[1], wDist(rng)}, {v[2], wDist(rng)}};
    const Target t = renderCoverage(buildMesh(vertices, {0, 1, 2}, W, H, rng), W, H);
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const uint32_t expected = triangleCovers(v[0], v[1], v[2], pixelCentre(i, j)) ? 1 : 0;
        ASSERT_EQ(t.count[size_t(j) * W + i], expected)
            << "trial " << trial << " pixel " << i << "," << j;
        compared += expected;
      }
  }
  EXPECT_GT(compared, 10000);
}

// A grid mesh on a tilted plane that crosses the near plane (some vertices behind the eye,
// w < 0) and reaches far beyond the guard band: no pixel twice, none missed. The visible region
// is the part of the plane beyond the near plane, classified per pixel centre by a double ray
// cast; centres within 0.02 px of its boundary are not judged (clip vertices are computed, not
// chosen on the grid).
TEST(Watertight, NearClippedGridMesh) {
  constexpr int W = 160, H = 120;
  const Frustum f{-0.07, 0.05, -0.03, 0.06, 0.05};
  for (int variant = 0; variant < 4; ++variant) {
    // Plane through `origin` spanned by u, v; the mesh covers origin + s u + t v, s, t in [0, 1].
    // The plane z = -n + k y + m x faces the eye; its part above the line k y + m x = 0 is
    // nearer than the near plane (and behind the eye beyond y = n / k). The grid is dense where
    // the plane is visible (y in [-0.05, 0], |x| < 0.1), with outer columns at x = +-50 m; its row y = -0.001 lies just beyond
    // the near plane, where x/w is huge (66000 px off-centre, past the guard band).
    const double k = 0.6, slopeX = 0.002 * (variant - 1.5);
    std::vector<double> xs{-50.0};
    const int inner = 20 + 3 * variant;
    for (int i = 0; i <= inner; ++i) xs.push_back(-0.12 + 0.21 * i / inner + 0.001 * variant);
    xs.push_back(50.0);
    std::vector<double> ys;
    for (int j = 0; j <= 20; ++j) ys.push_back(-0.001 + (j - 15) * (0.004 + 0.0002 * variant));
    ys.push_back(0.3);
    Mesh m;
    for (double y : ys)
      for (double x : xs) m.addVertex(x, y, -f.n + k * y + slopeX * x);
    const int nx = int(xs.size()) - 1, ny = int(ys.size()) - 1;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const uint32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        if ((i * 3 + j + variant) % 2)
          m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        else
          m.indices.insert(m.indices.end(), {a, b, d, b, c, d});
      }
    const D3 origin{xs.front(), ys.front(), -f.n + k * ys.front() + slopeX * xs.front()};
    const D3 u{xs.back() - xs.front(), 0.0, slopeX * (xs.back() - xs.front())};
    const D3 v{0.0, ys.back() - ys.front(), k * (ys.back() - ys.front())};
    const View view = makeView(W, H, ShadingMode::CoverageCount, f.clipFromEye());
    const DrawItem draw = m.draw();
    Target t;
    Stats stats;
    Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), t, &stats);
    EXPECT_GT(stats.trianglesClipped, 0u);
    int behindEye = 0, beyondGuard = 0;
    for (size_t k = 0; k < m.positions.size(); k += 3) {
      const D3 p{m.positions[k], m.positions[k + 1], m.positions[k + 2]};
      if (p.z >= 0) {
        ++behindEye;
        continue;
      }
      double px, py;
      projectToPixel(f, W, H, p, px, py);
      beyondGuard += std::fabs(px - W / 2.0) > GUARD_BAND_PX || std::fabs(py - H / 2.0) > GUARD_BAND_PX;
    }
    EXPECT_GT(behindEye, 0) << "variant " << variant;
    EXPECT_GT(beyondGuard, 0) << "variant " << variant;

    const D3 normal = cross(u, v);
    auto classify = [&](double px, double py) {
      const D3 dir = rayThroughPixel(f, W, H, px, py);
      const double denom = dot(normal, dir);
      if (denom == 0) return false;
      const double s = dot(normal, origin) / denom;
      if (s <= 0) return false;
      const D3 hit = dir * s;
      if (-hit.z < f.n) return false;
      // Plane coordinates of the hit.
      const D3 r = hit - origin;
      const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), ru = dot(r, u), rv = dot(r, v);
      const double det = uu * vv - uv * uv;
      const double a = (ru * vv - rv * uv) / det, b = (rv * uu - ru * uv) / det;
      return a >= 0 && a <= 1 && b >= 0 && b <= 1;
    };
    const double d = 0.03;  // lines closer than d / sqrt(2) separate the centre from a probe
    int judged = 0, overdrawn = 0, wrong = 0, inside = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const uint32_t got = t.count[size_t(j) * W + i];
        overdrawn += got > 1;
        const double cx = i + 0.5, cy = j + 0.5;
        const bool c = classify(cx, cy);
        if (classify(cx + d, cy) != c || classify(cx - d, cy) != c || classify(cx, cy + d) != c ||
            classify(cx, cy - d) != c)
          continue;
        ++judged;
        inside += c;
        wrong += got != (c ? 1u : 0u);
      }
    EXPECT_EQ(overdrawn, 0) << "variant " << variant;
    EXPECT_EQ(wrong, 0) << "variant " << variant;
    EXPECT_GT(inside, W * H / 10) << "variant " << variant;
    EXPECT_GT(judged, W * H * 9 / 10) << "variant " << variant;
  }
}

}  // namespace
}  // namespace rastertest
