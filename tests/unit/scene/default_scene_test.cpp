// The embedded default scene: objects in front of, on and behind cave4's front wall, beyond the
// side walls, across the seams; consistent meshes; the z-up layout is the y-up one turned.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/scene/DefaultScene.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

// cave4 (y up): front wall z = -1.5, side walls x = -+1.5, floor y = -1; head near (0, 0.65, 0.3).
constexpr double FRONT_Z = -1.5, LEFT_X = -1.5, RIGHT_X = 1.5, FLOOR_Y = -1.0;
const Vec3d HEAD(0.0, 0.65, 0.3);

TEST(DefaultScene, HasObjectsInFrontOfOnAndBehindTheFrontWall) {
  const Scene s = makeDefaultScene();
  bool front = false, behind = false, onPlane = false;
  for (const Instance& inst : s.instances) {
    const Mesh& m = s.meshes.at(static_cast<size_t>(inst.mesh));
    bool allOn = true;
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      const double z = test::roomVertex(s, inst, v).z;
      if (z > FRONT_Z + 1e-3) front = true;
      if (z < FRONT_Z - 1e-3) behind = true;
      if (std::abs(z - FRONT_Z) >= 1e-6) allOn = false;
    }
    if (allOn) onPlane = true;
  }
  EXPECT_TRUE(front);
  EXPECT_TRUE(behind);
  EXPECT_TRUE(onPlane);
  // The panel lying in the wall plane faces into the CAVE (+z) and is textured.
  const Instance& panel = test::instanceNamed(s, "frontWallPanel");
  const Mesh& pm = s.meshes.at(static_cast<size_t>(panel.mesh));
  for (uint32_t v = 0; v < pm.vertexCount(); ++v) EXPECT_LT(std::abs(test::roomVertex(s, panel, v).z - FRONT_Z), 1e-6);
  EXPECT_GE(s.materials.at(static_cast<size_t>(pm.material)).baseColourTexture, 0);
  EXPECT_EQ(pm.normals[2], 1.0f);
}

TEST(DefaultScene, HasFloatingObjectsNearTheViewerAndObjectsBeyondTheSideWalls) {
  const Scene s = makeDefaultScene();
  int near = 0;
  for (const char* name : {"floatingSphere", "floatingCube"}) {
    const Aabb b = test::instanceRoomBounds(s, test::instanceNamed(s, name));
    const double d = glm::length(b.centre() - HEAD);
    EXPECT_GE(d, 0.5) << name;
    EXPECT_LE(d, 1.0) << name;
    // Inside the CAVE, clear of every wall and the floor.
    EXPECT_GT(b.lower.x, LEFT_X);
    EXPECT_LT(b.upper.x, RIGHT_X);
    EXPECT_GT(b.lower.z, FRONT_Z);
    EXPECT_GT(b.lower.y, FLOOR_Y);
    ++near;
  }
  EXPECT_EQ(near, 2);
  bool beyondLeft = false, beyondRight = false;
  for (const Instance& inst : s.instances) {
    const Aabb b = test::instanceRoomBounds(s, inst);
    if (b.upper.x < LEFT_X) beyondLeft = true;
    if (b.lower.x > RIGHT_X) beyondRight = true;
  }
  EXPECT_TRUE(beyondLeft);
  EXPECT_TRUE(beyondRight);
}

TEST(DefaultScene, SomethingCrossesTheSeams) {
  const Scene s = makeDefaultScene();
  bool frontLeft = false, frontRight = false, floorFront = false;
  for (const Instance& inst : s.instances) {
    const Aabb b = test::instanceRoomBounds(s, inst);
    const bool spansFront = b.lower.z < FRONT_Z && b.upper.z > FRONT_Z;
    if (spansFront && b.lower.x < LEFT_X && b.upper.x > LEFT_X) frontLeft = true;
    if (spansFront && b.lower.x < RIGHT_X && b.upper.x > RIGHT_X) frontRight = true;
    if (spansFront && b.lower.y < FLOOR_Y && b.upper.y > FLOOR_Y) floorFront = true;
  }
  EXPECT_TRUE(frontLeft);
  EXPECT_TRUE(frontRight);
  EXPECT_TRUE(floorFront);
  // The ring's centre circle passes through both front corners at its height.
  const Instance& ring = test::instanceNamed(s, "cornerRing");
  const Vec3d centre = transformPoint(ring.roomFromModel, Vec3d(0.0));
  EXPECT_NEAR(std::hypot(LEFT_X - centre.x, FRONT_Z - centre.z), 1.5, 1e-12);
  EXPECT_NEAR(std::hypot(RIGHT_X - centre.x, FRONT_Z - centre.z), 1.5, 1e-12);
}

