// Ray picking: instance hierarchy in the scene frame, triangle hierarchies in each mesh's model frame, a watertight test in double.
#include "cavern/frame/ScenePicker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cavern {
namespace {

struct TriangleHit {
  double t = 0.0;
  Vec3d barycentric{0.0};
};

// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection" (JCGT 2013): the ray is sheared
// onto +z so the edge tests are 2D cross products of the same sheared vertices for neighbouring
// triangles (a shared edge gives the same value with opposite sign: no gaps, no double hits
// beyond the tie). Edge values exactly 0 are recomputed in long double, as the paper does in
// double for its float version.
struct ShearedRay {
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 0;
  Vec3d origin{0.0};

  ShearedRay(const Vec3d& o, const Vec3d& d) : origin(o) {
    const Vec3d a = glm::abs(d);
    kz = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0.0) std::swap(kx, ky);  // keep the winding
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }

  bool intersect(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, double tMax, TriangleHit& hit) const {
    const Vec3d a = v0 - origin, b = v1 - origin, c = v2 - origin;
    const double ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
    const double bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
    const double cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
    double u = cx * by - cy * bx;
    double v = ax * cy - ay * cx;
    double w = bx * ay - by * ax;
    if (u == 0.0 || v == 0.0 || w == 0.0) {
      using L = long double;
      u = double(L(cx) * L(by) - L(cy) * L(bx));
      v = double(L(ax) * L(cy) - L(ay) * L(cx));
      w = double(L(bx) * L(ay) - L(by) * L(ax));
    }
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    const double det = u + v + w;
    if (det == 0.0) return false;
    const double az = sz * a[kz], bz = sz * b[kz], cz = sz * c[kz];
    const double t = u * az + v * bz + w * cz;
    if (det > 0.0 ? (t <= 0.0 || t > tMax * det) : (t >= 0.0 || t < tMax * det)) return false;
    const double inv = 1.0 / det;
    hit.t = t * inv;
    hit.barycentric = Vec3d(u * inv, v * inv, w * inv);
    return true;
  }
};

Vec3d vertex(const Mesh& m, uint32_t i) {
  return Vec3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
}

}  // namespace

ScenePicker::ScenePicker(const Scene& scene) : mScene(&scene) { sceneChanged(true); }

void ScenePicker::sceneChanged(bool meshesChanged) {
  const Scene& scene = *mScene;
  // Meshes are only appended: hierarchies of the meshes already there are kept.
  const std::size_t from = meshesChanged ? std::min(mMeshes.size(), scene.meshes.size()) : mMeshes.size();
  mMeshes.resize(scene.meshes.size());
  for (std::size_t k = from; k < scene.meshes.size(); ++k) {
    const Mesh& m = scene.meshes[k];
    std::vector<Aabb> boxes(m.triangleCount());
    for (uint32_t t = 0; t < m.triangleCount(); ++t)
      for (int j = 0; j < 3; ++j) boxes[t].extend(vertex(m, m.indices[3 * t + j]));
    mMeshes[k].bvh = RayBvh(boxes);
  }
  std::vector<Aabb> instanceBoxes(scene.instances.size());
  mModelFromScene.resize(scene.instances.size());
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& in = scene.instances[i];
    mModelFromScene[i] = glm::inverse(in.roomFromModel);
    if (in.mesh >= 0 && in.mesh < static_cast<int>(scene.meshes.size()))
      instanceBoxes[i] = scene.meshes[in.mesh].bounds.transformed(in.roomFromModel);
  }
  mInstances = RayBvh(instanceBoxes);
}

std::optional<PickHit> ScenePicker::pick(const Vec3d& o, const Vec3d& d, double maxDistance) const {
  std::optional<PickHit> best;
  if (!(glm::length(d) > 0.0)) return best;
  mInstances.traverse(o, d, 0.0, maxDistance, [&](uint32_t i, double tMax) {
    const Instance& in = mScene->instances[i];
    const Mesh& mesh = mScene->meshes[in.mesh];
    const Mat4d& mfs = mModelFromScene[i];
    // The same ray in the model frame (affine map: the parameter t is unchanged).
    const Vec3d om = Vec3d(mfs * Vec4d(o, 1.0)), dm = Vec3d(mfs * Vec4d(d, 0.0));
    const ShearedRay ray(om, dm);
    mMeshes[in.mesh].bvh.traverse(om, dm, 0.0, tMax, [&](uint32_t t, double tm) {
      const uint32_t* idx = &mesh.indices[3 * t];
      TriangleHit h;
      if (!ray.intersect(vertex(mesh, idx[0]), vertex(mesh, idx[1]), vertex(mesh, idx[2]), tm, h)) return tm;
      // An exact tie (coplanar surfaces) goes to the lower primitive id, as the rasterizer's
      // depth test keeps the first drawn.
      if (best && h.t == best->distance && in.firstPrimitiveId + t > best->primitiveId) return tm;
      PickHit p;
      p.instance = i;
      p.triangle = t;
      p.primitiveId = in.firstPrimitiveId + t;
      p.distance = h.t;
      p.point = o + h.t * d;
      p.barycentric = h.barycentric;
      const Vec3d v0 = vertex(mesh, idx[0]);
      const Vec3d nModel = glm::cross(vertex(mesh, idx[1]) - v0, vertex(mesh, idx[2]) - v0);
      p.backFace = glm::dot(nModel, dm) > 0.0;  // the model's counter-clockwise side is its front
      // Normals map by the inverse transpose; face the ray's origin.
      Vec3d n = glm::transpose(Mat3d(mfs)) * nModel;
      if (glm::dot(n, d) > 0.0) n = -n;
      const double len = glm::length(n);
      p.normal = len > 0.0 ? n / len : -glm::normalize(d);
      best = p;
      return h.t;
    });
    return best ? std::min(tMax, best->distance) : tMax;
  });
  return best;
}

std::optional<double> ScenePicker::distanceTo(const Vec3d& o, const Vec3d& d) const {
  if (auto h = pick(o, d)) return h->distance * glm::length(d);
  return std::nullopt;
}

}  // namespace cavern
