// Fitting a model into the room: up-axis rotation, centring and uniform scaling.
#include "ScenePlacement.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "cavern/base/Error.h"

namespace cavern {

void markMirrored(Scene& scene) noexcept {
  for (Instance& inst : scene.instances) inst.mirrored = glm::determinant(Mat3d(inst.roomFromModel)) < 0.0;
}

Aabb exactRoomBounds(const Scene& scene) noexcept {
  Aabb box;
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const Mesh& m = scene.meshes[static_cast<size_t>(inst.mesh)];
    // Only vertices that triangles use count (a file may carry unused ones).
    std::vector<char> used(m.vertexCount(), 0);
    for (uint32_t i : m.indices) used[i] = 1;
    for (uint32_t v = 0; v < m.vertexCount(); ++v) {
      if (!used[v]) continue;
      const Vec3d p(m.positions[size_t{v} * 3], m.positions[size_t{v} * 3 + 1], m.positions[size_t{v} * 3 + 2]);
      box.extend(transformPoint(inst.roomFromModel, p));
    }
  }
  return box;
}

void placeInRoom(Scene& scene, const Placement& placement) {
  if (!(placement.boxSize > 0.0) || !std::isfinite(placement.boxSize))
    throw Error("scene placement: the fitting box size must be a positive number of metres");
  if (!isFinite(placement.boxCentre)) throw Error("scene placement: the fitting box centre must be finite");
  const Mat4d roomFromGltf = glm::mat4_cast(rotationBetweenUpAxes(UpAxis::PosY, placement.roomUp));
  // The default lights are written for a +y-up room.
  scene.lights.directionalTowardsLight = transformVector(roomFromGltf, scene.lights.directionalTowardsLight);
  scene.lights.pointPosition = transformPoint(roomFromGltf, scene.lights.pointPosition);
  if (!placement.asAuthored) {
    for (Instance& inst : scene.instances) inst.roomFromModel = roomFromGltf * inst.roomFromModel;
    const Aabb box = exactRoomBounds(scene);
    const Vec3d extent = box.extent();
    const double largest = std::max({extent.x, extent.y, extent.z});
    if (box.empty() || !(largest > 0.0) || !std::isfinite(largest))
      throw InputError(scene.source, 0, "", "the model has no extent to fit (all its vertices coincide); "
                                            "use --as-authored to place it unscaled");
    const double scale = placement.boxSize / largest;
    const Mat4d fit = glm::translate(Mat4d(1.0), placement.boxCentre) * glm::scale(Mat4d(1.0), Vec3d(scale)) *
                      glm::translate(Mat4d(1.0), -box.centre());
    for (Instance& inst : scene.instances) inst.roomFromModel = fit * inst.roomFromModel;
  }
  for (const Instance& inst : scene.instances)
    if (!isFinite(inst.roomFromModel))
      throw InputError(scene.source, 0, "nodes", "node '" + inst.node + "' has a transform that is not finite once placed");
  markMirrored(scene);
}

}  // namespace cavern
