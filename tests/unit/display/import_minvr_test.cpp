// MinVR .minvr import: corners by scope, units inferred from the tracker scale, LookAtMatrix head, errors.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";
constexpr double FT = 0.3048;

TEST(ImportMinVr, FourWallCaveInFeetInferredFromTheTrackerScale) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "minvr_cave_feet.minvr");
  EXPECT_EQ(cfg.sourceFormat, "minvr");
  EXPECT_EQ(cfg.sourceUnits, "ft");
  EXPECT_TRUE(hasNote(cfg, "inferred from TrackerUnitsToRoomUnitsScale 3.28084"));
  ASSERT_EQ(cfg.walls.size(), 4u);
  const WallConfig* front = wall(cfg, "FrontWall");
  ASSERT_NE(front, nullptr);
  // cavern converts feet by multiplying by 0.3048 (exact by definition).
  EXPECT_EQ(front->screen.lowerLeft, Vec3d(-4 * FT, -4 * FT, -4 * FT));
  EXPECT_EQ(front->screen.lowerRight, Vec3d(4 * FT, -4 * FT, -4 * FT));
  EXPECT_EQ(front->screen.upperLeft, Vec3d(-4 * FT, 4 * FT, -4 * FT));
  EXPECT_EQ(front->pixelWidth, 1280);   // Width from the parent scope
  EXPECT_EQ(front->pixelHeight, 1300);
  const WallConfig* floor = wall(cfg, "Floor");
  ASSERT_NE(floor, nullptr);
  EXPECT_EQ(floor->pixelHeight, 1280);  // its own Height wins over the parent's
  EXPECT_EQ(floor->screen.normal, Vec3d(0, 1, 0));
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.203 * FT, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
}

TEST(ImportMinVr, DesktopWithoutTrackerAssumesMetresAndReadsTheLookAtMatrix) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "minvr_desktop.minvr");
  EXPECT_EQ(cfg.sourceUnits, "m");
  EXPECT_TRUE(hasNote(cfg, "states no length unit"));
  ASSERT_EQ(cfg.walls.size(), 1u);
  EXPECT_EQ(cfg.walls[0].screen.lowerLeft, Vec3d(-0.32, -0.18, 0.0));
  EXPECT_EQ(cfg.walls[0].pixelWidth, 1280);
  EXPECT_FALSE(cfg.viewer.eyes.stereo);
  // The view matrix translates by -1 in z: the head is 1 m in front of the monitor.
  EXPECT_EQ(cfg.viewer.defaultHead.position, Vec3d(0, 0, 1));
}

TEST(ImportMinVr, ACornerWithTwoNumbersNamesItsLine) {
  try {
    importDisplayConfig(DATA + "minvr_bad_corner.minvr");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("BottomLeft: expected 3 numbers"), std::string::npos) << e.what();
  }
}

TEST(ImportMinVr, ATopRightOffTheRectangleIsRejectedWithItsResidual) {
  try {
    importDisplayConfig(DATA + "minvr_not_rectangle.minvr");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    const std::string m = e.what();
    EXPECT_NE(m.find("upper_right does not complete a rectangle"), std::string::npos) << m;
    EXPECT_NE(m.find("upper_right is 50 mm"), std::string::npos) << m;
  }
  // Accepted with a tolerance that covers it, the residual recorded.
  ImportOptions loose;
  loose.cornerToleranceMm = 60;
  const DisplayConfig cfg = importDisplayConfig(DATA + "minvr_not_rectangle.minvr", loose);
  ASSERT_TRUE(cfg.walls[0].residuals.fourthCornerMm.has_value());
  EXPECT_NEAR(*cfg.walls[0].residuals.fourthCornerMm, 50.0, 1e-9);
}

}  // namespace
}  // namespace cavern
