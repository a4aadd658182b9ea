// Anti-aliasing at 1, 4 and 16 samples: resolved colours against the covered-sample fraction
// (exact edge functions at samplePattern's positions) mixed in linear light, error against
// analytic area coverage falling with the sample count, depth and id of sample 0, bad counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "RasterTestUtil.h"
#include "SrgbReference.h"
#include "cavern/raster/SamplePattern.h"

namespace rastertest {
namespace {

constexpr double NEAR_PLANE = 0.1;

// A triangle given in pixel coordinates (on the 1/256 grid, so snapping keeps it exactly), each
// vertex with its own clip w, drawn unlit in one colour.
struct PixelTriangle {
  double x[3], y[3], w[3];
  Rgb colour;
  uint32_t id;

  IPoint snapped(int k) const { return IPoint{snap(x[k]), snap(y[k])}; }
  bool covers(IPoint p) const { return triangleCovers(snapped(0), snapped(1), snapped(2), p); }
  // Reversed-Z depth n/w at pixel position (px, py): 1/w is affine in screen space.
  double depthAt(double px, double py) const {
    auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
      return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    };
    const double whole = area(x[0], y[0], x[1], y[1], x[2], y[2]);
    const double l0 = area(px, py, x[1], y[1], x[2], y[2]) / whole;
    const double l1 = area(x[0], y[0], px, py, x[2], y[2]) / whole;
    const double l2 = 1.0 - l0 - l1;
    return NEAR_PLANE * (l0 / w[0] + l1 / w[1] + l2 / w[2]);
  }
};

struct Scene {
  int width, height;
  Rgb background;
  std::vector<PixelTriangle> triangles;  // not overlapping
  std::vector<Mesh> meshes;

  Target render(int samples, Stats* stats = nullptr) {
    meshes.clear();
    for (const PixelTriangle& t : triangles) {
      Mesh m;
      for (int k = 0; k < 3; ++k) addPixelVertex(m, t.x[k], t.y[k], t.w[k], width, height);
      m.indices = {0, 1, 2};
      meshes.push_back(m);
    }
    std::vector<DrawItem> draws;
    for (size_t k = 0; k < triangles.size(); ++k) {
      DrawItem d = meshes[k].draw();
      d.firstPrimitiveId = triangles[k].id;
      d.material.unlit = true;
      d.material.doubleSided = true;  // either winding
      d.material.baseColour = Vec4f(float(triangles[k].colour[0]), float(triangles[k].colour[1]),
                                    float(triangles[k].colour[2]), 1.0f);
      draws.push_back(d);
    }
    View view = makeView(width, height, ShadingMode::Lit, identityLikeClipFromEye(float(NEAR_PLANE)));
    view.clearColour = Vec4f(float(background[0]), float(background[1]), float(background[2]), 1.0f);
    view.samples = samples;
    Target t;
    Rasterizer().render(view, draws, t, stats);
    return t;
  }

