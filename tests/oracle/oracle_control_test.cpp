// Controls: the oracle comparison must fail when either side is slightly wrong (eye 1 mm off,
// mirroring or back-face culling ignored, near plane ignored, the image 1/64 px off).
#include <gtest/gtest.h>

#include <cmath>

#include "OracleCases.h"

namespace cavern::oracle {
namespace {

// Renders `view` of `scene` with the rasterizer (its image shifted by imageShiftPx), casts it
// with the oracle (options, eye moved by eyeOffset, near distance scaled by nearScale) and
// compares.
Comparison runControl(const std::string& what, OracleScene sceneKind, const char* viewName, RayCasterOptions options,
                      const Vec3d& eyeOffset = Vec3d(0.0), double nearScale = 1.0,
                      const Vec2d& imageShiftPx = Vec2d(0.0)) {
  const DisplayConfig cave = loadCave4();
  const OracleView view = findView(cave, viewName);
  const Scene scene = makeOracleScene(sceneKind);
  const RasterResult raster = rasterizeView(scene, cave, view, imageShiftPx);
  EXPECT_TRUE(raster.view.visible);
  const RayCaster caster(scene, options);
  const Vec3d eye = view.eyeInRoom + eyeOffset;
  const double nearDistance = raster.view.nearPlane * nearScale;
  const OracleImage oracle = caster.castWall(raster.wall, eye, nearDistance);
  const Comparison cmp = compareIds(oracle, raster, caster, eye, nearDistance, 3);
  reportComparison("control " + what + ": " + sceneName(sceneKind) + " / " + viewName, cmp);
  return cmp;
}

// The unambiguous set stays large, and ids differ on part of it.
void expectStrictRuleBroken(const Comparison& c, size_t atLeast) {
  EXPECT_GT(c.strict, c.pixels / 2);
  EXPECT_GE(c.strict - c.strictAgree, atLeast) << "the comparison did not notice the error";
}

TEST(OracleControls, EyeOneMillimetreOffBreaksTheStrictRule) {
  const Vec3d offset = Vec3d(1.0, 1.0, 1.0) * (0.001 / std::sqrt(3.0));
  expectStrictRuleBroken(runControl("oracle eye 1 mm off", OracleScene::Default, "centred_front", {}, offset), 10);
  expectStrictRuleBroken(runControl("oracle eye 1 mm off", OracleScene::EngineFront, "stereo_left_front", {}, offset),
                         10);
}

TEST(OracleControls, IgnoringMirroredInstancesBreaksTheStrictRule) {
  RayCasterOptions o;
  o.honourMirrored = false;
  expectStrictRuleBroken(runControl("mirroring ignored", OracleScene::EngineMirroredFront, "centred_front", o), 1000);
  expectStrictRuleBroken(runControl("mirroring ignored", OracleScene::Interpenetrating, "centred_front", o), 1000);
}

TEST(OracleControls, DrawingBackFacesBreaksTheStrictRule) {
  RayCasterOptions o;
  o.cullBackFaces = false;
  expectStrictRuleBroken(runControl("back faces drawn", OracleScene::Interpenetrating, "corner_floor", o), 100);
  // The engine's parts are closed almost everywhere: its back faces show only through a few gaps.
  expectStrictRuleBroken(runControl("back faces drawn", OracleScene::Engine, "floor_left_eye", o), 1);
}

TEST(OracleControls, IgnoringTheNearPlaneBreaksTheStrictRule) {
  expectStrictRuleBroken(
      runControl("near plane ignored", OracleScene::EngineNear, "near_front_5cm", {}, Vec3d(0.0), 0.0), 100);
  expectStrictRuleBroken(
      runControl("near plane ignored", OracleScene::Interpenetrating, "near_front_5cm", {}, Vec3d(0.0), 0.0), 100);
}

TEST(OracleControls, RasterizerImageOneSixtyFourthPixelOffBreaksTheStrictRule) {
  // As a rasterizer sampling at (x + 0.5 + 1/64, y + 0.5 + 1/64) instead of the centre would
  // (four times the edge radius; 1/128 px is still caught, with fewer pixels).
  expectStrictRuleBroken(runControl("rasterizer image 1/64 px off", OracleScene::Default, "centred_front", {},
                                    Vec3d(0.0), 1.0, Vec2d(1.0 / 64, 1.0 / 64)),
                         50);
  expectStrictRuleBroken(runControl("rasterizer image 1/64 px off", OracleScene::Engine, "corner_floor", {}, Vec3d(0.0),
                                    1.0, Vec2d(1.0 / 64, 1.0 / 64)),
                         50);
}

}  // namespace
}  // namespace cavern::oracle
