// Tests that SceneDraws follows scene edits (moved, added and removed instances, edited materials, new meshes) without being rebuilt.
#include <gtest/gtest.h>

#include "SphereMesh.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/frame/SceneDraws.h"

namespace cavern {
namespace {

// The front wall of cave4 seen from its default head.
ViewSpec frontView() {
  const DisplayConfig d = loadDisplayConfig(CAVERN_SOURCE_DIR "/display_configs/cave4.json");
  const Viewer viewer{d.viewer.defaultHead, d.viewer.eyes};
  return computeViewSpec(d.walls[0].screen, viewer.eyeInRoom(Eye::Mono), Eye::Mono, d.viewer.nearCap);
}

Mat4d at(const Vec3d& p) {
  Mat4d m(1.0);
  m[3] = Vec4d(p, 1.0);
  return m;
}

// The primitive ids a view's draws start at (one per drawn instance or cluster run).
std::vector<uint32_t> drawnFirstIds(const SceneDraws& draws, const ViewSpec& v) {
  std::vector<raster::DrawItem> out;
  draws.build(v, out);
  std::vector<uint32_t> ids;
  for (const auto& d : out) ids.push_back(d.firstPrimitiveId);
  return ids;
}

TEST(SceneEdits, DrawsFollowMovedAddedAndRemovedInstancesAndMaterials) {
  Scene scene;
  scene.meshes.push_back(frametest::uvSphere(16, 8, 0.2f));
  scene.materials.push_back(SceneMaterial{});
  scene.meshes[0].material = 0;
  Instance in;
  in.mesh = 0;
  in.roomFromModel = at(Vec3d(0, 0, -1));  // in front of the viewer
  scene.instances.push_back(in);
  SceneDraws draws(scene);
  const ViewSpec v = frontView();
  ASSERT_FALSE(drawnFirstIds(draws, v).empty());

  // Moved behind the viewer: culled once the draws are told.
  scene.instances[0].roomFromModel = at(Vec3d(0, 0, 20));
  draws.sceneChanged({});
  EXPECT_TRUE(drawnFirstIds(draws, v).empty());

  // A second instance added in view, with its own primitive ids.
  Instance second = in;
  second.firstPrimitiveId = scene.meshes[0].triangleCount();
  scene.instances.push_back(second);
  draws.sceneChanged({});
  const auto ids = drawnFirstIds(draws, v);
  ASSERT_FALSE(ids.empty());
  for (uint32_t id : ids) EXPECT_GE(id, second.firstPrimitiveId);

  // A material edit reaches the draws.
  scene.materials[0].baseColour = Vec4f(0.25f, 0.5f, 0.75f, 1.0f);
  SceneChange materials;
  materials.materials = true;
  draws.sceneChanged(materials);
  std::vector<raster::DrawItem> out;
  draws.build(v, out);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].material.baseColour, Vec4f(0.25f, 0.5f, 0.75f, 1.0f));

  // A new mesh appended and instanced; removing every instance leaves nothing.
  scene.meshes.push_back(frametest::uvSphere(8, 4, 0.1f));
  Instance third;
  third.mesh = 1;
  third.roomFromModel = at(Vec3d(0.3, 0, -1));
  third.firstPrimitiveId = 1000;
  scene.instances.push_back(third);
  SceneChange meshes;
  meshes.meshes = true;
  draws.sceneChanged(meshes);
  bool sawThird = false;
  for (uint32_t id : drawnFirstIds(draws, v)) sawThird |= id >= 1000;
  EXPECT_TRUE(sawThird);
  scene.instances.clear();
  draws.sceneChanged({});
  EXPECT_TRUE(drawnFirstIds(draws, v).empty());
}

}  // namespace
}  // namespace cavern
