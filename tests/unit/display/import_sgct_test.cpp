// SGCT .json import: ProjectionPlane, PlanarProjection (fov, distance, offset, yaw/pitch/roll and quaternion), errors.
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

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Rotation matrices written out (row-major, right-handed), for an independent reference.
struct M3 {
  double m[3][3];
  Vec3d operator*(const Vec3d& v) const {
    return Vec3d(m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                 m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z);
  }
  M3 operator*(const M3& o) const {
    M3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
    return r;
  }
};
M3 rx(double a) { return M3{{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }
M3 ry(double a) { return M3{{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }
M3 rz(double a) { return M3{{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }

TEST(ImportSgct, ProjectionPlaneFromTheDocumentation) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "sgct_projectionplane.json");
  EXPECT_EQ(cfg.sourceFormat, "sgct");
  ASSERT_EQ(cfg.walls.size(), 1u);
  const Screen& s = cfg.walls[0].screen;
  EXPECT_EQ(s.lowerLeft, Vec3d(-1.778, -1.0, 0.0));
  EXPECT_EQ(s.upperLeft, Vec3d(-1.778, 1.0, 0.0));
  EXPECT_EQ(s.lowerRight, Vec3d(1.778, -1.0, 0.0));  // lowerleft + upperright - upperleft
  EXPECT_EQ(cfg.walls[0].pixelWidth, 1280);
  EXPECT_EQ(cfg.walls[0].pixelHeight, 720);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.06, 1e-15);
  EXPECT_EQ(cfg.viewer.defaultHead.position, Vec3d(0, 0, 4));
  EXPECT_FALSE(cfg.viewer.eyes.stereo);  // no "stereo": SGCT's default is none
  EXPECT_TRUE(hasNote(cfg, "states no length unit"));
}

TEST(ImportSgct, PlanarProjectionYawPitchRollFollowsSgct) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "sgct_planar_orientation.json");
  ASSERT_EQ(cfg.walls.size(), 4u);
  // "tilted": hfov 80, vfov 50.534, yaw -50, pitch 25, roll 45, SGCT's default distance 10:
  // plane = Ry(-yaw) Rx(pitch) Rz(-roll) (+-10 tan 40, +-10 tan 25.267, -10).
  const M3 r = ry(rad(50.0)) * rx(rad(25.0)) * rz(rad(-45.0));
  const double x = 10 * std::tan(rad(40.0)), y = 10 * std::tan(rad(50.534 / 2));
  const WallConfig* t = wall(cfg, "tilted");
  ASSERT_NE(t, nullptr);
  expectNear(t->screen.lowerLeft, r * Vec3d(-x, -y, -10), 1e-12, "tilted ll");
  expectNear(t->screen.lowerRight, r * Vec3d(x, -y, -10), 1e-12, "tilted lr");
  expectNear(t->screen.upperLeft, r * Vec3d(-x, y, -10), 1e-12, "tilted ul");
  EXPECT_TRUE(hasNote(cfg, "SGCT's default 10"));
  // Yaw -50 pans left (centre at x < 0), pitch +25 tilts up (centre above).
  EXPECT_LT(t->screen.centre().x, 0);
  EXPECT_GT(t->screen.centre().y, 0);
  // "asymmetric": left 10, right 70, up 15, down 35 at distance 2, then offset +0.5 in x.
  const WallConfig* a = wall(cfg, "asymmetric");
  ASSERT_NE(a, nullptr);
  expectNear(a->screen.lowerLeft, Vec3d(0.5 - 2 * std::tan(rad(10)), -2 * std::tan(rad(35)), -2), 1e-14, "asym ll");
  expectNear(a->screen.lowerRight, Vec3d(0.5 + 2 * std::tan(rad(70)), -2 * std::tan(rad(35)), -2), 1e-14, "asym lr");
  expectNear(a->screen.upperLeft, Vec3d(0.5 - 2 * std::tan(rad(10)), 2 * std::tan(rad(15)), -2), 1e-14, "asym ul");
}

TEST(ImportSgct, PositiveYawPansToTheRightAndNothingIsMirrored) {
  // The known direction of SGCT's yaw: +90 looks along +x. The wall there faces back at the
  // viewer (normal -x) with its right edge towards +z: not mirrored (all SGCT frames are
  // right-handed, as is cavern's).
  const DisplayConfig cfg = importDisplayConfig(DATA + "sgct_planar_orientation.json");
  const WallConfig* r = wall(cfg, "right90");
  ASSERT_NE(r, nullptr);
  expectNear(r->screen.centre(), Vec3d(1, 0, 0), 1e-15, "centre");
  expectNear(r->screen.normal, Vec3d(-1, 0, 0), 1e-15, "normal");
  expectNear(r->screen.right, Vec3d(0, 0, 1), 1e-15, "right");
  expectNear(r->screen.lowerLeft, Vec3d(1, -1, -1), 1e-15, "ll");
  // The quaternion (x 0, y sin 45, z 0, w cos 45) is +90 degrees about y: it looks along -x.
  const WallConfig* q = wall(cfg, "quaternion");
  ASSERT_NE(q, nullptr);
  expectNear(q->screen.centre(), Vec3d(-1, 0, 0), 1e-15, "q centre");
  expectNear(q->screen.normal, Vec3d(1, 0, 0), 1e-15, "q normal");
}

TEST(ImportSgct, MultiNodeCaveWithPlanesAPlanarFloorAndASkippedFisheye) {
  const DisplayConfig cfg = importDisplayConfig(DATA + "sgct_cave.json");
  ASSERT_EQ(cfg.walls.size(), 4u);
  EXPECT_TRUE(hasNote(cfg, "FisheyeProjection"));
  const WallConfig* front = wall(cfg, "front");
  ASSERT_NE(front, nullptr);
  EXPECT_EQ(front->pixelWidth, 3840);
  EXPECT_EQ(front->pixelHeight, 1080);
  const WallConfig* left = wall(cfg, "sides_0");
  const WallConfig* right = wall(cfg, "sides_1");
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(left->pixelWidth, 1024);  // half of the 2048-pixel window
  EXPECT_EQ(right->screen.lowerRight, Vec3d(1.2, 0.0, 1.2));
  // The floor: pitch -90 looks down; 1.2 below the origin, offset up by 1.2 to y = 0.
  const WallConfig* floor = wall(cfg, "floor");
  ASSERT_NE(floor, nullptr);
  expectNear(floor->screen.lowerLeft, Vec3d(-1.2, 0, 1.2), 1e-15, "floor ll");
  expectNear(floor->screen.upperLeft, Vec3d(-1.2, 0, -1.2), 1e-15, "floor ul");
  expectNear(floor->screen.normal, Vec3d(0, 1, 0), 1e-15, "floor normal");
  EXPECT_TRUE(cfg.viewer.eyes.stereo);
  EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.064, 1e-15);
  EXPECT_EQ(cfg.viewer.defaultHead.position, Vec3d(0, 1.7, 0));
}

