// Tests reading display configs: defaults, viewer, units, centre-form angles, writer, shipped files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/base/Json.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"

namespace cavern {
namespace {

const std::string SHIPPED = std::string(CAVERN_SOURCE_DIR) + "/display_configs/";

void expectVecNear(const Vec3d& got, const Vec3d& want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

// Bitwise equality of two doubles (so -0 and 0 differ, as a round trip must keep them).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const Vec3d& a, const Vec3d& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
bool same(const Quatd& a, const Quatd& b) { return same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
bool same(const Pose& a, const Pose& b) { return same(a.position, b.position) && same(a.orientation, b.orientation); }

const char* MINIMAL = R"({
  "cavern_display": 1,
  "name": "mini",
  "units": "m",
  "up": "y",
  "walls": [
    {"name": "front", "resolution": [1024, 768],
     "corners": {"lower_left": [-1.5, -1, -1.5], "lower_right": [1.5, -1, -1.5], "upper_left": [-1.5, 1.25, -1.5]}}
  ]
})";

TEST(DisplayConfig, MinimalConfigGetsTheDocumentedDefaults) {
  const DisplayConfig c = parseDisplayConfig(MINIMAL, "mini.json");
  EXPECT_EQ(c.file, "mini.json");
  EXPECT_EQ(c.name, "mini");
  EXPECT_EQ(c.description, "");
  EXPECT_EQ(c.sourceFormat, "cavern");
  EXPECT_EQ(c.sourceUnits, "m");
  EXPECT_EQ(c.up, UpAxis::PosY);
  EXPECT_EQ(c.viewer.eyes.leftEyeInHead, Vec3d(-0.0315, 0, 0));
  EXPECT_EQ(c.viewer.eyes.rightEyeInHead, Vec3d(0.0315, 0, 0));
  EXPECT_TRUE(c.viewer.eyes.stereo);
  EXPECT_EQ(c.viewer.nearCap, 0.05);
  EXPECT_EQ(c.viewer.rateHz, 90.0);
  EXPECT_TRUE(same(c.viewer.defaultHead, Pose{}));
  EXPECT_TRUE(same(c.viewer.tracking.roomFromTracker, Pose{}));
  EXPECT_TRUE(same(c.viewer.tracking.sensorFromHead, Pose{}));
  ASSERT_EQ(c.walls.size(), 1u);
  const WallConfig& w = c.walls[0];
  EXPECT_EQ(w.name, "front");
  EXPECT_EQ(w.output, "front");
  EXPECT_FALSE(w.headAttached);
  EXPECT_EQ(w.pixelWidth, 1024);
  EXPECT_EQ(w.pixelHeight, 768);
  EXPECT_EQ(w.source.file, "mini.json");
  EXPECT_EQ(w.source.line, 7);
  EXPECT_EQ(w.source.path, "/walls/0");
  EXPECT_EQ(w.screen.lowerLeft, Vec3d(-1.5, -1, -1.5));
  EXPECT_EQ(w.screen.lowerRight, Vec3d(1.5, -1, -1.5));
  EXPECT_EQ(w.screen.upperLeft, Vec3d(-1.5, 1.25, -1.5));
  EXPECT_EQ(w.screen.normal, Vec3d(0, 0, 1));
  EXPECT_EQ(w.screen.width, 3.0);
  EXPECT_EQ(w.screen.height, 2.25);
  EXPECT_FALSE(w.residuals.fourthCornerMm.has_value());
  EXPECT_EQ(w.residuals.repair, "");
  EXPECT_TRUE(c.notes.empty());
}

TEST(DisplayConfig, ViewerFieldsAreReadInTheFileUnits) {
  const std::string text = R"({
  "cavern_display": 1, "name": "v", "description": "a \"viewer\" test", "units": "cm", "up": "+z",
  "viewer": {
    "eyes": {"left": [-3, 1, 0.2], "right": [4, 1, 0.2]},
    "ipd": 6,
    "sensor_to_head": {"position": [0, -8, 5], "orientation": [2, 0, 0, 0]},
    "tracker_to_room": {"position": [100, 200, 0], "orientation": [0, 0, 0, 3]},
    "near": 2,
    "stereo": false,
    "rate_hz": 59.94,
    "default_head": {"position": [10, -50, 170], "orientation": [1, 1, 0, 0]}
  },
  "walls": [{"name": "w", "output": "out-1", "resolution": [100, 50],
             "center": [0, 100, 150], "width": 200, "height": 100}]
})";
  const DisplayConfig c = parseDisplayConfig(text, "v.json");
  EXPECT_EQ(c.description, "a \"viewer\" test");
  EXPECT_EQ(c.sourceUnits, "cm");
  EXPECT_EQ(c.up, UpAxis::PosZ);
  // Eyes midpoint (0.005, 0.01, 0.002) m, axis +x, rescaled to 0.06 m apart.
  expectVecNear(c.viewer.eyes.leftEyeInHead, Vec3d(0.005 - 0.03, 0.01, 0.002), 1e-15, "left eye");
  expectVecNear(c.viewer.eyes.rightEyeInHead, Vec3d(0.005 + 0.03, 0.01, 0.002), 1e-15, "right eye");
  EXPECT_NEAR(c.viewer.eyes.ipd(), 0.06, 1e-15);
  expectVecNear(c.viewer.tracking.sensorFromHead.position, Vec3d(0, -0.08, 0.05), 1e-15, "sensor_to_head");
  EXPECT_EQ(c.viewer.tracking.sensorFromHead.orientation, Quatd(1, 0, 0, 0));  // normalized
  expectVecNear(c.viewer.tracking.roomFromTracker.position, Vec3d(1, 2, 0), 1e-15, "tracker_to_room");
  EXPECT_EQ(c.viewer.tracking.roomFromTracker.orientation, Quatd(0, 0, 0, 1));
  EXPECT_NEAR(c.viewer.nearCap, 0.02, 1e-17);
  EXPECT_FALSE(c.viewer.eyes.stereo);
  EXPECT_EQ(c.viewer.rateHz, 59.94);
  expectVecNear(c.viewer.defaultHead.position, Vec3d(0.1, -0.5, 1.7), 1e-15, "default head");
  const double h = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(c.viewer.defaultHead.orientation.w, h, 1e-16);
  EXPECT_NEAR(c.viewer.defaultHead.orientation.x, h, 1e-16);
  EXPECT_EQ(c.walls[0].output, "out-1");
  EXPECT_EQ(c.walls[0].pixelWidth, 100);
  EXPECT_EQ(c.walls[0].pixelHeight, 50);
}

