// Tests cutting meshes into clusters: exact triangles in order, bounding spheres and normal cones
// checked in long double against every triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "SphereMesh.h"
#include "cavern/frame/Clusters.h"

namespace cavern {
namespace {

using Real = long double;

struct V3 {
  Real x, y, z;
};
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Real dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 vertex(const Mesh& m, uint32_t v) { return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]}; }

// A bumpy sheet: (n+1)^2 shared vertices on z = bump(x, y), two triangles per cell, counter-
// clockwise seen from +z, rows in order (so consecutive triangles are neighbours), with normals
// and uvs. `bump` 0 gives a plane.
Mesh sheet(int n, float bump, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = (i + (i > 0 && i < n ? jitter(rng) : 0.0f)) / n, y = (j + (j > 0 && j < n ? jitter(rng) : 0.0f)) / n;
      const float z = bump * std::sin(6.0f * x) * std::cos(5.0f * y);
      m.positions.insert(m.positions.end(), {x, y, z});
      m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
      m.uvs.insert(m.uvs.end(), {x, y});
      m.bounds.extend(Vec3d(x, y, z));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  return m;
}

Mesh sphere(int slices, int stacks, float r) { return frametest::uvSphere(slices, stacks, r); }

TEST(Clusters, CoverEveryTriangleInOrderWithTheMeshsOwnVertexData) {
  const Mesh m = sheet(40, 0.1f, 1);  // 3200 triangles
  const ClusteredMesh cm = clusterMesh(m);
  ASSERT_TRUE(cm.ownArrays);
  ASSERT_TRUE(cm.cullable);
  ASSERT_EQ(cm.clusters.size(), (m.triangleCount() + CLUSTER_TRIANGLES - 1) / CLUSTER_TRIANGLES);
  uint32_t next = 0;
  for (const Cluster& c : cm.clusters) {
    EXPECT_EQ(c.firstTriangle, next);
    EXPECT_GE(c.triangleCount, 1u);
    EXPECT_LE(c.triangleCount, CLUSTER_TRIANGLES);
    EXPECT_LE(c.vertexCount, 3 * c.triangleCount);
    next += c.triangleCount;
    std::vector<bool> usedLocal(c.vertexCount, false);
    for (uint32_t t = 0; t < c.triangleCount; ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t local = cm.indices[c.firstIndex + 3 * t + k];
        ASSERT_LT(local, c.vertexCount);
        usedLocal[local] = true;
        const uint32_t v = c.firstVertex + local;
        const uint32_t original = m.indices[3 * (c.firstTriangle + t) + k];
        for (int a = 0; a < 3; ++a) {
          EXPECT_EQ(cm.positions[3 * v + a], m.positions[3 * original + a]);
          EXPECT_EQ(cm.normals[3 * v + a], m.normals[3 * original + a]);
        }
        for (int a = 0; a < 2; ++a) EXPECT_EQ(cm.uvs[2 * v + a], m.uvs[2 * original + a]);
      }
    for (bool u : usedLocal) EXPECT_TRUE(u);  // compact: no vertex the cluster does not use
  }
  EXPECT_EQ(next, m.triangleCount());
  // Border vertices are copied into each cluster that uses them: a bounded overhead.
  const size_t copied = cm.positions.size() / 3;
  EXPECT_GT(copied, m.vertexCount());
  EXPECT_LT(copied, 2 * m.vertexCount());
}

TEST(Clusters, SmallMeshesStayOneClusterDrawingTheirOwnArrays) {
  const Mesh m = sheet(8, 0.1f, 2);  // 128 triangles
  const ClusteredMesh cm = clusterMesh(m);
  EXPECT_FALSE(cm.ownArrays);
  EXPECT_TRUE(cm.cullable);
  ASSERT_EQ(cm.clusters.size(), 1u);
  EXPECT_EQ(cm.clusters[0].firstTriangle, 0u);
  EXPECT_EQ(cm.clusters[0].triangleCount, m.triangleCount());
  EXPECT_EQ(cm.clusters[0].vertexCount, m.vertexCount());
  EXPECT_TRUE(cm.positions.empty());
  EXPECT_GE(cm.clusters[0].sphereRadius, 0.0f);
}

TEST(Clusters, MeshesTheRasterizerMustSeeWholeAreNeitherCutNorCulled) {
  Mesh bad = sheet(20, 0.1f, 3);
  bad.indices[100] = bad.vertexCount();  // out of range: the rasterizer rejects the whole draw
  Mesh nan = sheet(20, 0.1f, 3);
  nan.positions[7] = std::numeric_limits<float>::quiet_NaN();
  Mesh noBounds = sheet(20, 0.1f, 3);
  noBounds.bounds = Aabb{};  // the scene gave no bounds: never culled, as before
  Mesh shortNormals = sheet(20, 0.1f, 3);
  shortNormals.normals.resize(30);
  for (const Mesh* m : {&bad, &nan, &noBounds, &shortNormals}) {
    const ClusteredMesh cm = clusterMesh(*m);
    EXPECT_FALSE(cm.cullable);
    EXPECT_FALSE(cm.ownArrays);
    ASSERT_EQ(cm.clusters.size(), 1u);
    EXPECT_EQ(cm.clusters[0].triangleCount, m->triangleCount());
    EXPECT_EQ(cm.clusters[0].vertexCount, m->vertexCount());
    EXPECT_GT(cm.clusters[0].coneSin, 1.0);
  }
}

