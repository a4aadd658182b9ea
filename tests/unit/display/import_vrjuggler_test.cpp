// VR Juggler .jconf import: version-1 and version-3 corner layouts, window pixels, interocular distance, errors.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";

TEST(ImportVrJuggler, VersionOneCornersOfAFourWallCave) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "vrjuggler_c4_v1.jconf");
  EXPECT_EQ(cfg.sourceFormat, "vrjuggler");
  EXPECT_EQ(cfg.sourceUnits, "m");
  EXPECT_FALSE(hasNote(cfg, "states no length unit"));  // VR Juggler 2+ is metres by definition
  ASSERT_EQ(cfg.walls.size(), 4u);                       // the simulator window is skipped
  EXPECT_TRUE(hasNote(cfg, "Simulator"));
  const WallConfig* left = wall(cfg, "LeftScreen");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->screen.lowerLeft, Vec3d(-1.5, 0, 1.5));
  EXPECT_EQ(left->screen.lowerRight, Vec3d(-1.5, 0, -1.5));
  EXPECT_EQ(left->screen.upperLeft, Vec3d(-1.5, 3, 1.5));
  EXPECT_EQ(left->screen.normal, Vec3d(1, 0, 0));  // faces into the CAVE
  // All four corners given: the fourth is checked (exactly a rectangle here).
  ASSERT_TRUE(left->residuals.fourthCornerMm.has_value());
  EXPECT_EQ(*left->residuals.fourthCornerMm, 0.0);
  // Pixels: the window's 1280 x 1024 times the viewport's 1.0 x 0.5.
  EXPECT_EQ(left->pixelWidth, 1280);
  EXPECT_EQ(left->pixelHeight, 512);
  const WallConfig* floor = wall(cfg, "FloorScreen");
  ASSERT_NE(floor, nullptr);
  EXPECT_EQ(floor->screen.normal, Vec3d(0, 1, 0));
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.065, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
}

TEST(ImportVrJuggler, VersionThreeCornersAndALeftEyeView) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "vrjuggler_fishtank_v3.jconf");
  ASSERT_EQ(cfg.walls.size(), 1u);
  const Screen& s = cfg.walls[0].screen;
  EXPECT_EQ(s.lowerLeft, Vec3d(-0.26, 1.69, 0.0));
  EXPECT_EQ(s.lowerRight, Vec3d(0.26, 1.69, 0.0));
  EXPECT_EQ(s.upperLeft, Vec3d(-0.26, 1.98, 0.0));
  EXPECT_EQ(cfg.walls[0].pixelWidth, 1920);
  EXPECT_EQ(cfg.walls[0].pixelHeight, 1080);
  EXPECT_FALSE(cfg.viewer.eyes.stereo);  // one eye only
  EXPECT_TRUE(hasNote(cfg, "no eye separation"));
}

TEST(ImportVrJuggler, ThreeCornersNameTheViewportAndItsLine) {
  try {
    importDisplayConfig(DATA + "vrjuggler_three_corners.jconf");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 168);
    EXPECT_NE(std::string(e.what()).find("has 3 <corners>"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("FloorScreen viewport"), std::string::npos) << e.what();
  }
}

TEST(ImportVrJuggler, NonRectangularCornersAreRejectedWithTheResidual) {
  // The upper-right corner 10 cm off the rectangle the other three make.
  std::string text =
      "<configuration><elements><display_window name=\"w\"><size>1000</size><size>1000</size>\n"
      "<surface_viewports><surface_viewport name=\"sv\">\n"
      "<lower_left_corner>-1</lower_left_corner><lower_left_corner>0</lower_left_corner><lower_left_corner>-1</lower_left_corner>\n"
      "<lower_right_corner>1</lower_right_corner><lower_right_corner>0</lower_right_corner><lower_right_corner>-1</lower_right_corner>\n"
      "<upper_right_corner>1.1</upper_right_corner><upper_right_corner>2</upper_right_corner><upper_right_corner>-1</upper_right_corner>\n"
      "<upper_left_corner>-1</upper_left_corner><upper_left_corner>2</upper_left_corner><upper_left_corner>-1</upper_left_corner>\n"
      "</surface_viewport></surface_viewports></display_window></elements></configuration>\n";
  try {
    importDisplayConfigText(text, "skew.jconf");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    const std::string m = e.what();
    EXPECT_NE(m.find("upper_right does not complete a rectangle"), std::string::npos) << m;
    EXPECT_NE(m.find("100 mm"), std::string::npos) << m;   // the residual
    EXPECT_NE(m.find("50 px"), std::string::npos) << m;    // at 2 mm per pixel
  }
}

TEST(ImportVrJuggler, BrokenXmlNamesTheLine) {
  try {
    importDisplayConfigText("<configuration>\n<elements>\n<display_window name=\"a\">\n</elements>\n</configuration>\n", "b.jconf");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("</elements> does not match <display_window> opened on line 3"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cavern