  // The triangle covering a point of the sub-pixel grid, or nullptr.
  const PixelTriangle* at(IPoint p) const {
    for (const PixelTriangle& t : triangles)
      if (t.covers(p)) return &t;
    return nullptr;
  }
};

// Sample s of pixel (i, j) on the sub-pixel grid: centre plus samplePattern's offset (pixels, x
// right, y down; multiples of 1/16, exact on the grid). flipY mirrors the pattern (a wrong one).
IPoint samplePoint(int i, int j, const Vec2f& offset, bool flipY = false) {
  const IPoint c = pixelCentre(i, j);
  const double oy = flipY ? -double(offset.y) : double(offset.y);
  return IPoint{c.x + std::llround(double(offset.x) * SUB), c.y + std::llround(oy * SUB)};
}

// The resolve reference: mean over the samples of the covering triangle's colour (else the
// background), in linear light; the covered fraction of the pixel comes out as well.
Rgb resolvedReference(const Scene& scene, int samples, int i, int j, double& covered, bool flipY = false) {
  Rgb sum{0, 0, 0};
  covered = 0;
  const auto pattern = samplePattern(samples);
  for (const Vec2f& o : pattern) {
    const PixelTriangle* t = scene.at(samplePoint(i, j, o, flipY));
    covered += t != nullptr;
    for (int c = 0; c < 3; ++c) sum[c] += t ? t->colour[c] : scene.background[c];
  }
  for (int c = 0; c < 3; ++c) sum[c] /= double(pattern.size());
  covered /= double(pattern.size());
  return sum;
}

// Slanted edges of every orientation, a rectangle with edges exactly through sample positions
// (the top-left rule decides), all vertices on the 1/256 grid.
Scene edgeScene() {
  Scene s{96, 64, {0.02, 0.1, 0.6}, {}, {}};
  const Rgb fg{0.8, 0.3, 0.05};
  auto g = [](int whole, int sub) { return whole + sub / 256.0; };
  s.triangles.push_back({{g(6, 77), g(89, 200), g(20, 33)}, {g(3, 5), g(25, 130), g(61, 3)}, {1, 1, 1}, fg, 1});
  // x from 70.375 (4x sample 0 of column 70) to 85.625; y from 40.125 to 58.6875.
  const double x0 = g(70, 96), x1 = g(85, 160), y0 = g(40, 32), y1 = g(58, 176);
  s.triangles.push_back({{x0, x1, x1}, {y0, y0, y1}, {1, 1, 1}, fg, 2});
  s.triangles.push_back({{x0, x1, x0}, {y0, y1, y1}, {1, 1, 1}, fg, 3});
  return s;
}

TEST(Antialias, EdgePixelsMixCoveredSampleFractionInLinearLight) {
  Scene scene = edgeScene();
  const Target one = scene.render(1);
  for (int samples : {4, 16}) {
    const Target t = scene.render(samples);
    ASSERT_EQ(t.colour.size(), size_t(scene.width) * scene.height);
    std::set<double> fractions;
    int edge = 0, interior = 0, wrongPattern = 0, gammaWorst = 0;
    for (int j = 0; j < scene.height; ++j)
      for (int i = 0; i < scene.width; ++i) {
        const uint32_t got = t.colour[size_t(j) * scene.width + i];
        double f;
        const Rgb want = resolvedReference(scene, samples, i, j, f);
        EXPECT_LE(codeDiff(got, want), 1) << samples << " samples, pixel " << i << "," << j << " f " << f;
        EXPECT_EQ(channel(got, 3), 255);
        if (f == 1.0) {
          // Interior: what one sample per pixel gives, exactly.
          EXPECT_EQ(got, one.colour[size_t(j) * scene.width + i]) << i << "," << j;
          ++interior;
        } else if (f == 0.0) {
          EXPECT_EQ(got & 0xFFFFFFu, uint32_t(srgbByte(scene.background[0]) | srgbByte(scene.background[1]) << 8 |
                                              srgbByte(scene.background[2]) << 16));
        } else {
          ++edge;
          fractions.insert(f);
          // Sensitivity: a mirrored pattern, and mixing sRGB codes instead of linear light.
          double fm;
          wrongPattern += codeDiff(got, resolvedReference(scene, samples, i, j, fm, /*flipY=*/true)) > 1;
          for (int c = 0; c < 3; ++c) {
            const double srgbMix = f * srgbByte(scene.triangles[0].colour[c]) + (1 - f) * srgbByte(scene.background[c]);
            gammaWorst = std::max(gammaWorst, int(std::lround(std::fabs(srgbMix - channel(got, c)))));
          }
        }
      }
    EXPECT_GT(edge, 150) << samples;
    EXPECT_GT(interior, 1000) << samples;
    EXPECT_GE(fractions.size(), size_t(samples - 1)) << samples;  // every partial fraction occurs
    EXPECT_GT(wrongPattern, 20) << samples;
    EXPECT_GT(gammaWorst, 20) << samples;
  }
}

TEST(Antialias, OneSamplePerPixelIsForegroundOrBackground) {
  Scene scene = edgeScene();
  const Target t = scene.render(1);
  const Rgb fg = scene.triangles[0].colour, bg = scene.background;
  int covered = 0;
  for (int j = 0; j < scene.height; ++j)
    for (int i = 0; i < scene.width; ++i) {
      const uint32_t got = t.colour[size_t(j) * scene.width + i];
      const bool in = scene.at(pixelCentre(i, j)) != nullptr;
      covered += in;
      EXPECT_EQ(codeDiff(got, in ? fg : bg), 0) << i << "," << j;
    }
  EXPECT_GT(covered, 1000);
}

// Area of the pixel square [i, i+1] x [j, j+1] inside triangle (a, b, c): the square clipped by
// the triangle's three half-planes (Sutherland-Hodgman), in double.
double coveredArea(const std::array<std::pair<double, double>, 3>& tri, int i, int j) {
  std::vector<std::pair<double, double>> poly = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
  const double orient = (tri[1].first - tri[0].first) * (tri[2].second - tri[0].second) -
                        (tri[2].first - tri[0].first) * (tri[1].second - tri[0].second);
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    const auto [ax, ay] = tri[size_t(k)];
    const auto [bx, by] = tri[size_t((k + 1) % 3)];
    auto side = [&](const std::pair<double, double>& p) {
      return ((bx - ax) * (p.second - ay) - (by - ay) * (p.first - ax)) * (orient > 0 ? 1 : -1);
    };
    std::vector<std::pair<double, double>> out;
    for (size_t v = 0; v < poly.size(); ++v) {
      const auto p = poly[v], q = poly[(v + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
      }
    }
    poly = out;
  }
  return poly.size() < 3 ? 0.0 : shoelaceArea(poly);
}

TEST(Antialias, ErrorAgainstAreaCoverageFallsWithSampleCount) {
  // White on black: the resolved linear value is the sample estimate of the covered area.
  Scene scene{64, 64, {0, 0, 0}, {}, {}};
  scene.triangles.push_back({{3.3, 61.2, 9.1}, {5.7, 17.9, 60.4}, {1, 1, 1}, {1, 1, 1}, 1});
  std::array<std::pair<double, double>, 3> tri;
  for (int k = 0; k < 3; ++k)
    tri[size_t(k)] = {double(snap(scene.triangles[0].x[k])) / SUB, double(snap(scene.triangles[0].y[k])) / SUB};
  double rmse[3] = {}, worst[3] = {};
  int counts[3] = {1, 4, 16};
  for (int n = 0; n < 3; ++n) {
    const Target t = scene.render(counts[n]);
    double sum = 0;
    int edgePixels = 0;
    for (int j = 0; j < scene.height; ++j)
      for (int i = 0; i < scene.width; ++i) {
        const double area = coveredArea(tri, i, j);
        if (area <= 1e-9 || area >= 1 - 1e-9) continue;
        const double err = linearOf(t.colour[size_t(j) * scene.width + i], 1) - area;
        sum += err * err;
        worst[n] = std::max(worst[n], std::fabs(err));
        ++edgePixels;
      }
    ASSERT_GT(edgePixels, 150);
    rmse[n] = std::sqrt(sum / edgePixels);
    std::cout << counts[n] << " samples: RMSE " << rmse[n] << ", max " << worst[n] << " over " << edgePixels
              << " edge pixels\n";
  }
  EXPECT_GT(rmse[0], rmse[1]);
  EXPECT_GT(rmse[1], rmse[2]);
  // Measured 0.25, 0.077, 0.045 (the 16x pattern is not a full 16-level stratification of
  // every edge direction); the bounds leave margin for a slightly different pattern.
  EXPECT_LT(rmse[1], 0.5 * rmse[0]);
  EXPECT_LT(rmse[2], 0.75 * rmse[1]);
  EXPECT_LT(worst[2], 0.2);
}

// Depth and id come from sample 0, not the pixel centre: two triangles share a vertical edge
// half-way between the centre and sample 0 of column 30, one of them with depth sloping.
TEST(Antialias, DepthAndIdAreThoseOfSampleZero) {
  for (int samples : {4, 16}) {
    const Vec2f s0 = samplePattern(samples)[0];
    ASSERT_NE(s0.x, 0.0f);
    const double xe = 30.5 + double(s0.x) / 2;  // a multiple of 1/32 px: on the grid
    Scene scene{96, 64, {0.0, 0.0, 0.0}, {}, {}};
    scene.triangles.push_back({{xe, xe, 3.0}, {2.0, 60.0, 30.0}, {1.5, 1.5, 1.5}, {0.9, 0.2, 0.1}, 100});
    scene.triangles.push_back({{xe, xe, 90.0}, {2.0, 60.0, 30.0}, {1.0, 2.5, 4.0}, {0.1, 0.3, 0.9}, 200});
    const Target t = scene.render(samples);
    ASSERT_EQ(t.depth.size(), size_t(scene.width) * scene.height);
    int centreDisagrees = 0, depthMoved = 0, judged = 0;
    for (int j = 0; j < scene.height; ++j)
      for (int i = 0; i < scene.width; ++i) {
        const size_t k = size_t(j) * scene.width + i;
        const IPoint p0 = samplePoint(i, j, s0);
        const PixelTriangle* tri = scene.at(p0);
        const double sx = i + 0.5 + s0.x, sy = j + 0.5 + s0.y;
        EXPECT_EQ(t.id[k], tri ? tri->id : NO_PRIMITIVE) << samples << ": " << i << "," << j;
        const double want = tri ? tri->depthAt(sx, sy) : 0.0;
        EXPECT_NEAR(t.depth[k], want, 2e-6) << samples << ": " << i << "," << j;
        double f;
        EXPECT_LE(codeDiff(t.colour[k], resolvedReference(scene, samples, i, j, f)), 1) << i << "," << j;
        // Sensitivity: where the centre would give another id or a measurably other depth.
        const PixelTriangle* atCentre = scene.at(pixelCentre(i, j));
        centreDisagrees += atCentre != tri;
        if (tri && atCentre == tri) depthMoved += std::fabs(tri->depthAt(i + 0.5, j + 0.5) - want) > 2e-5;
        judged += tri != nullptr;
      }
    EXPECT_GT(judged, 2000);
    EXPECT_GT(centreDisagrees, 40) << samples;  // column 30, and the other edges' pixels
    EXPECT_GT(depthMoved, 500) << samples;
  }
}

// Sample counts other than 1, 4 and 16 draw nothing and count every draw as invalid.
TEST(Antialias, UnsupportedSampleCountsDrawNothing) {
  Scene scene = edgeScene();
  for (int samples : {0, 2, 3, 8, 32, -4}) {
    EXPECT_TRUE(samplePattern(samples).empty());
    Stats stats;
    const Target t = scene.render(samples, &stats);
    EXPECT_EQ(stats.drawsIn, scene.triangles.size()) << samples;
    EXPECT_EQ(stats.drawsInvalid, scene.triangles.size()) << samples;
    EXPECT_EQ(stats.trianglesRasterized, 0u) << samples;
    EXPECT_EQ(stats.fragmentsShaded, 0u) << samples;
    ASSERT_EQ(t.colour.size(), size_t(scene.width) * scene.height) << samples;
    const uint32_t clear = uint32_t(srgbByte(scene.background[0]) | srgbByte(scene.background[1]) << 8 |
                                    srgbByte(scene.background[2]) << 16) | 0xFF000000u;
    for (uint32_t c : t.colour) ASSERT_EQ(c, clear) << samples;
    for (float d : t.depth) ASSERT_EQ(d, 0.0f) << samples;
    for (uint32_t id : t.id) ASSERT_EQ(id, NO_PRIMITIVE) << samples;
  }
  // Sensitivity: the supported counts do draw.
  for (int samples : {1, 4, 16}) {
    EXPECT_EQ(samplePattern(samples).size(), size_t(samples));
    Stats stats;
    const Target t = scene.render(samples, &stats);
    EXPECT_EQ(stats.drawsInvalid, 0u);
    EXPECT_EQ(stats.trianglesRasterized, scene.triangles.size());
    EXPECT_NE(std::count(t.id.begin(), t.id.end(), NO_PRIMITIVE), std::ptrdiff_t(t.id.size()));
  }
}

}  // namespace
}  // namespace rastertest