TEST(Clusters, BoundingSpheresContainEveryVertexTheirTrianglesUse) {
  for (const Mesh& m : {sheet(40, 0.3f, 4), sphere(64, 32, 0.7f)}) {
    const ClusteredMesh cm = clusterMesh(m);
    for (const Cluster& c : cm.clusters) {
      const V3 centre{c.sphereCentre.x, c.sphereCentre.y, c.sphereCentre.z};
      for (uint32_t k = 0; k < 3 * c.triangleCount; ++k) {
        const V3 d = sub(vertex(m, m.indices[3 * c.firstTriangle + k]), centre);
        EXPECT_LE(std::sqrt(dot(d, d)), Real(c.sphereRadius));
      }
    }
  }
}

// Whenever the cone test calls a cluster back-facing, the eye is behind the plane of every
// triangle in it (long double, from the float vertices), by at least |eye - apex| sin(margin).
TEST(Clusters, TheConeTestIsConservativeForAnyEye) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const std::vector<Mesh> meshes = {sheet(40, 0.0f, 5), sheet(40, 0.05f, 6), sheet(40, 0.4f, 7), sphere(96, 48, 0.5f)};
  size_t culled = 0, tests = 0;
  for (const Mesh& m : meshes) {
    const ClusteredMesh cm = clusterMesh(m);
    for (int e = 0; e < 400; ++e) {
      // Eyes anywhere, and close to the surface (just behind and just in front of it).
      Vec3d eye(u(rng), u(rng), u(rng));
      if (e % 4 == 0) eye = Vec3d(0.5 + 0.1 * u(rng), 0.5 + 0.1 * u(rng), 0.01 * u(rng));
      const V3 ev{eye.x, eye.y, eye.z};
      for (const Cluster& c : cm.clusters) {
        ++tests;
        if (!clusterFacesAway(c, eye)) continue;
        ++culled;
        const V3 fromApex = sub(ev, V3{c.coneApex.x, c.coneApex.y, c.coneApex.z});
        const Real margin = std::sqrt(dot(fromApex, fromApex)) * std::sin(Real(CLUSTER_CONE_MARGIN));
        for (uint32_t t = c.firstTriangle; t < c.firstTriangle + c.triangleCount; ++t) {
          const V3 a = vertex(m, m.indices[3 * t]), b = vertex(m, m.indices[3 * t + 1]), cc = vertex(m, m.indices[3 * t + 2]);
          const V3 n = cross(sub(b, a), sub(cc, a));
          const Real behind = -dot(n, sub(ev, a)) / std::sqrt(dot(n, n));  // distance behind the plane
          ASSERT_GT(behind, margin * (1 - 1e-9L)) << "cluster at triangle " << c.firstTriangle << " triangle " << t;
        }
      }
    }
  }
  // The test does cull: about half of the clusters of the closed sphere face away from any eye.
  EXPECT_GT(culled, tests / 5);
}

TEST(Clusters, AFlatClusterFacesAwayExactlyFromBehindItsPlane) {
  const Mesh m = sheet(40, 0.0f, 8);  // z = 0, front side +z
  const ClusteredMesh cm = clusterMesh(m);
  for (const Cluster& c : cm.clusters) {
    EXPECT_LT(c.coneSin, std::sin(2 * CLUSTER_CONE_MARGIN));
    EXPECT_TRUE(clusterFacesAway(c, Vec3d(0.5, 0.5, -1.0)));
    EXPECT_FALSE(clusterFacesAway(c, Vec3d(0.5, 0.5, 1.0)));
    EXPECT_FALSE(clusterFacesAway(c, Vec3d(50.0, 0.5, -0.1)));  // behind, but almost edge-on
  }
}

TEST(Clusters, SphereOutsidePlaneUsesTheEllipsoidsExtentUnderScaling) {
  Cluster c;
  c.sphereCentre = Vec3f(0.0f);
  c.sphereRadius = 1.0f;
  // Plane x >= 2 in a frame where model x is scaled by 3: in the model frame 3 x - 2 >= 0.
  // The sphere's image reaches x = 3 there: not outside. Plane x >= 4: 3 x - 4 >= 0, outside.
  EXPECT_FALSE(clusterOutsidePlane(c, Vec4d(3.0, 0.0, 0.0, -2.0)));
  EXPECT_TRUE(clusterOutsidePlane(c, Vec4d(3.0, 0.0, 0.0, -4.0)));
  EXPECT_FALSE(clusterOutsidePlane(c, Vec4d(std::nan(""), 0.0, 0.0, -4.0)));
}

}  // namespace
}  // namespace cavern
