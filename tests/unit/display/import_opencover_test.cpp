// OpenCOVER / COVISE .xml import: screen centre, size and h/p/r in mm, host sections, known turn directions, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string DATA = std::string(CAVERN_SOURCE_DIR) + "/tests/data/import/";

TEST(ImportOpenCover, FiveSidedCaveFromHostSections) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "opencover_cave5.xml");
  EXPECT_EQ(cfg.sourceFormat, "opencover");
  EXPECT_EQ(cfg.sourceUnits, "mm");
  EXPECT_TRUE(hasNote(cfg, "states no length unit"));
  EXPECT_EQ(cfg.up, UpAxis::PosZ);
  // Six Screen entries; the two FRONT ones (passive stereo, one per eye) are one wall.
  ASSERT_EQ(cfg.walls.size(), 5u);
  EXPECT_TRUE(hasNote(cfg, "passive-stereo pair"));
  const WallConfig* front = wall(cfg, "FRONT");
  ASSERT_NE(front, nullptr);
  expectNear(front->screen.lowerLeft, Vec3d(-1.25, 1.25, -1.25), 1e-15, "front ll");
  expectNear(front->screen.normal, Vec3d(0, -1, 0), 1e-15, "front faces the viewer (-y)");
  EXPECT_EQ(front->pixelWidth, 1920);  // the front host's Window 0
  EXPECT_EQ(front->pixelHeight, 1200);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.065, 1e-15);
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
  expectNear(cfg.viewer.defaultHead.position, Vec3d(0, -0.5, 0.3), 1e-15, "ViewerPosition");
  // The default head looks along +y with z up, COVER's viewing direction.
  expectNear(cfg.viewer.defaultHead.transformVector(Vec3d(0, 0, -1)), Vec3d(0, 1, 0), 1e-15, "looks +y");
}

TEST(ImportOpenCover, KnownTurnDirectionsOfHeadingAndPitch) {
  // COVER: h = +90 turns a screen's front from -y to +x (the left wall of a CAVE, at originX < 0,
  // faces right into the CAVE); h = -90 faces -x; p = -90 makes a floor facing up whose image-up
  // runs along +y; p = +90 a ceiling facing down. Nothing is mirrored: COVER's frame is
  // right-handed, like cavern's.
  const DisplayConfig cfg = importDisplayConfig(DATA + "opencover_cave5.xml");
  const WallConfig* left = wall(cfg, "LEFT");
  const WallConfig* right = wall(cfg, "RIGHT");
  const WallConfig* bottom = wall(cfg, "BOTTOM");
  const WallConfig* ceiling = wall(cfg, "CEILING");
  ASSERT_TRUE(left && right && bottom && ceiling);
  EXPECT_EQ(left->screen.normal, Vec3d(1, 0, 0));
  EXPECT_EQ(left->screen.right, Vec3d(0, 1, 0));
  EXPECT_EQ(left->screen.lowerLeft, Vec3d(-1.25, -1.25, -1.25));
  EXPECT_EQ(right->screen.normal, Vec3d(-1, 0, 0));
  EXPECT_EQ(right->screen.right, Vec3d(0, -1, 0));
  EXPECT_EQ(bottom->screen.normal, Vec3d(0, 0, 1));
  EXPECT_EQ(bottom->screen.up, Vec3d(0, 1, 0));
  EXPECT_EQ(bottom->screen.lowerLeft, Vec3d(-1.25, -1.25, -1.25));
  EXPECT_EQ(ceiling->screen.normal, Vec3d(0, 0, -1));
  EXPECT_EQ(ceiling->screen.up, Vec3d(0, -1, 0));
}

TEST(ImportOpenCover, RollAndCombinedAnglesFollowCoversRotationOrder) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "opencover_rolled.xml");
  ASSERT_EQ(cfg.walls.size(), 2u);
  // r = 90 (about y): the 2 m width runs down (-z), the 1 m height along +x (worked by hand).
  const WallConfig* p = wall(cfg, "portrait");
  ASSERT_NE(p, nullptr);
  expectNear(p->screen.lowerLeft, Vec3d(-0.5, 2, 1), 1e-15, "portrait ll");
  expectNear(p->screen.lowerRight, Vec3d(-0.5, 2, -1), 1e-15, "portrait lr");
  expectNear(p->screen.upperLeft, Vec3d(0.5, 2, 1), 1e-15, "portrait ul");
  // h = 30, p = 20: R = Rz(30) Rx(20) applied to the local corners, with the matrices built here.
  const double h = 30 * std::numbers::pi / 180, pt = 20 * std::numbers::pi / 180;
  auto rot = [&](const Vec3d& v) {
    const Vec3d a(v.x, std::cos(pt) * v.y - std::sin(pt) * v.z, std::sin(pt) * v.y + std::cos(pt) * v.z);
    return Vec3d(std::cos(h) * a.x - std::sin(h) * a.y, std::sin(h) * a.x + std::cos(h) * a.y, a.z);
  };
  const Vec3d o(-1, 1.7320508075688772, 0);
  const WallConfig* t = wall(cfg, "turned");
  ASSERT_NE(t, nullptr);
  expectNear(t->screen.lowerLeft, o + rot(Vec3d(-1, 0, -0.5)), 1e-15, "turned ll");
  expectNear(t->screen.lowerRight, o + rot(Vec3d(1, 0, -0.5)), 1e-15, "turned lr");
  expectNear(t->screen.upperLeft, o + rot(Vec3d(-1, 0, 0.5)), 1e-15, "turned ul");
  // Turned 30 degrees left of straight ahead, the screen still faces the viewer at the origin.
  EXPECT_GT(glm::dot(t->screen.normal, -t->screen.centre()), 0.0);
  // No window in the file: a default pixel size, said so.
  EXPECT_TRUE(hasNote(cfg, "no pixel size"));
}

TEST(ImportOpenCover, ABadNumberNamesTheAttributeAndLine) {
  try {
    importDisplayConfig(DATA + "opencover_bad_number.xml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(e.path().find("Screen@width"), std::string::npos) << e.path();
    EXPECT_NE(std::string(e.what()).find("'2,5m' is not a number"), std::string::npos) << e.what();
  }
}

TEST(ImportOpenCover, AnUnclosedElementNamesWhereItOpened) {
  try {
    importDisplayConfig(DATA + "opencover_unclosed.xml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("</COVER> does not match <ScreenConfig> opened on line 5"), std::string::npos)
        << e.what();
  }
}

TEST(ImportOpenCover, UnitsOverrideReadsTheNumbersAsCentimetres) {
  ImportOptions cm;
  cm.units = "cm";
  const DisplayConfig mm = importDisplayConfig(DATA + "opencover_cave5.xml");
  const DisplayConfig c = importDisplayConfig(DATA + "opencover_cave5.xml", cm);
  ASSERT_EQ(c.walls.size(), mm.walls.size());
  EXPECT_EQ(c.sourceUnits, "cm");
  // Exactly: the file's -1250 read as cm is -12.5 m.
  EXPECT_EQ(wall(c, "LEFT")->screen.lowerLeft, Vec3d(-12.5, -12.5, -12.5));
  EXPECT_EQ(wall(mm, "LEFT")->screen.lowerLeft, Vec3d(-1.25, -1.25, -1.25));
}

}  // namespace
}  // namespace cavern
