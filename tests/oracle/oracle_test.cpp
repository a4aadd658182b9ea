// The rasterizer's primitive ids against the ray-caster oracle on cave4 views of several scenes:
// 100 % agreement where the answer is unambiguous, >= 99.9 % everywhere.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "OracleCases.h"

namespace cavern::oracle {
namespace {

struct Case {
  OracleScene scene;
  const char* view;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return sceneName(info.param.scene) + "__" + info.param.view;
}

class OracleIds : public ::testing::TestWithParam<Case> {};

TEST_P(OracleIds, AgreeWithRayCaster) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case& c = GetParam();
  const DisplayConfig cave = loadCave4();
  const OracleView view = findView(cave, c.view);
  const Scene scene = makeOracleScene(c.scene);
  const RasterResult raster = rasterizeView(scene, cave, view);
  ASSERT_TRUE(raster.view.visible);
  const RayCaster caster(scene);
  const OracleImage oracle = caster.castWall(raster.wall, view.eyeInRoom, raster.view.nearPlane);
  const Comparison cmp = compareIds(oracle, raster, caster, view.eyeInRoom, raster.view.nearPlane);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reportComparison(sceneName(c.scene) + " / " + c.view + " (" + std::to_string(oracle.width) + "x" +
                       std::to_string(oracle.height) + ", " + std::to_string(caster.triangles().size()) +
                       " triangles, " + std::to_string(seconds).substr(0, 5) + " s)",
                   cmp);
  // The case is not vacuous: the scene covers part of the view and most pixels are decided.
  EXPECT_GT(cmp.oracleCovered, cmp.pixels / 50) << "the scene hardly shows in this view";
  EXPECT_GT(cmp.strict, cmp.pixels / 2);
  EXPECT_EQ(cmp.strictAgree, cmp.strict) << "ids differ on unambiguous pixels";
  EXPECT_GE(cmp.agreement(), OVERALL_AGREEMENT);
}

// Each scene in the views where it shows: the models at their default place (the room's
// centre) are below the front wall's view from the default head, so they are also placed before
// the front wall, mirrored, and right before the eye 5 cm from the front wall.
std::vector<Case> allCases() {
  const std::vector<const char*> all = {"centred_front",  "near_front_5cm",    "corner_right",      "corner_floor",
                                        "floor_left_eye", "stereo_left_front", "stereo_right_front"};
  std::vector<Case> cases;
  for (const char* v : all) cases.push_back({OracleScene::Default, v});
  for (const char* v : all) cases.push_back({OracleScene::Interpenetrating, v});
  for (const char* v : {"corner_right", "corner_floor", "floor_left_eye"}) cases.push_back({OracleScene::Engine, v});
  for (const char* v : {"centred_front", "stereo_left_front", "stereo_right_front"})
    cases.push_back({OracleScene::EngineFront, v});
  for (const char* v : {"centred_front", "stereo_right_front", "corner_right"})
    cases.push_back({OracleScene::EngineMirroredFront, v});
  cases.push_back({OracleScene::EngineNear, "near_front_5cm"});
  for (const char* v : all)
    if (std::string(v) != "near_front_5cm") cases.push_back({OracleScene::BoxTextured, v});
  cases.push_back({OracleScene::BoxTexturedNear, "near_front_5cm"});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Cave4, OracleIds, ::testing::ValuesIn(allCases()), caseName);

}  // namespace
}  // namespace cavern::oracle
