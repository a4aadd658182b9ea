// Node hierarchies of a hand-made glTF (tests/data/scene/hierarchy.gltf): TRS and matrix nodes,
// a mirroring node, depth-first instance order and id numbering, vertex positions against
// transforms worked out by hand; flat normals for a cube without NORMAL.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/scene/GltfLoader.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

Placement asAuthored() {
  Placement p;
  p.asAuthored = true;
  return p;
}

void expectNear(const Vec3d& got, const Vec3d& want) {
  EXPECT_NEAR(got.x, want.x, 1e-9);
  EXPECT_NEAR(got.y, want.y, 1e-9);
  EXPECT_NEAR(got.z, want.z, 1e-9);
}

// The file (see tests/data/scene/make_test_gltf.py):
//   scene roots [0, 4]
//   0 root:        T(1,2,3) R_z(90) S(2), mesh 0 (triangle; square), children [1, 3]
//   1 matrixChild: matrix = T(0.5,0,0) R_x(90), mesh 1 (flat square), children [2]
//   2 mirrorChild: S(-1,1,1), mesh 0
//   3 leaf:        T(0,0,5), mesh 1
//   4 secondRoot:  T(10,0,0) R_y(180), mesh 1
// R_z(90): (x,y,z) -> (-y,x,z); R_x(90): (x,y,z) -> (x,-z,y); R_y(180): (x,y,z) -> (-x,y,-z).
TEST(GltfHierarchy, InstancesFollowTheNodesDepthFirst) {
  const Scene s = loadGltf(test::sceneData("hierarchy.gltf"), asAuthored());
  ASSERT_EQ(s.instances.size(), 7u);
  const char* order[] = {"root", "root", "matrixChild", "mirrorChild", "mirrorChild", "leaf", "secondRoot"};
  const uint32_t first[] = {0, 1, 3, 5, 6, 8, 10};
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(s.instances[i].node, order[i]) << i;
    EXPECT_EQ(s.instances[i].firstPrimitiveId, first[i]) << i;
  }
  EXPECT_EQ(s.primitiveCount(), 12u);
  // Three distinct primitives, shared by the nodes that instance them.
  EXPECT_EQ(s.meshes.size(), 3u);
  EXPECT_EQ(s.instances[0].mesh, s.instances[3].mesh);
  EXPECT_EQ(s.instances[1].mesh, s.instances[4].mesh);
  EXPECT_EQ(s.instances[2].mesh, s.instances[5].mesh);
  EXPECT_EQ(s.instances[2].mesh, s.instances[6].mesh);
}

TEST(GltfHierarchy, VertexPositionsMatchHandComputedTransforms) {
  const Scene s = loadGltf(test::sceneData("hierarchy.gltf"), asAuthored());
  ASSERT_EQ(s.instances.size(), 7u);
  // root, triangle vertex 1 (1,0,0): S (2,0,0), R_z (0,2,0), T (1,4,3).
  expectNear(test::roomVertex(s, s.instances[0], 1), Vec3d(1, 4, 3));
  // root, triangle vertex 2 (0,1,0): S (0,2,0), R_z (-2,0,0), T (-1,2,3).
  expectNear(test::roomVertex(s, s.instances[0], 2), Vec3d(-1, 2, 3));
  // root, square vertex 2 (1,1,0.5): S (2,2,1), R_z (-2,2,1), T (-1,4,4).
  expectNear(test::roomVertex(s, s.instances[1], 2), Vec3d(-1, 4, 4));
  // matrixChild, flat-square vertex 2 (1,0,1): R_x (1,-1,0), +0.5 x (1.5,-1,0), then root:
  // S (3,-2,0), R_z (2,3,0), T (3,5,3).
  expectNear(test::roomVertex(s, s.instances[2], 2), Vec3d(3, 5, 3));
  // mirrorChild, triangle vertex 1 (1,0,0): S(-1,1,1) (-1,0,0), matrixChild (-0.5,0,0), root:
  // S (-1,0,0), R_z (0,-1,0), T (1,1,3).
  expectNear(test::roomVertex(s, s.instances[3], 1), Vec3d(1, 1, 3));
  // leaf, flat-square vertex 2 (1,0,1): T (1,0,6), root: S (2,0,12), R_z (0,2,12), T (1,4,15).
  expectNear(test::roomVertex(s, s.instances[5], 2), Vec3d(1, 4, 15));
  // secondRoot, flat-square vertex 2 (1,0,1): R_y (-1,0,-1), T (9,0,-1).
  expectNear(test::roomVertex(s, s.instances[6], 2), Vec3d(9, 0, -1));
}

