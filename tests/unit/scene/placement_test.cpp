// Placement of loaded models: fitted into the box (size and centre), glTF +Y turned to the
// room's up, and as-authored coordinates left alone.
#include <gtest/gtest.h>

#include <algorithm>

#include "cavern/base/Error.h"
#include "cavern/scene/GltfLoader.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

const std::filesystem::path ENGINE = test::assimpGltf("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");

double largest(const Vec3d& v) { return std::max({v.x, v.y, v.z}); }

TEST(Placement, DefaultFitsTheModelInAOneMetreBoxAtTheOrigin) {
  for (const auto& file : {ENGINE, test::sceneData("hierarchy.gltf")}) {
    SCOPED_TRACE(file.string());
    const Scene s = loadGltf(file, Placement{});
    const Aabb box = test::roomVertexBounds(s);
    EXPECT_NEAR(largest(box.extent()), 1.0, 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(box.centre()[k], 0.0, 1e-9);
    // Scene::roomBounds (mesh boxes transformed) encloses every vertex.
    const Aabb loose = s.roomBounds();
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(loose.lower[k], box.lower[k] + 1e-9);
      EXPECT_GE(loose.upper[k], box.upper[k] - 1e-9);
    }
  }
}

TEST(Placement, BoxSizeAndCentreAreHonoured) {
  Placement p;
  p.boxSize = 2.5;
  p.boxCentre = Vec3d(1.0, -0.5, 2.0);
  const Scene s = loadGltf(ENGINE, p);
  const Aabb box = test::roomVertexBounds(s);
  EXPECT_NEAR(largest(box.extent()), 2.5, 1e-9);
  EXPECT_NEAR(box.centre().x, 1.0, 1e-9);
  EXPECT_NEAR(box.centre().y, -0.5, 1e-9);
  EXPECT_NEAR(box.centre().z, 2.0, 1e-9);
  // Uniform scale: the proportions of the as-authored box are kept.
  Placement authored;
  authored.asAuthored = true;
  const Aabb original = test::roomVertexBounds(loadGltf(ENGINE, authored));
  const double k = 2.5 / largest(original.extent());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(box.extent()[a], original.extent()[a] * k, 1e-9);
}

// Turning glTF +Y to room +Z is the rotation of 90 degrees about x: (x, y, z) -> (x, -z, y).
// Fitting commutes with it (the box turns with the model), so every vertex of the z-up load is
// the y-up load's vertex turned.
TEST(Placement, UpMappingToPlusZRotatesPlusYToPlusZ) {
  Placement yUp;
  Placement zUp;
  zUp.roomUp = UpAxis::PosZ;
  const Scene a = loadGltf(test::sceneData("hierarchy.gltf"), yUp);
  const Scene b = loadGltf(test::sceneData("hierarchy.gltf"), zUp);
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (size_t i = 0; i < a.instances.size(); ++i) {
    const Mesh& m = a.meshes.at(static_cast<size_t>(a.instances[i].mesh));
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      const Vec3d p = test::roomVertex(a, a.instances[i], v);
      const Vec3d q = test::roomVertex(b, b.instances[i], v);
      EXPECT_NEAR(q.x, p.x, 1e-12);
      EXPECT_NEAR(q.y, -p.z, 1e-12);
      EXPECT_NEAR(q.z, p.y, 1e-12);
    }
    EXPECT_EQ(a.instances[i].mirrored, b.instances[i].mirrored);
  }
  // The default point light, above the room's centre, moves to +z too.
  EXPECT_NEAR(b.lights.pointPosition.z, a.lights.pointPosition.y, 1e-12);
  // The model's height along glTF +Y becomes its height along the room's up.
  EXPECT_NEAR(test::roomVertexBounds(b).extent().z, test::roomVertexBounds(a).extent().y, 1e-12);
  EXPECT_NE(test::roomVertexBounds(a).extent().y, test::roomVertexBounds(a).extent().z);
}

TEST(Placement, AsAuthoredKeepsTheFileCoordinatesEvenInAZUpRoom) {
  Placement p;
  p.asAuthored = true;
  p.roomUp = UpAxis::PosZ;
  p.boxSize = 0.1;  // ignored
  const Scene s = loadGltf(test::sceneData("hierarchy.gltf"), p);
  // secondRoot, flat-square vertex 2 lands at (9, 0, -1) in the file's frame (see the hierarchy test).
  const Vec3d v = test::roomVertex(s, s.instances.at(6), 2);
  EXPECT_NEAR(v.x, 9, 1e-12);
  EXPECT_NEAR(v.y, 0, 1e-12);
  EXPECT_NEAR(v.z, -1, 1e-12);
}

TEST(Placement, NonsensePlacementsAreRefused) {
  Placement p;
  p.boxSize = 0;
  EXPECT_THROW(loadGltf(test::sceneData("hierarchy.gltf"), p), Error);
  p.boxSize = 1;
  p.boxCentre = Vec3d(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(loadGltf(test::sceneData("hierarchy.gltf"), p), Error);
}

}  // namespace
}  // namespace cavern
