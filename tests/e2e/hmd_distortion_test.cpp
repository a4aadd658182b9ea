// The shipped DK2 example rendered through FrameRenderer and the lens pre-warp: straight scene lines become the predicted curves, channels separate by the chromatic scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "E2eSupport.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/present/ImageWriter.h"
#include "cavern/present/LensDistortion.h"

namespace cavern::e2e {
namespace {

// A ribbon (two triangles, both sides) from p0 to p1, `width` metres across, in the plane z = const.
Mesh ribbon(const Vec3d& p0, const Vec3d& p1, double width) {
  const Vec3d dir = glm::normalize(p1 - p0);
  const Vec3d side = glm::normalize(glm::cross(dir, Vec3d(0, 0, 1))) * (0.5 * width);
  Mesh m;
  const Vec3d v[4] = {p0 - side, p1 - side, p1 + side, p0 + side};
  for (const Vec3d& x : v) {
    m.positions.insert(m.positions.end(), {float(x.x), float(x.y), float(x.z)});
    m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
    m.bounds.extend(x);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  m.material = 0;
  return m;
}

// A grid of white lines 1 m in front of the head (room z = -1; the head at the origin's vertical,
// eyes at y = 1.7): vertical lines at x = eye + {-0.5, -0.25, 0.25, 0.5}, horizontal at y = 1.7 +- 0.5.
Scene gridScene(double eyeX) {
  Scene s;
  s.source = "<grid>";
  s.background = Vec4f(0, 0, 0, 1);
  SceneMaterial white;
  white.unlit = true;
  white.doubleSided = true;
  white.baseColour = Vec4f(1, 1, 1, 1);
  s.materials.push_back(white);
  const double z = -1.0, width = 0.004;
  for (double dx : {-0.5, -0.25, 0.25, 0.5}) s.meshes.push_back(ribbon({eyeX + dx, 0.2, z}, {eyeX + dx, 3.2, z}, width));
  for (double dy : {-0.5, 0.5}) s.meshes.push_back(ribbon({eyeX - 2.0, 1.7 + dy, z}, {eyeX + 2.0, 1.7 + dy, z}, width));
  for (int i = 0; i < int(s.meshes.size()); ++i) {
    Instance inst;
    inst.mesh = i;
    inst.node = "line" + std::to_string(i);
    s.instances.push_back(inst);
  }
  return s;
}

double linearChannel(const raster::Target& t, int x, int y, int c) {
  const double s = ((t.colour[size_t(y) * t.width + x] >> (8 * c)) & 0xFF) / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

// Centroid (linear light, channel c) along row y within [x0, x1]; nothing if the row is dark there.
std::optional<double> rowCentroid(const raster::Target& t, int y, int x0, int x1, int c) {
  double sw = 0, sx = 0;
  for (int x = std::max(x0, 0); x <= std::min(x1, t.width - 1); ++x) {
    const double v = linearChannel(t, x, y, c);
    sw += v;
    sx += v * (x + 0.5);
  }
  if (sw < 0.5) return std::nullopt;  // less than half a pixel's worth of line
  return sx / sw;
}

struct LineFit {
  double a = 0, b = 0;  // x = a + b y
  double worstResidual = 0;
};
LineFit fit(const std::vector<Vec2d>& pts) {
  double n = 0, sy = 0, sx = 0, syy = 0, sxy = 0;
  for (const Vec2d& p : pts) {
    n += 1;
    sy += p.y;
    sx += p.x;
    syy += p.y * p.y;
    sxy += p.x * p.y;
  }
  LineFit f;
  f.b = (n * sxy - sx * sy) / (n * syy - sy * sy);
  f.a = (sx - f.b * sy) / n;
  for (const Vec2d& p : pts) f.worstResidual = std::max(f.worstResidual, std::abs(p.x - (f.a + f.b * p.y)));
  return f;
}

class HmdDistortion : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    display = new DisplayConfig(loadDisplayConfig(sourcePath("display_configs/hmd_dk2.json")));
    scene = new Scene(gridScene(display->viewer.eyes.leftEyeInHead.x));
    FrameRenderer renderer(*display, *scene, FrameRendererOptions{2, false, false, 4});
    frame = new Frame;
    renderer.render(display->viewer.defaultHead, *frame);
    for (const WallEyeView& v : frame->views)
      if (v.wall == 0 && v.eye == Eye::Left) rendered = &v.target;
    warp = new LensWarp(LensWarp::forWall(display->walls[0]));
    panel = new raster::Target;
    warp->apply(*rendered, *panel);
    const auto dir = freshTempDir("hmd_distortion");
    writeColourPng(dir / "left_eye_rendered.png", *rendered);
    writeColourPng(dir / "left_eye_panel.png", *panel);
    std::printf("images in %s\n", dir.string().c_str());
  }
  static void TearDownTestSuite() {
    delete panel;
    delete warp;
    delete frame;
    delete scene;
    delete display;
  }

  // The vertical scene line near image column `approxX`: centroids on the rendered image, rows
  // [y0, y1] step 4, in a +-10 px window.
  static std::vector<Vec2d> imageLine(double approxX, int y0, int y1) {
    std::vector<Vec2d> pts;
    for (int y = y0; y <= y1; y += 4)
      if (auto x = rowCentroid(*rendered, y, int(approxX) - 10, int(approxX) + 10, 1)) pts.push_back({*x, y + 0.5});
    return pts;
  }

  static inline DisplayConfig* display = nullptr;
  static inline Scene* scene = nullptr;
  static inline Frame* frame = nullptr;
  static inline const raster::Target* rendered = nullptr;
  static inline LensWarp* warp = nullptr;
  static inline raster::Target* panel = nullptr;
};

TEST_F(HmdDistortion, ShippedConfigCarriesTheDk2Numbers) {
  ASSERT_EQ(display->walls.size(), 2u);
  EXPECT_DOUBLE_EQ(display->viewer.eyes.ipd(), 0.0635);
  EXPECT_EQ(display->viewer.rateHz, 75.0);
  for (const WallConfig& w : display->walls) {
    ASSERT_TRUE(w.lens.has_value()) << w.name;
    EXPECT_TRUE(w.headAttached);
    EXPECT_EQ(w.pixelWidth, 960);
    EXPECT_EQ(w.pixelHeight, 1080);
    EXPECT_NEAR(w.screen.width, 0.12576 / 2, 1e-12);
    EXPECT_NEAR(w.screen.height, 0.07074, 1e-12);
    EXPECT_EQ(w.lens->coefficients, (std::array<double, 4>{0.247, -0.145, 0.103, 0.795}));
    EXPECT_EQ(w.lens->chromatic, (std::array<double, 3>{0.985, 1.0, 1.015}));
    // The lens centre is where the eye's perpendicular meets the panel (the image's principal point).
    const Vec3d eye = display->viewer.eyes.eyeInHead(w.lens->eye);
    const Vec3d foot = eye - glm::dot(eye - w.screen.lowerLeft, w.screen.normal) * w.screen.normal;
    EXPECT_NEAR(glm::dot(foot - w.screen.lowerLeft, w.screen.right), w.lens->centre.x, 1e-9) << w.name;
    EXPECT_NEAR(glm::dot(foot - w.screen.lowerLeft, w.screen.up), w.lens->centre.y, 1e-9) << w.name;
  }
  EXPECT_EQ(display->walls[0].lens->eye, Eye::Left);
  EXPECT_EQ(display->walls[1].lens->eye, Eye::Right);
}

TEST_F(HmdDistortion, StraightLinesBecomeThePredictedCurves) {
  const Vec2d c = warp->lensCentrePx();
  // Pixels per metre at 1 m: the panel is 0.041 m from the eye, 62.88 mm over 960 px.
  const double pxPerM = 0.041 / (0.06288 / 960);
  for (double dx : {-0.5, 0.25, 0.5}) {
    // In the rendered image the line is straight (one off-axis projection).
    const std::vector<Vec2d> img = imageLine(c.x + dx * pxPerM, 260, 820);
    ASSERT_GT(img.size(), 100u) << dx;
    const LineFit li = fit(img);
    EXPECT_LT(li.worstResidual, 0.2) << dx;
    EXPECT_NEAR(li.a + li.b * c.y, c.x + dx * pxPerM, 0.5) << dx;
    // On the panel: follow the predicted curve row by row and measure it there.
    std::vector<Vec2d> onPanel;
    double worst = 0;
    for (int y = 260; y <= 820; y += 4) {
      // Predicted: the panel point on this row that reads the line (bisection along the row).
      double lo = c.x, hi = dx > 0 ? double(panel->width) : 0.0;
      const double xLine = li.a + li.b * (y + 0.5);
      auto side = [&](double x) { return warp->imageFromPanel({x, y + 0.5}, 1).x - xLine; };
      if (side(lo) * side(hi) > 0) continue;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        (side(m) * side(lo) > 0 ? lo : hi) = m;
      }
      const double predicted = 0.5 * (lo + hi);
      const auto measured = rowCentroid(*panel, y, int(predicted) - 10, int(predicted) + 10, 1);
      if (!measured) continue;
      onPanel.push_back({*measured, y + 0.5});
      worst = std::max(worst, std::abs(*measured - predicted));
      // The expected radial displacement: the measured panel point looks up the straight line.
      const Vec2d q = warp->imageFromPanel({*measured, y + 0.5}, 1);
      EXPECT_NEAR(q.x, li.a + li.b * q.y, 0.3) << "dx " << dx << " row " << y;
    }
    ASSERT_GT(onPanel.size(), 100u) << dx;
    EXPECT_LT(worst, 0.3) << dx;
    // And it is really curved: the panel curve bows by pixels, not rounding.
    const LineFit lp = fit(onPanel);
    EXPECT_GT(lp.worstResidual, 3.0) << dx;
    std::printf("line %+.2f m: image residual %.3f px, panel curve bows %.1f px, measured vs predicted %.3f px\n", dx,
                li.worstResidual, lp.worstResidual, worst);
  }
  // Known radius: on the lens-centre row, the line at +0.5 m (image radius 313.0 px, s = 0.6457)
  // sits at the panel radius r with f(r) = s: r = 0.7270 with the published coefficients, 39.4 px
  // further out than in the rendered image.
  const double s = 0.5 * pxPerM / (0.03175 / (0.06288 / 960));
  const double r = *warp->panelRadius(s);
  EXPECT_NEAR(r * (0.247 * r * r * r - 0.145 * r * r + 0.103 * r + 0.795), s, 1e-12);
  const int row = int(c.y);
  const double predicted = c.x + r * 0.03175 / (0.06288 / 960);
  const auto measured = rowCentroid(*panel, row, int(predicted) - 10, int(predicted) + 10, 1);
  ASSERT_TRUE(measured.has_value());
  EXPECT_NEAR(r, 0.72698, 1e-5);
  EXPECT_NEAR(*measured, predicted, 0.3);
  EXPECT_NEAR(*measured - (c.x + 0.5 * pxPerM), 39.4, 0.4);
}

TEST_F(HmdDistortion, ChannelsSeparateByTheChromaticScale) {
  const Vec2d c = warp->lensCentrePx();
  const double pxPerM = 0.041 / (0.06288 / 960);
  const LineFit li = fit(imageLine(c.x + 0.5 * pxPerM, 260, 820));
  double worst = 0, widest = 0;
  for (int y : {300, 400, 540, 680, 780}) {
    double xs[3];
    for (int ch = 0; ch < 3; ++ch) {
      double lo = c.x, hi = panel->width;
      const double xLine = li.a + li.b * (y + 0.5);
      auto side = [&](double x) { return warp->imageFromPanel({x, y + 0.5}, ch).x - xLine; };
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        (side(m) * side(lo) > 0 ? lo : hi) = m;
      }
      const double predicted = 0.5 * (lo + hi);
      const auto measured = rowCentroid(*panel, y, int(predicted) - 10, int(predicted) + 10, ch);
      ASSERT_TRUE(measured.has_value()) << y << " channel " << ch;
      worst = std::max(worst, std::abs(*measured - predicted));
      xs[ch] = *measured;
    }
    // Red looks up 0.985 of the radius, so it shows the line further out; blue further in.
    EXPECT_GT(xs[0], xs[1]) << y;
    EXPECT_GT(xs[1], xs[2]) << y;
    widest = std::max(widest, xs[0] - xs[2]);
  }
  EXPECT_LT(worst, 0.3);
  EXPECT_GT(widest, 5.0);
  std::printf("chromatic: red-blue separation up to %.1f px, measured vs predicted %.3f px\n", widest, worst);
}

}  // namespace
}  // namespace cavern::e2e
