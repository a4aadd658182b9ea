// Tests the layout drawing: image size, not blank, wall colours where the documented top-view mapping puts wall centres, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "cavern/present/LayoutDrawing.h"
#include "unit/WallFixture.h"

namespace cavern {
namespace {

WallConfig wall(const std::string& name, Vec3d ll, Vec3d lr, Vec3d ul, int px = 1024, int py = 768) {
  return fixture::wallFromCorners(name, ll, lr, ul, px, py);
}

// cave4's walls, with the default head moved off the floor's centre (so the head glyph does not
// cover the floor's centre in the top view).
DisplayConfig testCave() {
  DisplayConfig c;
  c.name = "testcave";
  c.file = "hand-built";
  c.up = UpAxis::PosY;
  c.walls.push_back(wall("front", {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5}));
  c.walls.push_back(wall("left", {-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5}));
  c.walls.push_back(wall("right", {1.5, -1, -1.5}, {1.5, -1, 1.5}, {1.5, 1.25, -1.5}));
  c.walls.push_back(wall("floor", {-1.5, -1, 1.5}, {1.5, -1, 1.5}, {-1.5, -1, -1.5}, 1024, 1024));
  c.viewer.defaultHead.position = Vec3d(0.8, 0.65, 0.9);
  return c;
}

std::array<uint8_t, 3> pixelAt(const Rgb8Image& img, long double x, long double y) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  EXPECT_TRUE(ix >= 0 && iy >= 0 && ix < img.width && iy < img.height) << ix << "," << iy;
  const size_t o = (static_cast<size_t>(iy) * img.width + ix) * 3;
  return {img.rgb[o], img.rgb[o + 1], img.rgb[o + 2]};
}

// The documented top view for y up: x to the right, +z down the image; bounds are the wall
// corners and the head +- the clearance; scale and centring as in LayoutDrawing.h. Computed here
// in long double from the corners as written above, not from the drawing code.
struct RefMapping {
  long double scale, midX, midZ, cx, cy;
  std::array<long double, 2> pixel(long double x, long double z) const {
    return {cx + scale * (x - midX), cy + scale * (z - midZ)};
  }
};

RefMapping refTopView(const LayoutDrawingOptions& o) {
  // Corners span x, z in [-1.5, 1.5]; the head at (0.8, 0.9) +- 0.2 stays inside.
  const long double loX = -1.5L, hiX = 1.5L, loZ = -1.5L, hiZ = 1.5L;
  const int panelW = o.width / 2;
  RefMapping m;
  m.scale = std::min((panelW - 2.0L * LAYOUT_MARGIN) / (hiX - loX), (o.panelHeight - 2.0L * LAYOUT_MARGIN) / (hiZ - loZ));
  m.midX = 0.5L * (loX + hiX);
  m.midZ = 0.5L * (loZ + hiZ);
  m.cx = panelW / 2.0L;
  m.cy = LAYOUT_TITLE_HEIGHT + o.panelHeight / 2.0L;
  return m;
}

TEST(LayoutDrawing, ImageHasTheDocumentedSize) {
  const DisplayConfig c = testCave();
  LayoutDrawingOptions o;
  const Rgb8Image img = drawDisplayLayout(c, o);
  // 4 walls: ceil(4 / 3) = 2 legend rows.
  EXPECT_EQ(img.width, o.width);
  EXPECT_EQ(img.height, LAYOUT_TITLE_HEIGHT + o.panelHeight + 2 * LAYOUT_LEGEND_ROW_HEIGHT + LAYOUT_MARGIN);
  EXPECT_EQ(img.rgb.size(), static_cast<size_t>(img.width) * img.height * 3);
  o.width = 900;
  o.panelHeight = 500;
  const Rgb8Image small = drawDisplayLayout(c, o);
  EXPECT_EQ(small.width, 900);
  EXPECT_EQ(small.height, LAYOUT_TITLE_HEIGHT + 500 + 2 * LAYOUT_LEGEND_ROW_HEIGHT + LAYOUT_MARGIN);
}

TEST(LayoutDrawing, IsNotBlankAndShowsEveryWallColourInBothPanels) {
  const DisplayConfig c = testCave();
  LayoutDrawingOptions o;
  const Rgb8Image img = drawDisplayLayout(c, o);
  const int panelW = o.width / 2;
  for (int panel = 0; panel < 2; ++panel) {
    size_t nonBackground = 0;
    std::set<size_t> wallsSeen;
    for (int y = LAYOUT_TITLE_HEIGHT; y < LAYOUT_TITLE_HEIGHT + o.panelHeight; ++y)
      for (int x = panel * panelW; x < (panel + 1) * panelW; ++x) {
        const size_t off = (static_cast<size_t>(y) * img.width + x) * 3;
        const std::array<uint8_t, 3> p = {img.rgb[off], img.rgb[off + 1], img.rgb[off + 2]};
        if (p != LAYOUT_BACKGROUND) ++nonBackground;
        for (size_t w = 0; w < c.walls.size(); ++w)
          if (p == layoutWallColour(w)) wallsSeen.insert(w);  // an opaque outline pixel
      }
    EXPECT_GT(nonBackground, 5000u) << "panel " << panel;
    EXPECT_EQ(wallsSeen.size(), c.walls.size()) << "panel " << panel;
  }
}

TEST(LayoutDrawing, TopViewWallCentresHaveTheWallsColours) {
  const DisplayConfig c = testCave();
  LayoutDrawingOptions o;
  const Rgb8Image img = drawDisplayLayout(c, o);
  const RefMapping m = refTopView(o);
  // Vertical walls are seen edge-on: their centre lies on their opaque outline.
  const long double centres[3][2] = {{0.0L, -1.5L}, {-1.5L, 0.0L}, {1.5L, 0.0L}};  // (x, z) of front, left, right
  for (int w = 0; w < 3; ++w) {
    const auto p = m.pixel(centres[w][0], centres[w][1]);
    EXPECT_EQ(pixelAt(img, p[0], p[1]), layoutWallColour(w)) << c.walls[w].name;
  }
  // The floor is seen face-on: its centre is the floor colour blended once over the background.
  const auto p = m.pixel(0.0L, 0.0L);
  const auto col = layoutWallColour(3);
  std::array<uint8_t, 3> expect{};
  for (int k = 0; k < 3; ++k) {
    const long double bg = LAYOUT_BACKGROUND[k];
    expect[k] = static_cast<uint8_t>(std::lround(static_cast<double>(bg + LAYOUT_FILL_ALPHA * (col[k] - bg))));
  }
  EXPECT_EQ(pixelAt(img, p[0], p[1]), expect);
  // Beyond the walls (outside the CAVE, still inside the panel) is background.
  const auto out = m.pixel(0.0L, 1.5L + 20.0L / m.scale);
  EXPECT_EQ(pixelAt(img, out[0], out[1]), LAYOUT_BACKGROUND);
}

TEST(LayoutDrawing, TopViewMappingMatchesTheDocumentedRule) {
  const DisplayConfig c = testCave();
  LayoutDrawingOptions o;
  o.width = 1200;
  o.panelHeight = 640;
  const TopViewMapping map = layoutTopView(c, o);
  const RefMapping ref = refTopView(o);
  EXPECT_NEAR(map.scale, static_cast<double>(ref.scale), 1e-9);
  const auto p = ref.pixel(1.5L, -1.5L);
  const Vec2d q = map.pixel(Vec3d(1.5, 0.3, -1.5));  // height does not matter from above
  EXPECT_NEAR(q.x, static_cast<double>(p[0]), 1e-9);
  EXPECT_NEAR(q.y, static_cast<double>(p[1]), 1e-9);
  // z up: x right, +y up the image (D = x cross z = -y).
  DisplayConfig zc;
  zc.up = UpAxis::PosZ;
  zc.walls.push_back(wall("front", {-1, 2, 0}, {1, 2, 0}, {-1, 2, 2}));
  const TopViewMapping zm = layoutTopView(zc, o);
  EXPECT_NEAR(zm.imageDown.y, -1.0, 1e-15);
  EXPECT_LT(zm.pixel(Vec3d(0, 2, 0)).y, zm.pixel(Vec3d(0, 0, 0)).y);  // forward (+y) is up the image
}

TEST(LayoutDrawing, IsDeterministic) {
  const DisplayConfig c = testCave();
  const Rgb8Image a = drawDisplayLayout(c);
  const Rgb8Image b = drawDisplayLayout(c);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_TRUE(a.rgb == b.rgb);
}

TEST(LayoutDrawing, HeadAttachedAndDegenerateConfigsDraw) {
  // Head-attached screens are drawn at the default head; an empty config still gives an image.
  DisplayConfig h;
  h.name = "hmd";
  h.viewer.defaultHead.position = Vec3d(0, 1.7, 0);
  h.walls.push_back(wall("left_eye", {-0.0615, -0.035, -0.04}, {-0.0015, -0.035, -0.04}, {-0.0615, 0.035, -0.04}));
  h.walls[0].headAttached = true;
  const Rgb8Image img = drawDisplayLayout(h);
  const TopViewMapping map = layoutTopView(h);
  // The screen's centre, in the room at the default head: (-0.0315, 1.7, -0.04); edge-on from above.
  const Vec2d p = map.pixel(Vec3d(-0.0315, 1.7, -0.04));
  EXPECT_EQ(pixelAt(img, p.x, p.y), layoutWallColour(0));
  DisplayConfig empty;
  const Rgb8Image e = drawDisplayLayout(empty);
  EXPECT_EQ(e.height, LAYOUT_TITLE_HEIGHT + LayoutDrawingOptions{}.panelHeight + LAYOUT_MARGIN);
}

}  // namespace
}  // namespace cavern
