// Scene-wide queries: drawn triangle count and the room-space bounding box of all instances.
#include "cavern/scene/Scene.h"

namespace cavern {

uint32_t Scene::primitiveCount() const noexcept {
  uint64_t total = 0;
  for (const Instance& inst : instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(meshes.size())) continue;
    total += meshes[static_cast<size_t>(inst.mesh)].triangleCount();
  }
  // The loaders refuse scenes whose ids would not fit (0xFFFFFFFF is the id AOV's background).
  return total > 0xFFFFFFFEull ? 0xFFFFFFFEu : static_cast<uint32_t>(total);
}

Aabb Scene::roomBounds() const noexcept {
  Aabb box;
  for (const Instance& inst : instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(meshes.size())) continue;
    box.extend(meshes[static_cast<size_t>(inst.mesh)].bounds.transformed(inst.roomFromModel));
  }
  return box;
}

}  // namespace cavern