TEST(ImportSgct, ASyntaxErrorNamesItsLine) {
  try {
    importDisplayConfig(DATA + "sgct_syntax_error.json");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 10);  // the missing comma before "viewports"
    EXPECT_NE(std::string(e.what()).find("sgct_syntax_error.json:10"), std::string::npos) << e.what();
  }
}

TEST(ImportSgct, AMissingCornerNamesTheProjection) {
  try {
    importDisplayConfig(DATA + "sgct_missing_corner.json");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.path(), "/nodes/0/windows/0/viewports/0/projection");
    EXPECT_NE(std::string(e.what()).find("no \"upperright\""), std::string::npos) << e.what();
  }
}

TEST(ImportSgct, MixedOrientationFormsAreRejected) {
  const std::string text =
      "{\"nodes\": [{\"windows\": [{\"size\": {\"x\": 10, \"y\": 10}, \"viewports\": [{\"projection\": {\n"
      "\"type\": \"PlanarProjection\", \"fov\": {\"hfov\": 90, \"vfov\": 60},\n"
      "\"orientation\": {\"yaw\": 10, \"pitch\": 0, \"roll\": 0, \"w\": 1}}}]}]}]}\n";
  try {
    importDisplayConfigText(text, "mixed.json");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("mixes a quaternion"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