// cave4's corners (metres), written into a file in another unit.
struct NamedCorners {
  const char* name;
  int pw, ph;
  Vec3d ll, lr, ul, ur;
};
const NamedCorners CAVE4[] = {
    {"front", 1024, 768, {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5}, {1.5, 1.25, -1.5}},
    {"left", 1024, 768, {-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5}, {-1.5, 1.25, -1.5}},
    {"right", 1024, 768, {1.5, -1, -1.5}, {1.5, -1, 1.5}, {1.5, 1.25, -1.5}, {1.5, 1.25, 1.5}},
    {"floor", 1024, 1024, {-1.5, -1, 1.5}, {1.5, -1, 1.5}, {-1.5, -1, -1.5}, {1.5, -1, -1.5}},
};

std::string caveInUnit(const std::string& unit, long double metresPerUnit) {
  auto v = [&](const Vec3d& m) {
    std::string s = "[";
    for (int i = 0; i < 3; ++i) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.17Lg", static_cast<long double>(m[i]) / metresPerUnit);
      s += std::string(buf) + (i < 2 ? ", " : "]");
    }
    return s;
  };
  auto len = [&](double m) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.17Lg", static_cast<long double>(m) / metresPerUnit);
    return std::string(buf);
  };
  std::string t = "{\"cavern_display\": 1, \"name\": \"cave4\", \"units\": \"" + unit + "\", \"up\": \"+y\",\n";
  t += "\"viewer\": {\"ipd\": " + len(0.063) + ", \"near\": " + len(0.05) + ", \"default_head\": {\"position\": " +
       v(Vec3d(0, 0.65, 0.3)) + "}},\n\"walls\": [\n";
  bool first = true;
  for (const NamedCorners& w : CAVE4) {
    if (!first) t += ",\n";
    first = false;
    t += "{\"name\": \"" + std::string(w.name) + "\", \"resolution\": [" + std::to_string(w.pw) + ", " + std::to_string(w.ph) +
         "], \"corners\": {\"lower_left\": " + v(w.ll) + ", \"lower_right\": " + v(w.lr) + ", \"upper_left\": " + v(w.ul) +
         ", \"upper_right\": " + v(w.ur) + "}}";
  }
  return t + "\n]}";
}

