// Scene edits an application asks for during update: recorded, then applied between frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cavern/scene/Scene.h"

namespace cavern {

// A stable name for an instance: it survives other instances' removal (an index does not).
using InstanceHandle = uint32_t;
inline constexpr InstanceHandle NO_INSTANCE = 0xffffffffu;

// Holds the application's view of the scene: every instance in the scene frame
// (sceneFromModel) under a handle. Edits are queued while the frame before renders and applied by
// the runtime between frames (apply), which is when the renderer's workers are idle: an
// application never touches the Scene the renderer reads.
class SceneEdits {
public:
  // Takes the loaded scene's instances (their roomFromModel is their scene-frame placement).
  explicit SceneEdits(const Scene& initial);

  // Queued edits, in order; take effect at the next frame.
  InstanceHandle addInstance(int mesh, const Mat4d& sceneFromModel, std::string node = {});
  void removeInstance(InstanceHandle h);
  void setTransform(InstanceHandle h, const Mat4d& sceneFromModel);
  int addMesh(Mesh mesh);                   // its index (valid for addInstance at once)
  int addMaterial(SceneMaterial material);  // its index
  void setMaterial(int material, const SceneMaterial& m);
  void setMeshMaterial(int mesh, int material);

  // Queries on the state after the queued edits.
  bool alive(InstanceHandle h) const noexcept;
  std::optional<Mat4d> sceneFromModel(InstanceHandle h) const;
  int meshOf(InstanceHandle h) const;
  // The handle of the instance at `index` of the Scene as last applied (a pick's instance).
  InstanceHandle handleAt(uint32_t index) const noexcept;
  std::size_t instanceCount() const noexcept;

  // What apply() changed, for the renderer (SceneDraws::sceneChanged) and the picker.
  struct Applied {
    bool any = false, instances = false, materials = false, meshes = false;
  };
  // Writes the edits into `scene`: instances in handle order of creation, roomFromModel =
  // roomFromScene * sceneFromModel, firstPrimitiveId renumbered, meshes and materials appended or
  // changed. `roomFromScene` is the navigation transform (its change counts as an instance edit
  // when it differs from the last applied one).
  Applied apply(Scene& scene, const Mat4d& roomFromScene);

private:
  struct Entry {
    InstanceHandle handle = NO_INSTANCE;
    int mesh = -1;
    Mat4d sceneFromModel{1.0};
    std::string node;
    bool mirrored = false;
  };
  std::vector<Entry> mInstances;            // live instances, in creation order
  std::vector<Mesh> mNewMeshes;             // queued appends
  std::vector<SceneMaterial> mNewMaterials;
  std::vector<std::pair<int, SceneMaterial>> mMaterialEdits;
  std::vector<std::pair<int, int>> mMeshMaterialEdits;
  std::vector<InstanceHandle> mAppliedOrder;  // handle per Scene::instances index, as last applied
  InstanceHandle mNextHandle = 0;
  std::size_t mMeshCount = 0, mMaterialCount = 0;  // counts after the queued appends
  bool mInstancesDirty = true;
  bool mHaveApplied = false;
  Mat4d mAppliedRoomFromScene{1.0};
};

}  // namespace cavern
