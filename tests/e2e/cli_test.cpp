// End-to-end tests of the cavern CLI: frustum output on every shipped config, help, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "E2eSupport.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"

namespace cavern::e2e {
namespace {

std::vector<std::string> shippedConfigs() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("display_configs")))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CliFrustum, JsonOnEveryShippedConfigMatchesTheLibraryBitForBit) {
  const auto configs = shippedConfigs();
  ASSERT_GE(configs.size(), 6u);
  for (const std::string& file : configs) {
    SCOPED_TRACE(file);
    const CommandResult r = runCavern("frustum --display " + file + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j.at("depth"), "reversed-z, infinite far, [0,1]");
    const DisplayConfig cfg = loadDisplayConfig(file);
    ASSERT_EQ(j.at("walls").size(), cfg.walls.size());
    const Viewer viewer{cfg.viewer.defaultHead, cfg.viewer.eyes};
    for (size_t w = 0; w < cfg.walls.size(); ++w) {
      const auto& jw = j["walls"][w];
      EXPECT_EQ(jw.at("name"), cfg.walls[w].name);  // file order
      const auto eyes = viewer.eyes.eyes();
      ASSERT_EQ(jw.at("eyes").size(), eyes.size());
      for (size_t e = 0; e < eyes.size(); ++e) {
        const auto& je = jw["eyes"][e];
        EXPECT_EQ(je.at("eye"), std::string(eyeName(eyes[e])));
        const Vec3d eye = viewer.eyeInRoom(eyes[e]);
        const ViewSpec v = computeViewSpec(cfg.screenInRoom(cfg.walls[w], viewer.roomFromHead), eye, eyes[e],
                                           cfg.viewer.nearCap);
        ASSERT_EQ(je.at("position").size(), 3u);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(je["position"][k].get<double>(), eye[k]);  // 17 digits round-trip
        ASSERT_EQ(je.at("eyeFromRoom").size(), 16u);
        ASSERT_EQ(je.at("clipFromEye").size(), 16u);
        for (int c = 0; c < 4; ++c)
          for (int rr = 0; rr < 4; ++rr) {
            EXPECT_EQ(je["eyeFromRoom"][c * 4 + rr].get<double>(), v.eyeFromRoom[c][rr]);  // column-major
            EXPECT_EQ(je["clipFromEye"][c * 4 + rr].get<double>(), v.clipFromEye[c][rr]);
          }
        EXPECT_EQ(je.at("l").get<double>(), v.left);
        EXPECT_EQ(je.at("r").get<double>(), v.right);
        EXPECT_EQ(je.at("b").get<double>(), v.bottom);
        EXPECT_EQ(je.at("t").get<double>(), v.top);
        EXPECT_EQ(je.at("near").get<double>(), v.nearPlane);
        EXPECT_EQ(je.at("visible").get<bool>(), v.visible);
        EXPECT_TRUE(v.visible) << "every wall of a shipped config is visible from its default head";
      }
    }
    // The readable table works too.
    const CommandResult t = runCavern("frustum --display " + file);
    EXPECT_EQ(t.exitCode, 0) << t.output;
    EXPECT_NE(t.output.find(cfg.walls.front().name), std::string::npos);
  }
}

TEST(CliFrustum, Cave4FromTheOriginMatchesHandDerivedExtents) {
  // Head at the origin looking along -z, IPD 0.063: the left eye is at x = -0.0315. The front wall
  // (z = -1.5, x -1.5..1.5, y -1..1.25) is d = 1.5 away, so n = min(0.05, 0.75) = 0.05 and the
  // extents are the edge offsets scaled by n/d = 1/30.
  const CommandResult r =
      runCavern("frustum --display " + sourcePath("display_configs/cave4.json") + " --head \"0 0 0 1 0 0 0\" --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& front = j["walls"][0];
  ASSERT_EQ(front["name"], "front");
  const auto& left = front["eyes"][0];
  ASSERT_EQ(left["eye"], "left");
  EXPECT_NEAR(left["position"][0].get<double>(), -0.0315, 1e-15);
  EXPECT_NEAR(left["near"].get<double>(), 0.05, 1e-15);
  EXPECT_NEAR(left["l"].get<double>(), (-1.5 + 0.0315) / 30, 1e-15);
  EXPECT_NEAR(left["r"].get<double>(), (1.5 + 0.0315) / 30, 1e-15);
  EXPECT_NEAR(left["b"].get<double>(), -1.0 / 30, 1e-15);
  EXPECT_NEAR(left["t"].get<double>(), 1.25 / 30, 1e-15);
  // Column-major: clipFromEye[3*4+2] is the depth row's constant n, clipFromEye[2*4+3] = -1.
  EXPECT_NEAR(left["clipFromEye"][14].get<double>(), 0.05, 1e-15);
  EXPECT_EQ(left["clipFromEye"][11].get<double>(), -1.0);
  // Floor (y = -1) seen from y = 0: d = 1.
  const auto& floor = j["walls"][3];
  ASSERT_EQ(floor["name"], "floor");
  EXPECT_NEAR(floor["eyes"][1]["near"].get<double>(), 0.05, 1e-15);
}

TEST(CliFrustum, WallBehindTheHeadIsReportedNotVisible) {
  // Standing 0.2 m behind the front wall's plane: the front wall is not visible, the others are.
  const CommandResult r =
      runCavern("frustum --display " + sourcePath("display_configs/cave4.json") + " --head \"0 0 -1.7 1 0 0 0\" --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_FALSE(j["walls"][0]["eyes"][0]["visible"].get<bool>());
  EXPECT_TRUE(j["walls"][3]["eyes"][0]["visible"].get<bool>());
}

TEST(CliErrors, BadInputExitsNonZeroWithAdvice) {
  const CommandResult missing = runCavern("frustum --display /nonexistent/site.json");
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.output.find("/nonexistent/site.json"), std::string::npos) << missing.output;

  const CommandResult head = runCavern("frustum --head \"0 0 0 1 0 0\"");
  EXPECT_NE(head.exitCode, 0);
  EXPECT_NE(head.output.find("7 numbers"), std::string::npos) << head.output;

  const CommandResult zero = runCavern("frustum --head \"0 0 0 0 0 0 0\"");
  EXPECT_NE(zero.exitCode, 0);
  EXPECT_NE(zero.output.find("quaternion"), std::string::npos) << zero.output;

  const CommandResult nan = runCavern("frustum --head \"nan 0 0 1 0 0 0\"");
  EXPECT_NE(nan.exitCode, 0);

  const CommandResult unknown = runCavern("frustum --bogus");
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.output.find("--bogus"), std::string::npos) << unknown.output;

  const CommandResult cmd = runCavern("nosuchcommand");
  EXPECT_NE(cmd.exitCode, 0);
}

TEST(CliHelp, EveryCommandHasHelp) {
  for (const char* c : {"frustum", "replay", "render"}) {
    const CommandResult r = runCavern(std::string(c) + " --help");
    EXPECT_EQ(r.exitCode, 0) << c;
    EXPECT_NE(r.output.find("usage: cavern " + std::string(c)), std::string::npos) << r.output;
  }
  EXPECT_EQ(runCavern("--help").exitCode, 0);
}

}  // namespace
}  // namespace cavern::e2e