TEST(DisplayConfig, TheSameCaveInEveryUnitGivesTheSameCornersInMetres) {
  const std::pair<const char*, long double> units[] = {
      {"m", 1.0L}, {"cm", 0.01L}, {"mm", 0.001L}, {"in", 0.0254L}, {"ft", 0.3048L}};
  for (const auto& [unit, metres] : units) {
    const DisplayConfig c = parseDisplayConfig(caveInUnit(unit, metres), std::string("cave4_") + unit + ".json");
    EXPECT_EQ(c.sourceUnits, unit);
    ASSERT_EQ(c.walls.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      const Screen& s = c.walls[i].screen;
      const std::string what = std::string(unit) + " " + CAVE4[i].name;
      expectVecNear(s.lowerLeft, CAVE4[i].ll, 1e-12, what + " lower_left");
      expectVecNear(s.lowerRight, CAVE4[i].lr, 1e-12, what + " lower_right");
      expectVecNear(s.upperLeft, CAVE4[i].ul, 1e-12, what + " upper_left");
      expectVecNear(s.upperRight(), CAVE4[i].ur, 1e-12, what + " upper_right");
      EXPECT_LE(std::abs(glm::dot(s.right, s.up)), 1e-12) << what;
    }
    EXPECT_NEAR(c.viewer.eyes.ipd(), 0.063, 1e-12) << unit;
    EXPECT_NEAR(c.viewer.nearCap, 0.05, 1e-12) << unit;
    expectVecNear(c.viewer.defaultHead.position, Vec3d(0, 0.65, 0.3), 1e-12, std::string(unit) + " head");
  }
}

// A one-wall config in the centre form.
DisplayConfig centreWall(const std::string& up, const std::string& centre, double w, double h, const std::string& angles,
                         const std::string& head = "[0, 0.65, 0.3]") {
  const std::string t = "{\"cavern_display\": 1, \"name\": \"c\", \"units\": \"m\", \"up\": \"" + up +
                        "\", \"viewer\": {\"default_head\": {\"position\": " + head + "}}, \"walls\": [{\"name\": \"w\", "
                        "\"resolution\": [1000, 1000], \"center\": " + centre + ", \"width\": " + std::to_string(w) +
                        ", \"height\": " + std::to_string(h) + angles + "}]}";
  return parseDisplayConfig(t, "c.json");
}

TEST(DisplayConfig, CentreFormHeading90IsTheLeftWallOfCave4) {
  const Screen s = centreWall("+y", "[-1.5, 0.125, 0]", 3, 2.25, ", \"heading\": 90").walls[0].screen;
  // Hand-derived: heading +90 about +y turns the normal +z -> +x and the right axis +x -> -z.
  expectVecNear(s.lowerLeft, Vec3d(-1.5, -1, 1.5), 1e-12, "lower_left");
  expectVecNear(s.lowerRight, Vec3d(-1.5, -1, -1.5), 1e-12, "lower_right");
  expectVecNear(s.upperLeft, Vec3d(-1.5, 1.25, 1.5), 1e-12, "upper_left");
  expectVecNear(s.normal, Vec3d(1, 0, 0), 1e-15, "normal");
}

TEST(DisplayConfig, CentreFormPitchMinus90IsTheFloorOfCave4) {
  const Screen s = centreWall("+y", "[0, -1, 0]", 3, 3, ", \"pitch\": -90").walls[0].screen;
  expectVecNear(s.lowerLeft, Vec3d(-1.5, -1, 1.5), 1e-12, "lower_left");
  expectVecNear(s.lowerRight, Vec3d(1.5, -1, 1.5), 1e-12, "lower_right");
  expectVecNear(s.upperLeft, Vec3d(-1.5, -1, -1.5), 1e-12, "upper_left");
  expectVecNear(s.up, Vec3d(0, 0, -1), 1e-15, "image up along -z");
  expectVecNear(s.normal, Vec3d(0, 1, 0), 1e-15, "facing +y");
}

