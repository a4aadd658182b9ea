// Cutting meshes into clusters: compact vertex arrays, bounding spheres and normal cones.
#include "cavern/frame/Clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cavern {

namespace {

constexpr uint32_t UNUSED = std::numeric_limits<uint32_t>::max();

bool allFinite(const std::vector<float>& v) noexcept {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

// True when the rasterizer may see the mesh in pieces: indices in range and every array finite
// and of the positions' size. Otherwise the mesh is drawn whole, exactly as given, so the
// rasterizer rejects (or draws) it as one draw.
bool canCut(const Mesh& mesh) noexcept {
  const size_t vertices = mesh.positions.size() / 3;
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0 || mesh.bounds.empty()) return false;
  if (!mesh.normals.empty() && mesh.normals.size() != 3 * vertices) return false;
  if (!mesh.uvs.empty() && mesh.uvs.size() != 2 * vertices) return false;
  for (uint32_t i : mesh.indices)
    if (i >= vertices) return false;
  return allFinite(mesh.positions) && allFinite(mesh.normals) && allFinite(mesh.uvs);
}

Vec3d position(const float* positions, uint32_t vertex) noexcept {
  const float* p = positions + 3 * size_t(vertex);
  return Vec3d(p[0], p[1], p[2]);
}

// Bounding sphere of the vertices a triangle range uses: the centre of their box (rounded to
// float, as the draw carries it), the radius the largest distance from that centre, rounded up.
void boundSphere(Cluster& c, const float* positions, const uint32_t* indices) noexcept {
  Aabb box;
  for (uint32_t k = 0; k < 3 * c.triangleCount; ++k) box.extend(position(positions, indices[k]));
  const Vec3f centre(box.centre());
  double r2 = 0.0;
  for (uint32_t k = 0; k < 3 * c.triangleCount; ++k) {
    const Vec3d d = position(positions, indices[k]) - Vec3d(centre);
    r2 = std::max(r2, glm::dot(d, d));
  }
  float radius = static_cast<float>(std::sqrt(r2) * (1.0 + 1e-6));
  while (double(radius) < std::sqrt(r2)) radius = std::nextafter(radius, std::numeric_limits<float>::infinity());
  c.sphereCentre = centre;
  c.sphereRadius = radius;
}

// Normal cone of a triangle range, from the triangles' geometric face normals (their winding,
// as the rasterizer's facing test sees it; zero-area triangles have no facing and are left out).
//
// With unit normals n_i, an axis a with dot(n_i, a) >= cos(theta) for all i, and an apex A
// behind every triangle plane (dot(n_i, A - p_i) <= 0, p_i a vertex of triangle i), an eye
// e = A - v has dot(n_i, e - p_i) <= -dot(n_i, v). When the angle phi between v and a is below
// 90 degrees - theta - margin, dot(n_i, v) >= |v| cos(theta + phi) > |v| sin(margin) for every
// i: the eye is behind every plane, by at least |v| sin(margin). The apex is the sphere's centre
// moved back along the axis just far enough: A = C - t a, t = max_i dot(n_i, C - p_i) / dot(n_i, a).
// (The test of Wihlidal, "Optimizing the graphics pipeline with compute", GDC 2016, and
// meshoptimizer's meshopt_computeClusterBounds; derived and written here.)
void boundCone(Cluster& c, const float* positions, const uint32_t* indices, std::vector<Vec3d>& normals,
               std::vector<Vec3d>& points) noexcept {
  normals.clear();
  points.clear();
  for (uint32_t t = 0; t < c.triangleCount; ++t) {
    const uint32_t* idx = indices + 3 * size_t(t);
    const Vec3d a = position(positions, idx[0]);
    const Vec3d n = glm::cross(position(positions, idx[1]) - a, position(positions, idx[2]) - a);
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    normals.push_back(n / len);
    points.push_back(a);
  }
  c.coneSin = 2.0;
  if (normals.empty()) return;
  // Two candidate axes: the mean normal and the centre of the normals' box; the tighter wins.
  Vec3d mean(0.0);
  Aabb box;
  for (const Vec3d& n : normals) {
    mean += n;
    box.extend(n);
  }
  double bestCos = -2.0;
  Vec3d axis(0.0);
  for (Vec3d candidate : {mean, box.centre()}) {
    const double len = glm::length(candidate);
    if (!(len > 1e-12)) continue;
    candidate /= len;
    double lowest = 2.0;
    for (const Vec3d& n : normals) lowest = std::min(lowest, glm::dot(n, candidate));
    if (lowest > bestCos) {
      bestCos = lowest;
      axis = candidate;
    }
  }
  const double halfAngle = std::acos(std::clamp(bestCos, -1.0, 1.0));
  const double limit = 0.5 * 3.14159265358979323846 - CLUSTER_CONE_MARGIN;
  if (!(halfAngle < limit)) return;  // the normals spread over a half-sphere: no cone
  const Vec3d centre(c.sphereCentre);
  double back = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < normals.size(); ++i)
    back = std::max(back, glm::dot(normals[i], centre - points[i]) / glm::dot(normals[i], axis));
  c.coneAxis = axis;
  c.coneApex = centre - back * axis;
  c.coneSin = std::sin(halfAngle + CLUSTER_CONE_MARGIN);
}

}  // namespace

