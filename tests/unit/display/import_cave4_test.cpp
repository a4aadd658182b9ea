// The shipped cave4, written by hand in all seven site formats, imports to the same corners and the same projection.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/DisplayImport.h"
#include "cavern/display/Projection.h"

#include "import_test_support.h"

namespace cavern {
namespace {

const std::string SITES = std::string(CAVERN_SOURCE_DIR) + "/display_configs/sites/";

// cave4 as its issue states it (cavern frame: y up, metres, origin at the CAVE's centre 1 m above
// the floor), written here by hand: lower-left, lower-right, upper-left, pixels.
struct Wall4 {
  const char* name;
  Vec3d ll, lr, ul;
  int px, py;
};
const Wall4 CAVE4[] = {
    {"front", {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5}, 1024, 768},
    {"left", {-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5}, 1024, 768},
    {"right", {1.5, -1, -1.5}, {1.5, -1, 1.5}, {1.5, 1.25, -1.5}, 1024, 768},
    {"floor", {-1.5, -1, 1.5}, {1.5, -1, 1.5}, {-1.5, -1, -1.5}, 1024, 1024},
};

// The change of frame from cavern's cave4 frame to each file's own frame (metres), written by
// hand from how each file was laid out: sourceFromCave = (rotation, translation).
struct Frame {
  const char* file;
  SiteFormat format;
  Quatd rotation;    // cave -> source
  Vec3d translation; // metres, added after the rotation
  UpAxis up;
};

// +90 degrees about x: (x, y, z) -> (x, -z, y), i.e. y up / -z forward -> z up / +y forward.
const Quatd ZUP(std::cos(std::numbers::pi / 4), std::sin(std::numbers::pi / 4), 0, 0);
const Quatd ID(1, 0, 0, 0);

const Frame FRAMES[] = {
    {"cave4.pvx", SiteFormat::ParaView, ID, {0, 1, 0}, UpAxis::PosY},          // origin on the floor
    {"cave4.jconf", SiteFormat::VrJuggler, ID, {0, 1, 0}, UpAxis::PosY},       // origin on the floor
    {"cave4.cfg", SiteFormat::Vrui, ZUP, {0, 0, 1}, UpAxis::PosZ},             // z up, floor origin, inches
    {"cave4.sgct.json", SiteFormat::Sgct, ID, {0, 0, 0}, UpAxis::PosY},        // cave4's own frame
    {"cave4.opencover.xml", SiteFormat::OpenCover, ZUP, {0, 0, 0}, UpAxis::PosZ},  // z up, millimetres
    {"cave4.minvr", SiteFormat::MinVr, ID, {0, 0, 0}, UpAxis::PosY},           // feet
    {"cave4.eqc", SiteFormat::Equalizer, ID, {0, 0, 0}, UpAxis::PosY},         // cave4's own frame
};

Vec3d toSource(const Frame& f, const Vec3d& p) { return f.rotation * p + f.translation; }

TEST(ImportCave4, EverySiteFormatGivesCave4sCornersWithin1e9) {
  for (const Frame& f : FRAMES) {
    SCOPED_TRACE(f.file);
    const DisplayConfig cfg = importDisplayConfig(SITES + f.file);
    EXPECT_EQ(cfg.sourceFormat, siteFormatName(f.format));
    EXPECT_EQ(cfg.up, f.up);
    ASSERT_EQ(cfg.walls.size(), 4u);
    for (const Wall4& w : CAVE4) {
      const WallConfig* got = wall(cfg, w.name);
      ASSERT_NE(got, nullptr) << w.name;
      EXPECT_FALSE(got->headAttached);
      const Vec3d ur = w.lr + (w.ul - w.ll);
      expectNear(got->screen.lowerLeft, toSource(f, w.ll), 1e-9, std::string(w.name) + " lower-left");
      expectNear(got->screen.lowerRight, toSource(f, w.lr), 1e-9, std::string(w.name) + " lower-right");
      expectNear(got->screen.upperLeft, toSource(f, w.ul), 1e-9, std::string(w.name) + " upper-left");
      expectNear(got->screen.upperRight(), toSource(f, ur), 1e-9, std::string(w.name) + " upper-right");
      EXPECT_EQ(got->pixelWidth, w.px) << w.name;
      EXPECT_EQ(got->pixelHeight, w.py) << w.name;
    }
    EXPECT_NEAR(cfg.viewer.eyes.ipd(), 0.063, 1e-12);
    EXPECT_TRUE(cfg.viewer.eyes.stereo);
  }
}

TEST(ImportCave4, ShippedCave4JsonHasTheHandWrittenCorners) {
  const DisplayConfig cfg = loadAnyDisplayConfig(std::string(CAVERN_SOURCE_DIR) + "/display_configs/cave4.json");
  EXPECT_EQ(cfg.sourceFormat, "cavern");
  ASSERT_EQ(cfg.walls.size(), 4u);
  for (const Wall4& w : CAVE4) {
    const WallConfig* got = wall(cfg, w.name);
    ASSERT_NE(got, nullptr) << w.name;
    expectNear(got->screen.lowerLeft, w.ll, 0, w.name);
    expectNear(got->screen.lowerRight, w.lr, 0, w.name);
    expectNear(got->screen.upperLeft, w.ul, 0, w.name);
  }
}

// |a - b| <= tol * max(1, |b|)
void expectRel(double a, double b, double tol, const std::string& what) {
  EXPECT_LE(std::abs(a - b), tol * std::max(1.0, std::abs(b))) << what << ": " << a << " vs " << b;
}

TEST(ImportCave4, OnePhysicalHeadPoseGivesTheSameProjectionInEveryFrame) {
  // One physical head pose, in cave4's frame: standing off-centre, turned 25 degrees to the left,
  // looking 10 degrees down, head rolled 7 degrees.
  const Quatd turn = glm::angleAxis(25.0 * std::numbers::pi / 180, Vec3d(0, 1, 0)) *
                     glm::angleAxis(-10.0 * std::numbers::pi / 180, Vec3d(1, 0, 0)) *
                     glm::angleAxis(7.0 * std::numbers::pi / 180, Vec3d(0, 0, 1));
  const Pose headInCave{Vec3d(0.2, 0.55, 0.35), turn};
  const EyeModel eyes = EyeModel{}.withIpd(0.063);

  // The reference: cave4's corners written above, in cave4's frame.
  std::map<std::string, std::map<Eye, ViewSpec>> reference;
  for (const Wall4& w : CAVE4) {
    const std::optional<Screen> s = Screen::fromCorners(w.ll, w.lr, w.ul);
    ASSERT_TRUE(s);
    for (Eye e : {Eye::Left, Eye::Right})
      reference[w.name][e] = computeViewSpec(*s, headInCave.transformPoint(eyes.eyeInHead(e)), e, DEFAULT_NEAR_CAP);
  }

  for (const Frame& f : FRAMES) {
    SCOPED_TRACE(f.file);
    const DisplayConfig cfg = importDisplayConfig(SITES + f.file);
    // The same head, expressed in the file's own frame.
    const Pose head{toSource(f, headInCave.position), f.rotation * headInCave.orientation};
    const Viewer viewer{head, cfg.viewer.eyes};
    for (const Wall4& w : CAVE4) {
      const WallConfig* found = wall(cfg, w.name);
      ASSERT_NE(found, nullptr);
      for (Eye e : {Eye::Left, Eye::Right}) {
        const ViewSpec got = computeViewSpec(cfg.screenInRoom(*found, head), viewer.eyeInRoom(e), e, cfg.viewer.nearCap);
        const ViewSpec& ref = reference[w.name][e];
        const std::string what = std::string(w.name) + " " + std::string(eyeName(e));
        ASSERT_EQ(got.visible, ref.visible) << what;
        expectRel(got.left, ref.left, 1e-9, what + " l");
        expectRel(got.right, ref.right, 1e-9, what + " r");
        expectRel(got.bottom, ref.bottom, 1e-9, what + " b");
        expectRel(got.top, ref.top, 1e-9, what + " t");
        expectRel(got.nearPlane, ref.nearPlane, 1e-9, what + " near");
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r)
            expectRel(got.clipFromEye[c][r], ref.clipFromEye[c][r], 1e-9, what + " clipFromEye");
        // Both eyes see the front wall from inside: the pose really is inside the CAVE.
        if (std::string(w.name) == "front") {
          EXPECT_TRUE(got.visible);
        }
      }
    }
  }
}

}  // namespace
}  // namespace cavern