TEST(DisplayConfig, CentreFormRollTurnsAboutTheNormal) {
  // Roll +90 about +z: right +x -> +y, up +y -> -x.
  const Screen s = centreWall("+y", "[0, 0, -1.5]", 2, 1, ", \"roll\": 90").walls[0].screen;
  expectVecNear(s.lowerLeft, Vec3d(0.5, -1, -1.5), 1e-12, "lower_left");
  expectVecNear(s.lowerRight, Vec3d(0.5, 1, -1.5), 1e-12, "lower_right");
  expectVecNear(s.upperLeft, Vec3d(-0.5, -1, -1.5), 1e-12, "upper_left");
  expectVecNear(s.normal, Vec3d(0, 0, 1), 1e-15, "normal");
}

TEST(DisplayConfig, CentreFormAnglesAreIntrinsicHeadingThenPitch) {
  // heading 90 then pitch 30 about the turned right axis (-z): R = Ry(90) Rx(30), by hand.
  const Screen s = centreWall("+y", "[-1.5, 0.125, 0]", 2, 1, ", \"heading\": 90, \"pitch\": 30").walls[0].screen;
  const long double c30 = std::sqrt(3.0L) / 2.0L, s30 = 0.5L;
  const Vec3d right(0, 0, -1);
  const Vec3d up(static_cast<double>(s30), static_cast<double>(c30), 0);
  const Vec3d normal(static_cast<double>(c30), static_cast<double>(-s30), 0);
  expectVecNear(s.right, right, 1e-15, "right");
  expectVecNear(s.up, up, 1e-15, "up");
  expectVecNear(s.normal, normal, 1e-15, "normal");
  const long double ll[3] = {-1.5L - 0.5L * s30, 0.125L - 0.5L * c30, 1.0L};
  expectVecNear(s.lowerLeft, Vec3d(static_cast<double>(ll[0]), static_cast<double>(ll[1]), static_cast<double>(ll[2])), 1e-12,
                "lower_left");
  // The extrinsic order (pitch about the fixed x first... i.e. Rx(30) Ry(90)) would give normal +x: not this.
  EXPECT_GT(std::abs(s.normal.y), 0.4);
}

TEST(DisplayConfig, CentreFormWithZUpUsesTheZUpReferenceBasis) {
  // +z up: vr0 = +x, vu0 = +z, vn0 = -y.
  const Screen a = centreWall("+z", "[0, 2, 1]", 2, 1, "", "[0, 0, 0]").walls[0].screen;
  expectVecNear(a.lowerLeft, Vec3d(-1, 2, 0.5), 1e-12, "lower_left");
  expectVecNear(a.lowerRight, Vec3d(1, 2, 0.5), 1e-12, "lower_right");
  expectVecNear(a.upperLeft, Vec3d(-1, 2, 1.5), 1e-12, "upper_left");
  expectVecNear(a.normal, Vec3d(0, -1, 0), 1e-15, "normal");
  // Heading 90 about +z: right +x -> +y, normal -y -> +x.
  const Screen b = centreWall("+z", "[-2, 0, 1]", 2, 1, ", \"heading\": 90", "[0, 0, 0]").walls[0].screen;
  expectVecNear(b.lowerLeft, Vec3d(-2, -1, 0.5), 1e-12, "lower_left");
  expectVecNear(b.lowerRight, Vec3d(-2, 1, 0.5), 1e-12, "lower_right");
  expectVecNear(b.upperLeft, Vec3d(-2, -1, 1.5), 1e-12, "upper_left");
  expectVecNear(b.normal, Vec3d(1, 0, 0), 1e-15, "normal");
  // +x up: vr0 = +y, vu0 = +x, vn0 = +y x +x = -z.
  const Screen c = centreWall("+x", "[1, 0, 2]", 2, 1, "", "[0, 0, 0]").walls[0].screen;
  expectVecNear(c.lowerLeft, Vec3d(0.5, -1, 2), 1e-12, "lower_left");
  expectVecNear(c.lowerRight, Vec3d(0.5, 1, 2), 1e-12, "lower_right");
  expectVecNear(c.upperLeft, Vec3d(1.5, -1, 2), 1e-12, "upper_left");
  expectVecNear(c.normal, Vec3d(0, 0, -1), 1e-15, "normal");
}