size_t ClusteredMesh::bytes() const noexcept {
  return positions.capacity() * sizeof(float) + normals.capacity() * sizeof(float) + uvs.capacity() * sizeof(float) +
         indices.capacity() * sizeof(uint32_t) + clusters.capacity() * sizeof(Cluster);
}

ClusteredMesh clusterMesh(const Mesh& mesh, uint32_t maxTriangles) {
  ClusteredMesh out;
  const uint32_t triangles = mesh.triangleCount();
  if (!canCut(mesh)) {
    // Drawn whole, as given; the draw keeps the bounds the scene gave (the rasterizer may still
    // cull it by them), SceneDraws culls nothing of it.
    Cluster c;
    c.triangleCount = triangles;
    c.vertexCount = mesh.vertexCount();
    if (!mesh.bounds.empty()) {
      const Sphere s = boundingSphere(mesh.bounds);
      c.sphereCentre = Vec3f(s.centre);
      c.sphereRadius = static_cast<float>(s.radius);
    }
    out.clusters.push_back(c);
    return out;
  }
  out.cullable = true;
  for (uint32_t i : mesh.indices) out.bounds.extend(position(mesh.positions.data(), i));
  std::vector<Vec3d> normals, points;
  if (triangles <= std::max<uint32_t>(maxTriangles, 1)) {
    Cluster c;
    c.triangleCount = triangles;
    c.vertexCount = mesh.vertexCount();
    if (triangles > 0) {
      boundSphere(c, mesh.positions.data(), mesh.indices.data());
      boundCone(c, mesh.positions.data(), mesh.indices.data(), normals, points);
    }
    out.clusters.push_back(c);
    return out;
  }

  out.ownArrays = true;
  const uint32_t count = (triangles + maxTriangles - 1) / maxTriangles;
  const bool hasNormals = !mesh.normals.empty(), hasUvs = !mesh.uvs.empty();
  std::vector<uint32_t> local(mesh.vertexCount(), UNUSED);
  std::vector<uint32_t> used;
  out.clusters.reserve(count);
  out.indices.reserve(mesh.indices.size());
  for (uint32_t k = 0; k < count; ++k) {
    Cluster c;
    c.firstTriangle = uint32_t(uint64_t(triangles) * k / count);
    c.triangleCount = uint32_t(uint64_t(triangles) * (k + 1) / count) - c.firstTriangle;
    c.firstVertex = static_cast<uint32_t>(out.positions.size() / 3);
    c.firstIndex = static_cast<uint32_t>(out.indices.size());
    used.clear();
    for (size_t i = 3 * size_t(c.firstTriangle); i < 3 * size_t(c.firstTriangle + c.triangleCount); ++i) {
      const uint32_t v = mesh.indices[i];
      if (local[v] == UNUSED) {
        local[v] = static_cast<uint32_t>(used.size());
        used.push_back(v);
      }
      out.indices.push_back(local[v]);
    }
    for (uint32_t v : used) {
      out.positions.insert(out.positions.end(), mesh.positions.begin() + 3 * size_t(v),
                           mesh.positions.begin() + 3 * size_t(v) + 3);
      if (hasNormals)
        out.normals.insert(out.normals.end(), mesh.normals.begin() + 3 * size_t(v), mesh.normals.begin() + 3 * size_t(v) + 3);
      if (hasUvs) out.uvs.insert(out.uvs.end(), mesh.uvs.begin() + 2 * size_t(v), mesh.uvs.begin() + 2 * size_t(v) + 2);
      local[v] = UNUSED;
    }
    c.vertexCount = static_cast<uint32_t>(used.size());
    out.clusters.push_back(c);
  }
  out.positions.shrink_to_fit();
  out.normals.shrink_to_fit();
  out.uvs.shrink_to_fit();
  for (Cluster& c : out.clusters) {
    const float* p = out.positions.data() + 3 * size_t(c.firstVertex);
    const uint32_t* idx = out.indices.data() + c.firstIndex;
    boundSphere(c, p, idx);
    boundCone(c, p, idx, normals, points);
  }
  return out;
}

}  // namespace cavern
