// Clipping: near-plane crossings against an analytic clip in double, triangles behind the near
// plane, guard-band triangles (1e6 px vertices, tiny w) and an eye 1e-5 m from a wall.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

using Poly2 = std::vector<std::pair<double, double>>;

// Sutherland-Hodgman of a pixel-space polygon against the viewport rectangle.
Poly2 clipToRect(Poly2 poly, double width, double height) {
  auto clipEdge = [](const Poly2& in, auto inside, auto cut) {
    Poly2 out;
    for (size_t i = 0; i < in.size(); ++i) {
      const auto a = in[i], b = in[(i + 1) % in.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(cut(a, b));
    }
    return out;
  };
  auto cutX = [](double x) {
    return [x](std::pair<double, double> a, std::pair<double, double> b) {
      const double t = (x - a.first) / (b.first - a.first);
      return std::pair<double, double>{x, a.second + t * (b.second - a.second)};
    };
  };
  auto cutY = [](double y) {
    return [y](std::pair<double, double> a, std::pair<double, double> b) {
      const double t = (y - a.second) / (b.second - a.second);
      return std::pair<double, double>{a.first + t * (b.first - a.first), y};
    };
  };
  poly = clipEdge(poly, [](auto p) { return p.first >= 0; }, cutX(0));
  poly = clipEdge(poly, [&](auto p) { return p.first <= width; }, cutX(width));
  poly = clipEdge(poly, [](auto p) { return p.second >= 0; }, cutY(0));
  poly = clipEdge(poly, [&](auto p) { return p.second <= height; }, cutY(height));
  return poly;
}

Target render(const View& view, const Mesh& mesh, Stats* stats = nullptr) {
  const DrawItem draw = mesh.draw();
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), t, stats);
  return t;
}

// Eye-frame triangles with one or two vertices nearer than the near plane (some behind the eye):
// the covered pixels are those of the analytically clipped polygon (pixels whose centre is
// within 0.02 px of its boundary are not judged), and the count is close to its area.
TEST(Clip, NearCrossingTrianglesMatchAnalyticClip) {
  constexpr int W = 120, H = 96;
  const Frustum f{-0.06, 0.04, -0.03, 0.05, 0.05};
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int trials = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<D3> tri(3);
    const int nearCount = 1 + trial % 2;
    for (int k = 0; k < 3; ++k) {
      const bool nearer = k < nearCount;
      const double z = nearer ? (trial % 3 == 0 ? 0.5 * unit(rng) : -f.n * unit(rng))  // behind eye or before near
                              : -f.n - 0.02 - 3 * unit(rng);
      const double depth = std::max(-z, f.n);
      tri[k] = D3{(unit(rng) - 0.55) * 2.5 * depth, (unit(rng) - 0.45) * 2.0 * depth, z};
    }
    const std::vector<D3> clipped = clipNear(tri, f.n);
    Poly2 poly;
    for (const D3& p : clipped) {
      double px, py;
      projectToPixel(f, W, H, p, px, py);
      poly.emplace_back(px, py);
    }
    Mesh m;
    for (const D3& p : tri) m.addVertex(p);
    m.addTriangle(0, 1, 2);
    Stats stats;
    const Target t = render(makeView(W, H, ShadingMode::CoverageCount, f.clipFromEye()), m, &stats);
    EXPECT_EQ(stats.trianglesClipped + stats.trianglesOutside, 1u);
    int wrong = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const double d = poly.size() >= 3 ? signedDistanceToPolygon(poly, i + 0.5, j + 0.5) : -1.0;
        const uint32_t got = t.count[size_t(j) * W + i];
        EXPECT_LE(got, 1u);
        if (d > 0.02) wrong += got != 1;
        if (d < -0.02) wrong += got != 0;
      }
    EXPECT_EQ(wrong, 0) << "trial " << trial;
    const Poly2 visible = poly.size() >= 3 ? clipToRect(poly, W, H) : Poly2{};
    if (visible.size() >= 3) {
      EXPECT_NEAR(double(totalCount(t)), shoelaceArea(visible), perimeter(visible) + 4.0) << "trial " << trial;
      trials += shoelaceArea(visible) > 50;
    } else {
      EXPECT_EQ(totalCount(t), 0u);
    }
  }
  EXPECT_GT(trials, 20);  // most trials leave a sizeable visible piece
}