void expectSameConfig(const DisplayConfig& a, const DisplayConfig& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  EXPECT_EQ(a.description, b.description) << what;
  EXPECT_EQ(a.up, b.up) << what;
  EXPECT_TRUE(same(a.viewer.eyes.leftEyeInHead, b.viewer.eyes.leftEyeInHead)) << what;
  EXPECT_TRUE(same(a.viewer.eyes.rightEyeInHead, b.viewer.eyes.rightEyeInHead)) << what;
  EXPECT_EQ(a.viewer.eyes.stereo, b.viewer.eyes.stereo) << what;
  EXPECT_TRUE(same(a.viewer.tracking.roomFromTracker, b.viewer.tracking.roomFromTracker)) << what;
  EXPECT_TRUE(same(a.viewer.tracking.sensorFromHead, b.viewer.tracking.sensorFromHead)) << what;
  EXPECT_TRUE(same(a.viewer.nearCap, b.viewer.nearCap)) << what;
  EXPECT_TRUE(same(a.viewer.rateHz, b.viewer.rateHz)) << what;
  EXPECT_TRUE(same(a.viewer.defaultHead, b.viewer.defaultHead)) << what;
  ASSERT_EQ(a.walls.size(), b.walls.size()) << what;
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    const WallConfig &x = a.walls[i], &y = b.walls[i];
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.output, y.output) << what;
    EXPECT_EQ(x.pixelWidth, y.pixelWidth) << what;
    EXPECT_EQ(x.pixelHeight, y.pixelHeight) << what;
    EXPECT_EQ(x.headAttached, y.headAttached) << what;
    const Screen &s = x.screen, &t = y.screen;
    EXPECT_TRUE(same(s.lowerLeft, t.lowerLeft) && same(s.lowerRight, t.lowerRight) && same(s.upperLeft, t.upperLeft))
        << what << " " << x.name;
    EXPECT_TRUE(same(s.right, t.right) && same(s.up, t.up) && same(s.normal, t.normal)) << what << " " << x.name;
    EXPECT_TRUE(same(s.width, t.width) && same(s.height, t.height)) << what << " " << x.name;
  }
}

std::vector<std::filesystem::path> shippedConfigs() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(SHIPPED))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(DisplayConfig, WriterRoundTripsEveryShippedConfigBitForBit) {
  const auto files = shippedConfigs();
  ASSERT_GE(files.size(), 6u);
  for (const auto& f : files) {
    const DisplayConfig a = loadDisplayConfig(f);
    const std::string text = writeDisplayConfigJson(a);
    const DisplayConfig b = parseDisplayConfig(text, "written.json");
    expectSameConfig(a, b, f.filename().string());
    EXPECT_EQ(b.sourceUnits, "m");
    EXPECT_EQ(writeDisplayConfigJson(b), text) << f;  // writing is idempotent
    // Metres, all four corners, read independently of the config reader.
    const JsonValue j = parseJson(text, "written.json");
    EXPECT_EQ(j.find("units")->text, "m");
    const JsonValue* walls = j.find("walls");
    ASSERT_EQ(walls->items.size(), a.walls.size());
    for (std::size_t i = 0; i < a.walls.size(); ++i) {
      const JsonValue* corners = walls->items[i].find("corners");
      ASSERT_NE(corners, nullptr);
      ASSERT_EQ(corners->members.size(), 4u);
      const JsonValue* ur = corners->find("upper_right");
      ASSERT_NE(ur, nullptr);
      const Vec3d want = a.walls[i].screen.upperRight();
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(ur->items[k].number, want[k])) << f << " " << ur->items[k].text;
    }
  }
}

TEST(DisplayConfig, WriterRoundTripsARepairedConfigAndAnUnusualViewer) {
  const std::string text = R"({
  "cavern_display": 1, "name": "odd \u00e9 \"q\"", "units": "in", "up": "-x",
  "viewer": {"eyes": {"left": [-1.3, 0.1, 0.2], "right": [1.2, 0.1, 0.21]}, "ipd": 2.6,
             "sensor_to_head": {"position": [0.3, 0.1, -0.7], "orientation": [0.3, -0.2, 0.7, 0.1]},
             "tracker_to_room": {"orientation": [-1, 0.001, 0, 0]}, "near": 1.1, "stereo": false, "rate_hz": 119.88,
             "default_head": {"position": [0, 0, 60]}},
  "walls": [{"name": "a", "resolution": [1920, 1200], "attached_to": "head",
             "corners": {"lower_left": [-10, -6, -20], "lower_right": [10, -6, -20.01], "upper_left": [-10.005, 6, -20]}},
            {"name": "b", "output": "B_2", "resolution": [640, 480], "center": [3, 1, 40], "width": 33.3, "height": 25,
             "heading": 17.5, "pitch": -3.25, "roll": 1.5}]
})";
  const DisplayConfig a = parseDisplayConfig(text, "odd.json");
  ASSERT_FALSE(a.walls[0].residuals.repair.empty());  // a skewed, slightly tilted head-attached wall
  const DisplayConfig b = parseDisplayConfig(writeDisplayConfigJson(a), "written.json");
  expectSameConfig(a, b, "odd");
  EXPECT_TRUE(b.walls[0].residuals.repair.empty());  // the written corners are already a rectangle
  EXPECT_TRUE(b.notes.empty());
}

