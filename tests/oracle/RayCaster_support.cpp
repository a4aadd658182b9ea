// The oracle's ray caster: scene triangles in double, a BVH, watertight hits, and per-pixel rays.
#include "RayCaster.h"

#include "EdgeProximity.h"
#include "WatertightTriangle.h"

namespace cavern::oracle {

RayCaster::RayCaster(const Scene& scene, RayCasterOptions options) : mOptions(options) {
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const Mesh& mesh = scene.meshes[inst.mesh];
    const bool doubleSided = mesh.material >= 0 && mesh.material < static_cast<int>(scene.materials.size()) &&
                             scene.materials[mesh.material].doubleSided;
    const bool flip = mOptions.honourMirrored && inst.mirrored;
    const uint32_t n = mesh.triangleCount();
    const uint32_t vertices = mesh.vertexCount();
    for (uint32_t i = 0; i < n; ++i) {
      Vec3d v[3];
      bool valid = true;
      for (int k = 0; k < 3; ++k) {
        const uint32_t vi = mesh.indices[3 * i + k];
        if (vi >= vertices) {
          valid = false;
          break;
        }
        const Vec3d p(mesh.positions[3 * vi], mesh.positions[3 * vi + 1], mesh.positions[3 * vi + 2]);
        v[k] = transformPoint(inst.roomFromModel, p);
      }
      if (!valid) continue;
      OracleTriangle t;
      t.v0 = v[0];
      t.v1 = v[1];
      t.v2 = v[2];
      t.frontNormal = glm::cross(v[1] - v[0], v[2] - v[0]);
      if (flip) t.frontNormal = -t.frontNormal;
      t.primitiveId = inst.firstPrimitiveId + i;
      t.doubleSided = doubleSided;
      mTriangles.push_back(t);
    }
  }
  for (uint32_t i = 0; i < mTriangles.size(); ++i) mByPrimitive.emplace(mTriangles[i].primitiveId, i);
  std::vector<Aabb> boxes(mTriangles.size());
  for (size_t i = 0; i < mTriangles.size(); ++i) {
    boxes[i].extend(mTriangles[i].v0);
    boxes[i].extend(mTriangles[i].v1);
    boxes[i].extend(mTriangles[i].v2);
  }
  mBvh.build(boxes);
}

bool RayCaster::culled(const OracleTriangle& t, const Vec3d& eye) const {
  // Front: the front normal points towards the eye (counter-clockwise seen from it).
  return mOptions.cullBackFaces && !t.doubleSided && !(glm::dot(t.frontNormal, eye - t.v0) > 0.0);
}

RayCaster::PrimitiveHit RayCaster::hitPrimitive(uint32_t primitiveId, const Vec3d& origin, const Vec3d& direction,
                                                double tMin) const {
  PrimitiveHit p;
  const auto it = mByPrimitive.find(primitiveId);
  if (it == mByPrimitive.end()) return p;
  p.found = true;
  const OracleTriangle& tri = mTriangles[it->second];
  const TriangleHit h = intersectWatertight(WatertightRay(origin, direction), tri.v0, tri.v1, tri.v2);
  p.hit = h.hit;
  p.t = h.t;
  p.accepted = h.hit && h.t >= tMin && !culled(tri, origin);
  return p;
}

RayHits RayCaster::cast(const Vec3d& origin, const Vec3d& direction, double tMin) const {
  RayHits h;
  const WatertightRay ray(origin, direction);
  mBvh.traverse(origin, direction, tMin, h.secondT, [&](uint32_t ti) {
    const OracleTriangle& tri = mTriangles[ti];
    if (culled(tri, origin)) return;
    const TriangleHit th = intersectWatertight(ray, tri.v0, tri.v1, tri.v2);
    if (!th.hit || !(th.t >= tMin)) return;
    if (th.t < h.nearestT) {
      h.secondT = h.nearestT;
      h.secondId = h.nearestId;
      h.nearestT = th.t;
      h.nearestId = tri.primitiveId;
    } else if (th.t < h.secondT) {
      h.secondT = th.t;
      h.secondId = tri.primitiveId;
    }
  });
  return h;
}

OracleImage RayCaster::castWall(const WallPixels& wall, const Vec3d& eyeInRoom, double nearDistance) const {
  OracleImage img;
  img.width = wall.width;
  img.height = wall.height;
  const size_t n = static_cast<size_t>(wall.width) * wall.height;
  img.id.assign(n, NO_HIT);
  img.nearestT.assign(n, std::numeric_limits<double>::infinity());
  img.secondT.assign(n, std::numeric_limits<double>::infinity());
  img.secondId.assign(n, NO_HIT);
  // The direction to a pixel centre has eyeHeight along the normal: depth along the normal at
  // parameter t is t * eyeHeight, so the near plane is at t = near / eyeHeight.
  const double eyeHeight = wall.heightAbove(eyeInRoom);
  const double tMin = nearDistance / eyeHeight;
  for (int y = 0; y < wall.height; ++y) {
    for (int x = 0; x < wall.width; ++x) {
      const RayHits h = cast(eyeInRoom, wall.pixelCentre(x, y) - eyeInRoom, tMin);
      const size_t i = img.index(x, y);
      img.id[i] = h.nearestId;
      img.nearestT[i] = h.nearestT;
      img.secondT[i] = h.secondT;
      img.secondId[i] = h.secondId;
    }
  }
  EdgeProximity edges(wall, eyeInRoom, nearDistance, EDGE_RADIUS_PX);
  for (const OracleTriangle& t : mTriangles) edges.addTriangle(t.v0, t.v1, t.v2);
  img.nearEdge = edges.flags();
  return img;
}

}  // namespace cavern::oracle