TEST(Clip, TrianglesEntirelyNearerThanNearPlaneAreDropped) {
  constexpr int W = 64, H = 64;
  const Frustum f{-0.05, 0.05, -0.05, 0.05, 0.1};
  const std::vector<std::vector<D3>> cases = {
      {{-0.05, -0.05, -0.09}, {0.05, -0.05, -0.09}, {0.0, 0.05, -0.05}},  // between eye and near
      {{-1, -1, 0.5}, {1, -1, 0.5}, {0, 1, 0.5}},                         // behind the eye
      {{-1, -1, 0.5}, {1, -1, -0.05}, {0, 1, -0.0999}},                   // mixed, all nearer than n
  };
  for (const auto& tri : cases) {
    Mesh m;
    for (const D3& p : tri) m.addVertex(p);
    m.addTriangle(0, 1, 2);
    Stats stats;
    const Target t = render(makeView(W, H, ShadingMode::CoverageCount, f.clipFromEye()), m, &stats);
    EXPECT_EQ(totalCount(t), 0u);
    EXPECT_EQ(stats.trianglesOutside, 1u);
    EXPECT_EQ(stats.trianglesRasterized, 0u);
  }
}

// Vertices a million pixels away with tiny and ordinary w: the triangle covers the whole viewport
// exactly once (Lit mode: depth n/w everywhere, no overflow in the fixed-point set-up).
TEST(Clip, GuardBandHugeTriangleCoversViewport) {
  constexpr int W = 257, H = 131;
  const float n = 1e-6f;
  for (double w : {1e-7, 1e-5, 1e-3, 1.0, 1e4}) {
    const bool visible = w >= n;  // 1e-7: the whole triangle is nearer than the near plane
    Mesh m;
    addPixelVertex(m, -1e6, -1e6, w, W, H);
    addPixelVertex(m, 3e6, -1e6, w, W, H);
    addPixelVertex(m, -1e6, 3e6, w, W, H);
    m.addTriangle(0, 1, 2);
    Stats stats;
    const Target t = render(makeView(W, H, ShadingMode::CoverageCount, identityLikeClipFromEye(n)), m, &stats);
    EXPECT_EQ(stats.trianglesClipped + stats.trianglesOutside, 1u);
    for (uint32_t c : t.count) ASSERT_EQ(c, visible ? 1u : 0u) << "w " << w;

    m.indices = {0, 2, 1};  // front face for the Lit view (CCW in NDC)
    const Target lit = render(makeView(W, H, ShadingMode::Lit, identityLikeClipFromEye(n)), m);
    for (size_t i = 0; i < lit.depth.size(); ++i) {
      if (visible) {
        ASSERT_NEAR(lit.depth[i], n / w, 1e-6 * (n / w)) << "w " << w;
        ASSERT_EQ(lit.id[i], 0u);
      } else {
        ASSERT_EQ(lit.id[i], NO_PRIMITIVE);
      }
    }
  }
}