TEST(DisplayConfig, EveryShippedConfigLoadsCleanlyAndEveryWallIsVisibleFromTheDefaultHead) {
  std::map<std::string, DisplayConfig> byName;
  for (const auto& f : shippedConfigs()) {
    DisplayConfig c;
    ASSERT_NO_THROW(c = loadDisplayConfig(f)) << f;
    EXPECT_EQ(c.file, f.string());
    EXPECT_FALSE(c.description.empty()) << f;
    EXPECT_TRUE(c.notes.empty()) << f << ": " << (c.notes.empty() ? "" : c.notes[0]);  // exact rectangles: no repair
    EXPECT_EQ(c.name + ".json", f.filename().string());
    const Viewer viewer{c.viewer.defaultHead, c.viewer.eyes};
    for (const WallConfig& w : c.walls) {
      const Screen s = c.screenInRoom(w, viewer.roomFromHead);
      for (Eye e : c.viewer.eyes.eyes()) {
        const ViewSpec v = computeViewSpec(s, viewer.eyeInRoom(e), e, c.viewer.nearCap);
        EXPECT_TRUE(v.visible) << f << " " << w.name << " " << eyeName(e);
        EXPECT_GT(v.distance, 0.0);
        EXPECT_LE(v.nearPlane, 0.5 * v.distance);
      }
      EXPECT_GT(w.pixelWidth, 0);
      EXPECT_GT(w.pixelHeight, 0);
      EXPECT_LE(std::abs(glm::dot(w.screen.right, w.screen.up)), 1e-12);
    }
    byName[c.name] = c;
  }
  for (const char* n : {"cave4", "cave6", "powerwall3x2", "curved7", "fishtank", "hmd"})
    EXPECT_TRUE(byName.count(n)) << n << " missing from display_configs/";
}

TEST(DisplayConfig, ShippedCave4IsTheSpecifiedCave) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "cave4.json");
  EXPECT_EQ(c.up, UpAxis::PosY);
  EXPECT_EQ(c.sourceUnits, "m");
  ASSERT_EQ(c.walls.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const WallConfig& w = c.walls[i];
    EXPECT_EQ(w.name, CAVE4[i].name);
    EXPECT_EQ(w.pixelWidth, CAVE4[i].pw);
    EXPECT_EQ(w.pixelHeight, CAVE4[i].ph);
    EXPECT_EQ(w.screen.lowerLeft, CAVE4[i].ll) << w.name;
    EXPECT_EQ(w.screen.lowerRight, CAVE4[i].lr) << w.name;
    EXPECT_EQ(w.screen.upperLeft, CAVE4[i].ul) << w.name;
    EXPECT_EQ(w.screen.upperRight(), CAVE4[i].ur) << w.name;
    ASSERT_TRUE(w.residuals.fourthCornerMm.has_value());
    EXPECT_EQ(*w.residuals.fourthCornerMm, 0.0);
  }
  EXPECT_EQ(c.walls[0].screen.width, 3.0);
  EXPECT_EQ(c.walls[0].screen.height, 2.25);
  EXPECT_EQ(c.walls[3].screen.height, 3.0);
  EXPECT_EQ(c.viewer.defaultHead.position, Vec3d(0, 0.65, 0.3));
  EXPECT_EQ(c.viewer.defaultHead.orientation, Quatd(1, 0, 0, 0));
  EXPECT_NEAR(c.viewer.eyes.ipd(), 0.063, 1e-15);
  EXPECT_TRUE(c.viewer.eyes.stereo);
}

