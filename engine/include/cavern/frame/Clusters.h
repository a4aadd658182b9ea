// Meshes cut into clusters for per-view culling: contiguous triangle ranges, each with compact
// vertex arrays, a bounding sphere and a normal cone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cavern/math/Bounds.h"
#include "cavern/math/Types.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Triangles per cluster, at most. A cluster sent as a draw costs the rasterizer about 800
// instructions (state set-up, a transform job, a chunk segment: 6 per triangle at 128), and
// SceneDraws::build about 20 ns per cluster per view. Smaller clusters fit the frustum and the
// eye's facing more closely but copy more shared vertices. Measured on cave4's track: a 1M-
// triangle sphere sends 89k / 112k / 167k triangles per view at 64 / 128 / 256 with build()
// at 240 / 175 / 80 us per view; 2CylinderEngine sends 46k / 49k / 50k triangles.
inline constexpr uint32_t CLUSTER_TRIANGLES = 128;

// Angular margin of the normal-cone test, radians: a cluster counts as back-facing only when
// the eye is behind every triangle's plane by at least |eye - apex| sin(margin). The rasterizer
// decides facing from float, snapped vertices, and snapping to 1/256 px can turn a triangle seen
// almost edge-on: for an equilateral triangle L px across only within about 0.0135 / L rad of
// edge-on. 0.01 rad covers that down to L = 1.4 px (smaller triangles that turn cover almost no
// sample) and costs 1-2 % of the clusters the cone test culls (2CylinderEngine, a tessellated
// sphere, cave4's track).
inline constexpr double CLUSTER_CONE_MARGIN = 0.01;

// One contiguous range of a mesh's triangles, with its own vertex arrays.
struct Cluster {
  uint32_t firstTriangle = 0;  // the mesh's triangle index of the cluster's triangle 0
  uint32_t triangleCount = 0;
  uint32_t firstVertex = 0;    // into the vertex arrays the cluster draws (ClusteredMesh::ownArrays)
  uint32_t vertexCount = 0;
  uint32_t firstIndex = 0;     // into the index array it draws; its indices count from firstVertex
  // Bounding sphere in the model frame, containing every vertex the cluster's triangles use
  // (radius rounded up). Radius < 0: no bounds (the cluster is never culled by them).
  Vec3f sphereCentre{0.0f};
  float sphereRadius = -1.0f;
  // Normal cone (model frame): the eye is behind the plane of every triangle of the cluster by
  // an angle of at least CLUSTER_CONE_MARGIN when the angle between (coneApex - eye) and coneAxis is
  // below 90 degrees minus (the cone's half-angle + the margin), that is
  // dot(coneApex - eye, coneAxis) > |coneApex - eye| * coneSin. coneSin > 1: never.
  Vec3d coneApex{0.0};         // metres (model units)
  Vec3d coneAxis{0.0, 0.0, 1.0};  // unit
  double coneSin = 2.0;        // sin(half-angle + margin)
};

// A mesh's clusters and the vertex arrays they draw.
struct ClusteredMesh {
  // true: clusters draw positions/normals/uvs/indices below; false: one cluster drawing the
  // mesh's own arrays (few triangles, or data the rasterizer must see whole: see clusterMesh).
  bool ownArrays = false;
  // false: no bounds or normal cone could be trusted (out-of-range indices, non-finite or
  // mis-sized vertex data, empty Mesh::bounds): the mesh is drawn whole and never culled.
  bool cullable = false;
  std::vector<float> positions;   // 3 per vertex, model frame (copies of the mesh's)
  std::vector<float> normals;     // 3 per vertex, or empty when the mesh has none
  std::vector<float> uvs;         // 2 per vertex, or empty when the mesh has none
  std::vector<uint32_t> indices;  // 3 per triangle, local to each cluster's vertices
  std::vector<Cluster> clusters;  // in triangle order; together exactly the mesh's triangles
  Aabb bounds;                    // model frame, every vertex a triangle uses (cullable only)

  // Heap bytes of the arrays above (the copies clusters add to the mesh's own).
  size_t bytes() const noexcept;
};

// Cuts a mesh into ceil(n / maxTriangles) clusters of equal size (to one triangle), in triangle
// order; a mesh of at most maxTriangles triangles stays one cluster drawing its own arrays.
// Each cluster's vertices are the ones its triangles use, in order of first use.
ClusteredMesh clusterMesh(const Mesh& mesh, uint32_t maxTriangles = CLUSTER_TRIANGLES);

// True when an eye at eyeInModel (model frame) is behind every triangle plane of the cluster
// (see Cluster::coneSin). Conservative; false for NaN.
inline bool clusterFacesAway(const Cluster& c, const Vec3d& eyeInModel) noexcept {
  const Vec3d d = c.coneApex - eyeInModel;
  const double along = glm::dot(d, c.coneAxis);
  return along > 0.0 && along * along > glm::dot(d, d) * (c.coneSin * c.coneSin);
}

// True when the cluster's bounding sphere is entirely on the outside of the plane
// n.x + w >= 0 (model frame; n need not be unit: an affine map's non-uniform scale stays exact,
// the sphere's image being an ellipsoid whose extent along the plane normal is r |n|).
inline bool clusterOutsidePlane(const Cluster& c, const Vec4d& planeInModel) noexcept {
  const Vec3d n(planeInModel);
  const double r = double(c.sphereRadius) * glm::length(n);
  return glm::dot(n, Vec3d(c.sphereCentre)) + planeInModel.w < -r;
}

}  // namespace cavern