// A huge triangle (vertices at 1e6 px) whose long edge crosses the viewport: the covered pixels
// are exactly those on the inner side of that edge (exact line test, 1/64 px margin).
TEST(Clip, GuardBandEdgeCrossesViewport) {
  constexpr int W = 200, H = 150;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    // The edge passes through (ax, ay) and (bx, by) inside the viewport, extended to 1e6 px.
    const double ax = unit(rng) * W, ay = unit(rng) * H, bx = unit(rng) * W, by = unit(rng) * H;
    const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy);
    if (len < 10) continue;
    const double s = 1e6 / len;
    const double p0x = ax - dx * s, p0y = ay - dy * s, p1x = ax + dx * s, p1y = ay + dy * s;
    // Third vertex far on the left of the edge direction.
    const double p2x = ax - dy * s, p2y = ay + dx * s;
    const double w = trial % 2 ? 1e-5 : 0.7;
    Mesh m;
    addPixelVertex(m, p0x, p0y, w, W, H);
    addPixelVertex(m, p1x, p1y, w, W, H);
    addPixelVertex(m, p2x, p2y, w * 3, W, H);
    m.addTriangle(0, 1, 2);
    const Target t = render(makeView(W, H, ShadingMode::CoverageCount, identityLikeClipFromEye(1e-6f)), m);
    // The reference line through the vertices as stored (float): 1e6 px carries ~0.05 px error.
    auto stored = [&](int k, double& px, double& py) {
      const double x = m.positions[3 * k], y = m.positions[3 * k + 1], wk = -m.positions[3 * k + 2];
      px = (x / wk + 1) * 0.5 * W;
      py = (1 - y / wk) * 0.5 * H;
    };
    double q0x, q0y, q1x, q1y;
    stored(0, q0x, q0y);
    stored(1, q1x, q1y);
    const double lx = q1x - q0x, ly = q1y - q0y, llen = std::hypot(lx, ly);
    int judged = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        // Signed distance of the centre from the line (positive on the third vertex's side).
        const double cx = i + 0.5, cy = j + 0.5;
        const double d = ((cx - q0x) * -ly + (cy - q0y) * lx) / llen;
        const double side = ((p2x - ax) * -dy + (p2y - ay) * dx) > 0 ? 1 : -1;
        const uint32_t got = t.count[size_t(j) * W + i];
        ASSERT_LE(got, 1u);
        if (std::fabs(d) < 1.0 / 64) continue;
        ++judged;
        ASSERT_EQ(got, d * side > 0 ? 1u : 0u) << "trial " << trial << " pixel " << i << "," << j << " d " << d << " side " << side;
      }
    EXPECT_GT(judged, W * H * 9 / 10);
  }
}

// An eye 1e-5 m from a 3 m x 2 m wall (off-centre), near plane d/2: the wall quad and a quad
// 1e4 m wide in the wall's plane (vertices far outside the guard band, w = 1e-5) both cover the
// whole viewport exactly once; the depth is n/d = 0.5 everywhere.
TEST(Clip, EyeMicronsFromWall) {
  constexpr int W = 320, H = 200;
  const double d = 1e-5, n = d / 2;
  const double eyeX = 0.4, eyeY = -0.3;  // eye offset from the wall centre
  // Wall from (-1.5, -1) to (1.5, 1) in the wall frame; eye frame = wall frame minus the eye.
  const double l = (-1.5 - eyeX) * n / d, r = (1.5 - eyeX) * n / d, b = (-1 - eyeY) * n / d,
               t = (1 - eyeY) * n / d;
  const Frustum f{l, r, b, t, n};
  for (double halfSize : {0.0, 5e3}) {
    Mesh m;
    const double x0 = halfSize ? -halfSize : -1.5, x1 = halfSize ? halfSize : 1.5;
    const double y0 = halfSize ? -halfSize : -1.0, y1 = halfSize ? halfSize : 1.0;
    m.addVertex(x0 - eyeX, y0 - eyeY, -d);
    m.addVertex(x1 - eyeX, y0 - eyeY, -d);
    m.addVertex(x1 - eyeX, y1 - eyeY, -d);
    m.addVertex(x0 - eyeX, y1 - eyeY, -d);
    m.indices = {0, 1, 2, 0, 2, 3};
    Stats stats;
    const Target c = render(makeView(W, H, ShadingMode::CoverageCount, f.clipFromEye()), m, &stats);
    for (uint32_t v : c.count) ASSERT_EQ(v, 1u) << "half size " << halfSize;
    if (halfSize) {
      EXPECT_EQ(stats.trianglesClipped, 2u);
    }
    DrawItem d = m.draw();
    d.firstPrimitiveId = 40;  // ids of the original (unclipped) triangles: 40 and 41
    Target lit;
    Rasterizer().render(makeView(W, H, ShadingMode::Lit, f.clipFromEye()), std::span<const DrawItem>(&d, 1), lit);
    size_t first = 0, second = 0;
    for (size_t i = 0; i < lit.depth.size(); ++i) {
      ASSERT_NEAR(lit.depth[i], 0.5, 1e-6);
      ASSERT_TRUE(lit.id[i] == 40 || lit.id[i] == 41);
      first += lit.id[i] == 40;
      second += lit.id[i] == 41;
    }
    EXPECT_GT(first, size_t(W * H / 10));
    EXPECT_GT(second, size_t(W * H / 10));
  }
}

}  // namespace
}  // namespace rastertest