TEST(DefaultScene, MeshesAreConsistentAndModest) {
  const Scene s = makeDefaultScene();
  EXPECT_GT(s.primitiveCount(), 1000u);
  EXPECT_LT(s.primitiveCount(), 20000u);
  uint64_t next = 0;
  for (const Instance& inst : s.instances) {
    EXPECT_EQ(inst.firstPrimitiveId, next);
    next += s.meshes.at(static_cast<size_t>(inst.mesh)).triangleCount();
    EXPECT_FALSE(inst.mirrored);
  }
  bool textured = false;
  for (const Mesh& m : s.meshes) {
    SCOPED_TRACE(m.name);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.uvs.size() * 3, m.positions.size() * 2);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    ASSERT_GE(m.material, 0);
    if (s.materials.at(static_cast<size_t>(m.material)).baseColourTexture >= 0) textured = true;
    // Counter-clockwise front faces: each triangle's winding normal agrees with its vertex normals
    // (true of these convex or flat shapes), and normals are unit.
    for (uint32_t t = 0; t < m.triangleCount(); ++t) {
      Vec3d p[3], n(0.0);
      for (int c = 0; c < 3; ++c) {
        const uint32_t v = m.indices[t * 3 + c];
        p[c] = Vec3d(m.positions[v * 3], m.positions[v * 3 + 1], m.positions[v * 3 + 2]);
        const Vec3d vn(m.normals[v * 3], m.normals[v * 3 + 1], m.normals[v * 3 + 2]);
        ASSERT_NEAR(glm::length(vn), 1.0, 1e-6);
        n += vn;
      }
      const Vec3d w = glm::cross(p[1] - p[0], p[2] - p[0]);
      ASSERT_GT(glm::length(w), 0.0) << "degenerate triangle " << t;
      ASSERT_GT(glm::dot(w, n), 0.0) << "triangle " << t << " winds against its normals";
    }
    // Bounds hold every vertex.
    for (uint32_t v = 0; v < m.vertexCount(); ++v)
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(m.positions[v * 3 + k], m.bounds.lower[k]);
        ASSERT_LE(m.positions[v * 3 + k], m.bounds.upper[k]);
      }
  }
  EXPECT_TRUE(textured);
  ASSERT_FALSE(s.textures.empty());
  const Texture& t = s.textures[0];
  ASSERT_EQ(t.texels.size(), size_t(t.width) * size_t(t.height) * 4);
  float lo = 1, hi = 0;
  for (float x : t.texels) {
    ASSERT_GE(x, 0.0f);
    ASSERT_LE(x, 1.0f);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_LT(lo, 0.1f);
  EXPECT_GT(hi, 0.8f);
}

// +Y to +Z is 90 degrees about x: (x, y, z) -> (x, -z, y), for geometry and lights alike.
TEST(DefaultScene, ZUpLayoutIsTheYUpLayoutTurned) {
  const Scene y = makeDefaultScene(UpAxis::PosY);
  const Scene z = makeDefaultScene(UpAxis::PosZ);
  ASSERT_EQ(y.instances.size(), z.instances.size());
  for (size_t i = 0; i < y.instances.size(); ++i) {
    const Mesh& m = y.meshes.at(static_cast<size_t>(y.instances[i].mesh));
    for (uint32_t v = 0; v < m.vertexCount(); v += 7) {
      const Vec3d p = test::roomVertex(y, y.instances[i], v), q = test::roomVertex(z, z.instances[i], v);
      ASSERT_NEAR(q.x, p.x, 1e-12);
      ASSERT_NEAR(q.y, -p.z, 1e-12);
      ASSERT_NEAR(q.z, p.y, 1e-12);
    }
  }
  const Vec3d d = y.lights.directionalTowardsLight, dz = z.lights.directionalTowardsLight;
  EXPECT_NEAR(dz.x, d.x, 1e-12);
  EXPECT_NEAR(dz.y, -d.z, 1e-12);
  EXPECT_NEAR(dz.z, d.y, 1e-12);
  EXPECT_NEAR(z.lights.pointPosition.z, y.lights.pointPosition.y, 1e-12);
  // The floor of a z-up room is z = -1.
  const Aabb grid = test::instanceRoomBounds(z, test::instanceNamed(z, "floorGrid"));
  EXPECT_NEAR(grid.lower.z, FLOOR_Y, 1e-12);
  EXPECT_NEAR(grid.upper.z, FLOOR_Y, 1e-12);
}

}  // namespace
}  // namespace cavern