TEST(DisplayConfig, ShippedCave6IsAClosedCubeAroundTheViewer) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "cave6.json");
  EXPECT_EQ(c.sourceUnits, "mm");
  ASSERT_EQ(c.walls.size(), 6u);
  std::vector<Vec3d> normals;
  for (const WallConfig& w : c.walls) {
    EXPECT_EQ(w.screen.width, 3.0) << w.name;
    EXPECT_EQ(w.screen.height, 3.0) << w.name;
    for (const Vec3d& p : {w.screen.lowerLeft, w.screen.lowerRight, w.screen.upperLeft, w.screen.upperRight()})
      for (int k = 0; k < 3; ++k) EXPECT_EQ(std::abs(p[k]), 1.5) << w.name;  // a cube vertex
    // Each wall faces the centre from one face of the cube.
    EXPECT_NEAR(glm::dot(w.screen.normal, w.screen.centre()), -1.5, 1e-15) << w.name;
    normals.push_back(w.screen.normal);
  }
  for (std::size_t i = 0; i < normals.size(); ++i)
    for (std::size_t j = i + 1; j < normals.size(); ++j) EXPECT_LT(glm::dot(normals[i], normals[j]), 0.5);
  EXPECT_EQ(c.walls[3].name, "back");
  EXPECT_EQ(c.walls[3].screen.normal, Vec3d(0, 0, -1));
  expectVecNear(c.viewer.defaultHead.position, Vec3d(0, 0.2, 0.3), 1e-15, "head");
}

TEST(DisplayConfig, ShippedPowerwallTilesAreAdjacentWithSquarePixels) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "powerwall3x2.json");
  EXPECT_EQ(c.sourceUnits, "cm");
  ASSERT_EQ(c.walls.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const WallConfig& w = c.walls[i];
    const int col = static_cast<int>(i % 3), row = static_cast<int>(i / 3);
    // Hand layout: 2 m x 1.125 m tiles, the wall's lower-left at (-3, 0.5, -2.5).
    expectVecNear(w.screen.lowerLeft, Vec3d(-3.0 + 2.0 * col, 0.5 + 1.125 * row, -2.5), 1e-12, w.name);
    expectVecNear(w.screen.upperRight(), Vec3d(-1.0 + 2.0 * col, 1.625 + 1.125 * row, -2.5), 1e-12, w.name);
    EXPECT_EQ(w.pixelWidth, 1920);
    EXPECT_EQ(w.pixelHeight, 1080);
    EXPECT_NEAR(w.pixelPitchX(), w.pixelPitchY(), 1e-15) << w.name;
    EXPECT_EQ(w.screen.normal, Vec3d(0, 0, 1));
  }
}

TEST(DisplayConfig, ShippedCurvedWallIsSevenChordsOfA150DegreeArc) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "curved7.json");
  ASSERT_EQ(c.walls.size(), 7u);
  const long double pi = 3.14159265358979323846L;
  const long double chord = 2.0L * 3.0L * std::sin(150.0L / 7.0L / 2.0L * pi / 180.0L);
  for (std::size_t i = 0; i < 7; ++i) {
    const Screen& s = c.walls[i].screen;
    EXPECT_NEAR(s.width, static_cast<double>(chord), 1e-12);
    EXPECT_NEAR(s.height, 2.0, 1e-12);
    // Both lower corners on the arc of radius 3 about the y axis, on the floor.
    for (const Vec3d& p : {s.lowerLeft, s.lowerRight}) {
      EXPECT_NEAR(std::hypot(p.x, p.z), 3.0, 1e-12) << i;
      EXPECT_NEAR(p.y, 0.0, 1e-12);
    }
    // The normal points at the axis.
    const Vec3d toAxis = glm::normalize(Vec3d(-s.centre().x, 0, -s.centre().z));
    expectVecNear(s.normal, toAxis, 1e-12, "normal");
    if (i + 1 < 7) expectVecNear(s.lowerRight, c.walls[i + 1].screen.lowerLeft, 1e-12, "seam");
  }
  const Vec3d a = c.walls[0].screen.lowerLeft, b = c.walls[6].screen.lowerRight;
  const double span = std::acos(glm::dot(glm::normalize(Vec3d(a.x, 0, a.z)), glm::normalize(Vec3d(b.x, 0, b.z))));
  EXPECT_NEAR(span * 180.0 / std::numbers::pi, 150.0, 1e-9);
  EXPECT_LT(a.x, 0);  // segment0 on the viewer's left
}

