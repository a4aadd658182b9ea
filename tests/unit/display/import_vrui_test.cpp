// Vrui .cfg import: root-section choice, screens from origin and axes, rotateAngle, inchScale / meterScale, errors.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";
constexpr double IN = 0.0254;

TEST(ImportVrui, SeveralEnvironmentsNeedASection) {
  try {
    importDisplayConfig(DATA + "vrui_two_environments.cfg");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 9);  // section Vrui
    EXPECT_NE(std::string(e.what()).find("Desktop, cave.example.org"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--section"), std::string::npos) << e.what();
  }
  ImportOptions opts;
  opts.section = "no such";
  try {
    importDisplayConfig(DATA + "vrui_two_environments.cfg", opts);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no root section \"no such\""), std::string::npos) << e.what();
  }
}

TEST(ImportVrui, FourSidedCaveInInchesZUp) {
  ImportOptions opts;
  opts.section = "cave.example.org";
  const DisplayConfig cfg = importDisplayConfig(DATA + "vrui_two_environments.cfg", opts);
  EXPECT_EQ(cfg.name, "cave.example.org");
  EXPECT_EQ(cfg.sourceUnits, "in");
  EXPECT_FALSE(hasNote(cfg, "states no length unit"));  // inchScale 1.0 is stated
  EXPECT_EQ(cfg.up, UpAxis::PosZ);
  ASSERT_EQ(cfg.walls.size(), 4u);
  // Wall1: origin (-60, -60, 0), horizontal +y 120, vertical +z 96 (inches).
  const WallConfig* w1 = wall(cfg, "Wall1");
  ASSERT_NE(w1, nullptr);
  expectNear(w1->screen.lowerLeft, Vec3d(-60, -60, 0) * IN, 1e-15);
  expectNear(w1->screen.lowerRight, Vec3d(-60, 60, 0) * IN, 1e-15);
  expectNear(w1->screen.upperLeft, Vec3d(-60, -60, 96) * IN, 1e-15);
  EXPECT_EQ(w1->pixelWidth, 1400);
  EXPECT_EQ(w1->pixelHeight, 1120);
  // The floor: a vertical rectangle at y = -60 turned -90 degrees about x through (0, -60, 0):
  // its top edge swings forward to y = +60 on the floor (worked by hand).
  const WallConfig* fl = wall(cfg, "Floor");
  ASSERT_NE(fl, nullptr);
  expectNear(fl->screen.lowerLeft, Vec3d(-60, -60, 0) * IN, 1e-15);
  expectNear(fl->screen.lowerRight, Vec3d(60, -60, 0) * IN, 1e-15);
  expectNear(fl->screen.upperLeft, Vec3d(-60, 60, 0) * IN, 1e-15);
  expectNear(fl->screen.normal, Vec3d(0, 0, 1), 1e-15);
  EXPECT_TRUE(hasNote(cfg, "screen Floor: its window has no windowPos"));
  // Eyes 2.5 in apart (leftEyePosition, rightEyePosition of the first viewer).
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 2.5 * IN, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
  // Default head: headDeviceTransformation translate (0, -24, 66), looking along +y with z up.
  expectNear(cfg.viewer.defaultHead.position, Vec3d(0, -24, 66) * IN, 1e-15);
  expectNear(cfg.viewer.defaultHead.transformVector(Vec3d(0, 0, -1)), Vec3d(0, 1, 0), 1e-15);
  expectNear(cfg.viewer.defaultHead.transformVector(Vec3d(0, 1, 0)), Vec3d(0, 0, 1), 1e-15);
}

TEST(ImportVrui, MeterScaleOneIsMetres) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "vrui_meterscale.cfg");
  EXPECT_EQ(cfg.sourceUnits, "m");
  ASSERT_EQ(cfg.walls.size(), 2u);
  EXPECT_EQ(cfg.walls[1].screen.lowerLeft, Vec3d(0, 2, 0.5));
  EXPECT_EQ(cfg.walls[1].screen.lowerRight, Vec3d(2, 2, 0.5));
  EXPECT_EQ(cfg.walls[1].screen.upperLeft, Vec3d(0, 2, 2.0));
}

TEST(ImportVrui, NoScaleAssumesVruisInchesAndSaysSo) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "vrui_no_inchscale.cfg");
  EXPECT_EQ(cfg.sourceUnits, "in");
  EXPECT_TRUE(hasNote(cfg, "states no length unit"));
  EXPECT_TRUE(hasNote(cfg, "inchScale 1.0"));
  EXPECT_EQ(cfg.walls[0].screen.lowerLeft, Vec3d(-8, 0, -6) * IN);
  // --units m reads the same numbers as metres, exactly.
  ImportOptions m;
  m.units = "m";
  const DisplayConfig asM = importDisplayConfig(DATA + "vrui_no_inchscale.cfg", m);
  EXPECT_EQ(asM.sourceUnits, "m");
  EXPECT_EQ(asM.walls[0].screen.lowerLeft, Vec3d(-8, 0, -6));
  EXPECT_EQ(asM.walls[0].screen.upperLeft, Vec3d(-8, 0, 6));
}

TEST(ImportVrui, AnUnclosedSectionNamesWhereItOpened) {
  try {
    importDisplayConfig(DATA + "vrui_unclosed_section.cfg");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("never closed with 'endsection'"), std::string::npos) << e.what();
  }
}

TEST(ImportVrui, AMissingScreenSectionNamesTheList) {
  try {
    importDisplayConfig(DATA + "vrui_missing_screen.cfg");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("screenNames lists \"Screen2\""), std::string::npos) << e.what();
  }
}

TEST(ImportVrui, AVerticalAxisParallelToTheHorizontalIsRejected) {
  const std::string text =
      "section Vrui\n section D\n  screenNames (S)\n  section S\n   origin (0, 0, 0)\n"
      "   horizontalAxis (1, 0, 0)\n   verticalAxis (2, 0, 0)\n   width 1\n   height 1\n  endsection\n endsection\nendsection\n";
  try {
    importDisplayConfigText(text, "par.cfg");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
