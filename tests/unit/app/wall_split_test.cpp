// Tests sort-first wall splitting against hand-worked pixel rectangles and the wall's own pixel
// centres (in long double), and puts split frames back together against an unsplit render.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "cavern/app/TileCompositor.h"
#include "cavern/base/Error.h"
#include "cavern/cluster/WallSplit.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/scene/DefaultScene.h"

namespace cavern {
namespace {

DisplayConfig cave4(const std::string& cluster = "") {
  std::ifstream in(std::string(CAVERN_SOURCE_DIR) + "/display_configs/cave4.json");
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  if (!cluster.empty()) t.insert(t.find('{') + 1, "\n\"cluster\": " + cluster + ",");
  return parseDisplayConfig(t, "cave4.json");
}

// The room point of pixel (px, py)'s centre on a wall (row 0 at the top), in long double.
struct PointL {
  long double x, y, z;
};
PointL pixelCentre(const WallConfig& w, double px, double py) {
  const long double u = (static_cast<long double>(px) + 0.5L) / w.pixelWidth;
  const long double v = 1.0L - (static_cast<long double>(py) + 0.5L) / w.pixelHeight;
  const Screen& s = w.screen;
  auto at = [&](int i) {
    return static_cast<long double>(s.lowerLeft[i]) + u * (static_cast<long double>(s.lowerRight[i]) - s.lowerLeft[i]) +
           v * (static_cast<long double>(s.upperLeft[i]) - s.lowerLeft[i]);
  };
  return {at(0), at(1), at(2)};
}

TEST(WallSplit, TilesPartitionTheWallsPixelsAndSeeTheSamePixelCentres) {
  const DisplayConfig d = cave4();
  // 1024 x 768 in 3 columns and 2 rows: columns 0-340, 341-681, 682-1023; rows 0-383, 384-767.
  const TiledDisplay t = splitWalls(d, parseSplitOption("front=3x2", d));
  ASSERT_TRUE(t.split);
  ASSERT_EQ(t.tiled.walls.size(), 9u);  // 6 tiles + left, right, floor
  EXPECT_EQ(t.tiled.walls[0].name, "front#0");
  EXPECT_EQ(t.tiled.walls[5].name, "front#5");
  EXPECT_EQ(t.tiled.walls[6].name, "left");
  const int xs[4] = {0, 341, 682, 1024}, ys[3] = {0, 384, 768};
  std::vector<int> covered(1024 * 768, 0);
  for (int k = 0; k < 6; ++k) {
    const WallTile& tile = t.tiles[k];
    const WallConfig& tw = t.tiled.walls[k];
    EXPECT_EQ(tile.wall, 0);
    EXPECT_EQ(tile.x, xs[k % 3]);
    EXPECT_EQ(tile.y, ys[k / 3]);
    EXPECT_EQ(tile.width, xs[k % 3 + 1] - xs[k % 3]);
    EXPECT_EQ(tile.height, ys[k / 3 + 1] - ys[k / 3]);
    EXPECT_EQ(tw.pixelWidth, tile.width);
    EXPECT_EQ(tw.pixelHeight, tile.height);
    for (int y = 0; y < tile.height; ++y)
      for (int x = 0; x < tile.width; ++x) ++covered[(tile.y + y) * 1024 + tile.x + x];
    // Every pixel centre of the tile is the wall's pixel centre (to 1e-12 m).
    for (int y = 0; y < tile.height; y += 37)
      for (int x = 0; x < tile.width; x += 29) {
        const PointL a = pixelCentre(tw, x, y), b = pixelCentre(d.walls[0], tile.x + x, tile.y + y);
        EXPECT_LT(std::fabs(static_cast<double>(a.x - b.x)) + std::fabs(static_cast<double>(a.y - b.y)) +
                      std::fabs(static_cast<double>(a.z - b.z)),
                  1e-12)
            << "tile " << k << " pixel " << x << "," << y;
      }
  }
  for (int c : covered) ASSERT_EQ(c, 1) << "every pixel in exactly one tile";
}

TEST(WallSplit, ClusterEntriesNamingASplitWallNameItsTiles) {
  const DisplayConfig d = cave4(R"({"nodes": [{"host": "a", "walls": ["front"]}]})");
  const TiledDisplay t = splitWalls(d, parseSplitOption("front=2x1", d));
  ASSERT_EQ(t.tiled.cluster.nodes.size(), 1u);
  EXPECT_EQ(t.tiled.cluster.nodes[0].walls, (std::vector<std::string>{"front#0", "front#1"}));
}

TEST(WallSplit, BadSpecsAreRefusedByName) {
  const DisplayConfig d = cave4();
  auto message = [&](const std::string& spec) {
    try {
      parseSplitOption(spec, d);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("ceiling=2x1").find("no wall is named \"ceiling\""), std::string::npos);
  EXPECT_NE(message("front=2").find("is not WALL=COLUMNSxROWS"), std::string::npos);
  EXPECT_NE(message("front=2x1,front=1x2").find("split twice"), std::string::npos);
  EXPECT_NE(message("front=2000x1").find("cannot be split 2000x1"), std::string::npos);
  EXPECT_NE(message("front=ax1").find("whole numbers"), std::string::npos);
}

// A split frame put back together is the unsplit frame up to the rounding of the tiles' own
// projection matrices: at most one code value, on a few pixels along triangle edges.
TEST(TileCompositor, APutTogetherSplitFrameMatchesTheUnsplitOne) {
  DisplayConfig d = cave4();
  for (WallConfig& w : d.walls) w.pixelWidth /= 4, w.pixelHeight /= 4;  // 256 x 192 (floor 256 x 256)
  const Scene scene = makeDefaultScene(d.up);
  FrameRendererOptions o;
  o.depth = o.ids = false;
  Frame whole, tiles, composed;
  FrameRenderer(d, scene, o).render(d.viewer.defaultHead, whole);
  const TiledDisplay t = splitWalls(d, parseSplitOption("front=3x2,floor=2x2,left=1x3", d));
  FrameRenderer(t.tiled, scene, o).render(d.viewer.defaultHead, tiles);
  TileCompositor(d, t).compose(0, tiles, composed);
  ASSERT_EQ(composed.views.size(), whole.views.size());
  long differing = 0, total = 0;
  for (std::size_t i = 0; i < whole.views.size(); ++i) {
    const raster::Target& a = whole.views[i].target;
    const raster::Target& b = composed.views[i].target;
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    EXPECT_EQ(composed.views[i].view.clipFromRoom(), whole.views[i].view.clipFromRoom()) << "the wall's own view";
    for (std::size_t p = 0; p < a.colour.size(); ++p) {
      ++total;
      if (a.colour[p] == b.colour[p]) continue;
      ++differing;
      for (int c = 0; c < 4; ++c) {
        const int ca = (a.colour[p] >> (8 * c)) & 255, cb = (b.colour[p] >> (8 * c)) & 255;
        ASSERT_LE(std::abs(ca - cb), 1) << "view " << i << " pixel " << p;
      }
    }
  }
  EXPECT_LT(differing, total / 1000) << differing << " of " << total << " pixels differ";
  std::printf("split against unsplit: %ld of %ld pixels differ, by one code value\n", differing, total);
}

}  // namespace
}  // namespace cavern
