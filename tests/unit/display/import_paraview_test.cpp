// ParaView .pvx import: corners, Geometry pixels, eye separation, assumed units, --units and malformed files.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";

const WallConfig& requireWall(const DisplayConfig& cfg, const std::string& name) {
  for (const WallConfig& w : cfg.walls)
    if (w.name == name) return w;
  ADD_FAILURE() << "no wall " << name;
  static WallConfig none;
  return none;
}

// The message of the InputError the import throws (empty if it does not throw).
std::string importError(const std::string& file, const ImportOptions& opts = {}) {
  try {
    importDisplayConfig(file, opts);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImportParaView, ThreeMachinesGiveTheirCornersAndGeometry) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "paraview_leftrightfloor.pvx");
  EXPECT_EQ(cfg.sourceFormat, "paraview");
  EXPECT_EQ(cfg.up, UpAxis::PosY);
  ASSERT_EQ(cfg.walls.size(), 3u);  // the console machine has no corners
  EXPECT_TRUE(hasNote(cfg, "console"));
  // UpperLeft = LowerLeft + (UpperRight - LowerRight), computed by hand from the file.
  const WallConfig& left = requireWall(cfg, "Left");
  EXPECT_EQ(left.screen.lowerLeft, Vec3d(-1.13, -0.635, 1.04));
  EXPECT_EQ(left.screen.lowerRight, Vec3d(-1.13, -0.635, -1.22));
  EXPECT_NEAR(left.screen.upperLeft.x, -1.13, 1e-15);
  EXPECT_NEAR(left.screen.upperLeft.y, 0.635, 1e-15);
  EXPECT_NEAR(left.screen.upperLeft.z, 1.04, 1e-15);
  EXPECT_NEAR(left.screen.width, 2.26, 1e-15);
  EXPECT_NEAR(left.screen.height, 1.27, 1e-15);
  EXPECT_EQ(left.pixelWidth, 640);
  EXPECT_EQ(left.pixelHeight, 360);
  // The floor faces up, its image's up runs towards -z.
  const WallConfig& floor = requireWall(cfg, "Floor");
  EXPECT_NEAR(floor.screen.normal.y, 1.0, 1e-15);
  EXPECT_NEAR(floor.screen.up.z, -1.0, 1e-15);
  // No <EyeSeparation>: ParaView's default, said so.
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.065, 1e-15);
  EXPECT_TRUE(hasNote(cfg, "ParaView's default 0.065"));
}

TEST(ImportParaView, NoUnitInTheFileIsNotedAsAssumedMetres) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "paraview_leftrightfloor.pvx");
  EXPECT_EQ(cfg.sourceUnits, "m");
  EXPECT_TRUE(hasNote(cfg, "the file states no length unit"));
  EXPECT_TRUE(hasNote(cfg, "--units"));
}

TEST(ImportParaView, UnitsOverrideScalesEveryCornerExactly) {
  const DisplayConfig m = importDisplayConfig(DATA + "paraview_leftrightfloor.pvx");
  ImportOptions cm;
  cm.units = "cm";
  const DisplayConfig c = importDisplayConfig(DATA + "paraview_leftrightfloor.pvx", cm);
  EXPECT_EQ(c.sourceUnits, "cm");
  EXPECT_TRUE(hasNote(c, "--units"));
  ASSERT_EQ(c.walls.size(), m.walls.size());
  for (size_t i = 0; i < m.walls.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      // cavern converts cm by dividing by 100 (correctly rounded), so this holds bit for bit.
      EXPECT_EQ(c.walls[i].screen.lowerLeft[k], m.walls[i].screen.lowerLeft[k] / 100.0);
      EXPECT_EQ(c.walls[i].screen.lowerRight[k], m.walls[i].screen.lowerRight[k] / 100.0);
    }
}

TEST(ImportParaView, LegacyUpperLeftAndAllFourCorners) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "paraview_legacy_upperleft.pvx");
  ASSERT_EQ(cfg.walls.size(), 2u);
  EXPECT_EQ(cfg.walls[0].screen.upperLeft, Vec3d(-1, 1, -1));
  EXPECT_EQ(cfg.walls[1].screen.upperRight(), Vec3d(3, 1, -1));
  ASSERT_TRUE(cfg.walls[1].residuals.fourthCornerMm.has_value());
  EXPECT_EQ(*cfg.walls[1].residuals.fourthCornerMm, 0.0);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.065, 1e-15);
  // No Geometry: a default pixel size, said so.
  EXPECT_EQ(cfg.walls[0].pixelWidth, 1920);
  EXPECT_EQ(cfg.walls[0].pixelHeight, 1920);
  EXPECT_TRUE(hasNote(cfg, "no pixel size"));
}

TEST(ImportParaView, TheTypoOfThePublishedExampleIsReportedWithItsLine) {
  const std::string msg = importError(DATA + "paraview_malformed.pvx");
  EXPECT_NE(msg.find("paraview_malformed.pvx:13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("LowerRight"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'0/05' is not a number"), std::string::npos) << msg;
}

TEST(ImportParaView, AMachineWithoutUpperRightNamesTheMachine) {
  const std::string text =
      "<pvx>\n"
      "  <Machine Name=\"front\" LowerLeft=\"-1 -1 -1\" LowerRight=\"1 -1 -1\"/>\n"
      "</pvx>\n";
  try {
    importDisplayConfigText(text, "half.pvx");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("no UpperRight"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"front\""), std::string::npos) << e.what();
  }
}

TEST(ImportParaView, SwappedCornersAreRejectedNotMirrored) {
  // Left and right of the front wall exchanged: seen from inside, the wall would be mirrored.
  const std::string text =
      "<pvx>\n"
      "  <Machine Name=\"left\" LowerLeft=\"-1 -1 1\" LowerRight=\"-1 -1 -1\" UpperRight=\"-1 1 -1\"/>\n"
      "  <Machine Name=\"front\" LowerLeft=\"1 -1 -1\" LowerRight=\"-1 -1 -1\" UpperRight=\"-1 1 -1\"/>\n"
      "  <Machine Name=\"floor\" LowerLeft=\"-1 -1 1\" LowerRight=\"1 -1 1\" UpperRight=\"1 -1 -1\"/>\n"
      "</pvx>\n";
  try {
    importDisplayConfigText(text, "swapped.pvx");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("faces away"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("swapped"), std::string::npos) << e.what();
  }
}

TEST(ImportParaView, NotAPvxRootIsAClearError) {
  try {
    importDisplayConfigText("<?xml version=\"1.0\"?>\n<Cluster/>\n", "x.pvx");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("<pvx>"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
