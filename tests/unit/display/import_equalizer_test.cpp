// Equalizer .eqc import: canvas segments and compounds, split canvas walls, HMD walls, channel pixels, errors.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";

TEST(ImportEqualizer, ThreeWallCaveFromCanvasSegments) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "equalizer_3wall_canvas.eqc");
  EXPECT_EQ(cfg.sourceFormat, "equalizer");
  EXPECT_TRUE(hasNote(cfg, "states no length unit"));
  ASSERT_EQ(cfg.walls.size(), 3u);
  const WallConfig* left = wall(cfg, "channel-left");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->screen.lowerLeft, Vec3d(-1, -1, 1));
  EXPECT_EQ(left->screen.lowerRight, Vec3d(-1, -1, -1));
  EXPECT_EQ(left->screen.upperLeft, Vec3d(-1, 1, 1));
  EXPECT_EQ(left->screen.normal, Vec3d(1, 0, 0));
  EXPECT_EQ(left->pixelWidth, 400);  // the channel's pixel viewport
  EXPECT_EQ(left->pixelHeight, 400);
  const WallConfig* right = wall(cfg, "channel-right");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->pixelWidth, 400);  // a fraction .3333 of the 1200-pixel window
  EXPECT_EQ(right->pixelHeight, 400);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.062, 1e-15);  // eye_right - eye_left
}

TEST(ImportEqualizer, CompoundFormWithGlobalEyeBaseAndStereo) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "equalizer_compound_cave.eqc");
  ASSERT_EQ(cfg.walls.size(), 3u);
  const WallConfig* middle = wall(cfg, "channel-middle");
  ASSERT_NE(middle, nullptr);
  EXPECT_EQ(middle->screen.lowerLeft, Vec3d(-1, -1, -1));
  EXPECT_EQ(middle->pixelWidth, 400);
  EXPECT_EQ(middle->pixelHeight, 300);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.062, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);  // eye [ LEFT RIGHT ]
}

TEST(ImportEqualizer, ASegmentWithoutAWallTakesItsPartOfTheCanvasWall) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "equalizer_split_canvas.eqc");
  ASSERT_EQ(cfg.walls.size(), 2u);
  EXPECT_EQ(cfg.walls[0].screen.lowerLeft, Vec3d(-2, 0.5, -2));
  EXPECT_EQ(cfg.walls[0].screen.lowerRight, Vec3d(0, 0.5, -2));
  EXPECT_EQ(cfg.walls[0].screen.upperLeft, Vec3d(-2, 2.0, -2));
  EXPECT_EQ(cfg.walls[1].screen.lowerLeft, Vec3d(0, 0.5, -2));
  EXPECT_EQ(cfg.walls[1].screen.lowerRight, Vec3d(2, 0.5, -2));
  EXPECT_EQ(cfg.walls[1].pixelWidth, 1920);
  EXPECT_EQ(cfg.walls[1].pixelHeight, 1440);
  EXPECT_FALSE(cfg.viewer.eyes.stereo);  // eye [ CYCLOP ]
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.065, 1e-15);
}

TEST(ImportEqualizer, HmdWallsAreHeadAttached) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "equalizer_hmd.eqc");
  ASSERT_EQ(cfg.walls.size(), 2u);
  for (const WallConfig& w : cfg.walls) EXPECT_TRUE(w.headAttached) << w.name;
  EXPECT_EQ(cfg.walls[0].name, "hmd-left");
  EXPECT_EQ(cfg.walls[0].pixelWidth, 640);
  // A head-attached wall moves with the head: turned 90 degrees left, its centre is on the left.
  const Pose turned{Vec3d(0, 1.6, 0), glm::angleAxis(glm::radians(90.0), Vec3d(0, 1, 0))};
  const Screen s = cfg.screenInRoom(cfg.walls[1], turned);
  EXPECT_NEAR(s.centre().x, -0.1, 1e-15);
  EXPECT_NEAR(s.centre().y, 1.6, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
}

TEST(ImportEqualizer, AnUnclosedBlockNamesWhereItOpened) {
  try {
    importDisplayConfig(DATA + "equalizer_unclosed.eqc");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("'server {' opened on line 2 is never closed"), std::string::npos) << e.what();
  }
}

TEST(ImportEqualizer, AWallWithoutTopLeftNamesTheWall) {
  try {
    importDisplayConfig(DATA + "equalizer_missing_top_left.eqc");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.path(), "/server/config/canvas/segment/wall");
    EXPECT_NE(std::string(e.what()).find("no top_left"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