TEST(DisplayConfig, ShippedFishTankIsATiltedMonitorWithZUp) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "fishtank.json");
  EXPECT_EQ(c.up, UpAxis::PosZ);
  EXPECT_EQ(c.sourceUnits, "mm");
  ASSERT_EQ(c.walls.size(), 1u);
  const Screen& s = c.walls[0].screen;
  EXPECT_NEAR(s.width, 0.5976, 1e-15);
  EXPECT_NEAR(s.height, 0.33615, 1e-15);
  EXPECT_EQ(c.walls[0].pixelWidth, 2560);
  EXPECT_NEAR(c.walls[0].pixelPitchX(), c.walls[0].pixelPitchY(), 1e-15);
  const double t = 10.0 * std::numbers::pi / 180.0;
  expectVecNear(s.normal, Vec3d(0, -std::cos(t), std::sin(t)), 1e-15, "tilted back 10 degrees");
  expectVecNear(s.centre(), Vec3d(0, 0, 0.25), 1e-15, "centre");
  EXPECT_TRUE(c.viewer.eyes.stereo);
  // The default head looks at the monitor: its forward (-z in head coordinates) is room +y.
  expectVecNear(c.viewer.defaultHead.transformVector(Vec3d(0, 0, -1)), Vec3d(0, 1, 0), 1e-15, "forward");
  expectVecNear(c.viewer.defaultHead.transformVector(Vec3d(0, 1, 0)), Vec3d(0, 0, 1), 1e-15, "head up");
}

TEST(DisplayConfig, ShippedHmdScreensAreHeadAttachedAndMoveWithTheHead) {
  const DisplayConfig c = loadDisplayConfig(SHIPPED + "hmd.json");
  ASSERT_EQ(c.walls.size(), 2u);
  const double eyeX[2] = {-0.0315, 0.0315};
  for (int i = 0; i < 2; ++i) {
    const WallConfig& w = c.walls[i];
    EXPECT_TRUE(w.headAttached);
    expectVecNear(w.screen.centre(), Vec3d(eyeX[i], 0, -0.04), 1e-15, w.name);
    EXPECT_NEAR(w.screen.width, 0.06, 1e-15);
    EXPECT_NEAR(w.screen.height, 0.07, 1e-15);
    // A head turned 90 degrees left (about +y) and moved: the screen moves with it.
    const double h = std::sqrt(0.5);
    const Pose head{Vec3d(1, 1.6, -2), Quatd(h, 0, h, 0)};
    const Screen s = c.screenInRoom(w, head);
    // Hand-rotated: head (x, y, z) -> room (z, y, -x) + position.
    expectVecNear(s.centre(), Vec3d(1 - 0.04, 1.6, -2 - eyeX[i]), 1e-12, w.name + " centre in room");
    expectVecNear(s.normal, Vec3d(1, 0, 0), 1e-12, w.name + " normal in room");
    const ViewSpec v = computeViewSpec(s, head.transformPoint(c.viewer.eyes.eyeInHead(i ? Eye::Right : Eye::Left)),
                                       i ? Eye::Right : Eye::Left, c.viewer.nearCap);
    EXPECT_TRUE(v.visible);
    EXPECT_NEAR(v.distance, 0.04, 1e-12);
  }
  // Room walls do not move with the head.
  const DisplayConfig cave = loadDisplayConfig(SHIPPED + "cave4.json");
  const Pose head{Vec3d(1, 1, 1), Quatd(0, 1, 0, 0)};
  EXPECT_EQ(cave.screenInRoom(cave.walls[0], head).lowerLeft, cave.walls[0].screen.lowerLeft);
}

}  // namespace
}  // namespace cavern

namespace cavern {
namespace {

// A lens pre-warps what an eye sees through a head-mounted optic: on a room-fixed wall it is a
// mistake, reported at its line and field.
TEST(DisplayConfig, ALensOnARoomWallIsRejected) {
  std::string text = MINIMAL;
  text.replace(text.find("\"resolution\""), 0, "\"lens\": {}, ");
  try {
    parseDisplayConfig(text, "lens.json");
    FAIL() << "a lens on a room wall was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.path(), "/walls/0/lens");
    EXPECT_NE(e.problem().find("head-attached"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cavern