TEST(GltfHierarchy, TheMirroringNodeIsMarkedAndOnlyIt) {
  const Scene s = loadGltf(test::sceneData("hierarchy.gltf"), asAuthored());
  // Hand-worked determinants: root 2^3 = 8 (rotations add nothing), matrixChild 8 * 1,
  // mirrorChild 8 * 1 * -1, leaf 8, secondRoot 1.
  const double det[] = {8, 8, 8, -8, -8, 8, 1};
  for (size_t i = 0; i < s.instances.size(); ++i) {
    const Instance& inst = s.instances[i];
    SCOPED_TRACE(inst.node);
    EXPECT_EQ(inst.mirrored, inst.node == "mirrorChild");
    // Triple product of the transformed axes.
    const Vec3d x = transformVector(inst.roomFromModel, Vec3d(1, 0, 0));
    const Vec3d y = transformVector(inst.roomFromModel, Vec3d(0, 1, 0));
    const Vec3d z = transformVector(inst.roomFromModel, Vec3d(0, 0, 1));
    EXPECT_NEAR(glm::dot(glm::cross(x, y), z), det[i], 1e-12);
  }
  // Mirrored: the triangle (0,0,0) (1,0,0) (0,1,0), counter-clockwise about +z in its model frame,
  // is clockwise seen along its transformed normal, so the renderer must flip its winding.
  const Instance& m = s.instances[3];
  const Vec3d a = test::roomVertex(s, m, 0), b = test::roomVertex(s, m, 1), c = test::roomVertex(s, m, 2);
  const Mat3d normalMatrix = glm::transpose(glm::inverse(Mat3d(m.roomFromModel)));
  const Vec3d n = normalMatrix * Vec3d(0, 0, 1);
  EXPECT_LT(glm::dot(glm::cross(b - a, c - a), n), 0.0);
  // The same triangle under the root (not mirrored) keeps its winding.
  const Instance& r = s.instances[0];
  const Vec3d ra = test::roomVertex(s, r, 0), rb = test::roomVertex(s, r, 1), rc = test::roomVertex(s, r, 2);
  const Vec3d rn = glm::transpose(glm::inverse(Mat3d(r.roomFromModel))) * Vec3d(0, 0, 1);
  EXPECT_GT(glm::dot(glm::cross(rb - ra, rc - ra), rn), 0.0);
}

TEST(GltfHierarchy, MaterialFactorsAndExtensions) {
  const Scene s = loadGltf(test::sceneData("hierarchy.gltf"), asAuthored());
  const Mesh& tri = s.meshes.at(static_cast<size_t>(s.instances[0].mesh));
  ASSERT_GE(tri.material, 0);
  const SceneMaterial& m = s.materials.at(static_cast<size_t>(tri.material));
  EXPECT_EQ(m.name, "halfRed");
  EXPECT_EQ(m.baseColour, Vec4f(1, 0, 0, 0.5f));
  EXPECT_TRUE(m.doubleSided);
  EXPECT_TRUE(m.unlit);
  EXPECT_EQ(m.baseColourTexture, -1);
  // The square primitive has no material.
  EXPECT_EQ(s.meshes.at(static_cast<size_t>(s.instances[1].mesh)).material, -1);
  // The flat square has no normals in the file: its face normal is +y.
  const Mesh& flat = s.meshes.at(static_cast<size_t>(s.instances[2].mesh));
  for (size_t v = 0; v < flat.normals.size(); v += 3) EXPECT_EQ(Vec3f(flat.normals[v], flat.normals[v + 1], flat.normals[v + 2]), Vec3f(0, 1, 0));
}

// A cube with 8 shared corners and no NORMAL: glTF asks for flat normals, so every triangle's
// corners carry its face's axis normal, and each corner splits into one vertex per face (24).
TEST(GltfHierarchy, MissingNormalsAreTheCubesFaceNormals) {
  const Scene s = loadGltf(test::sceneData("cube_no_normals.gltf"), asAuthored());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.triangleCount(), 12u);
  EXPECT_EQ(m.vertexCount(), 24u);
  int perAxis[6] = {0, 0, 0, 0, 0, 0};
  for (uint32_t t = 0; t < 12; ++t) {
    // The face a triangle lies on: the coordinate all three corners share (+-0.5).
    int axis = -1;
    double side = 0;
    for (int k = 0; k < 3; ++k) {
      const float c0 = m.positions[m.indices[t * 3] * 3 + k];
      if (c0 == m.positions[m.indices[t * 3 + 1] * 3 + k] && c0 == m.positions[m.indices[t * 3 + 2] * 3 + k]) {
        axis = k;
        side = c0 > 0 ? 1 : -1;
      }
    }
    ASSERT_GE(axis, 0);
    ++perAxis[axis * 2 + (side > 0)];
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.indices[t * 3 + c];
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[v * 3 + k], k == axis ? side : 0.0) << "triangle " << t;
    }
  }
  for (int f = 0; f < 6; ++f) EXPECT_EQ(perAxis[f], 2);
  // Positions of the unwelded vertices are still the cube's corners.
  const Aabb box = test::roomVertexBounds(s);
  EXPECT_EQ(box.lower, Vec3d(-0.5));
  EXPECT_EQ(box.upper, Vec3d(0.5));
}

}  // namespace
}  // namespace cavern
