// Queues an application's scene edits and applies them to the rendered Scene between frames.
#include "cavern/app/SceneEdits.h"

#include <algorithm>

namespace cavern {

SceneEdits::SceneEdits(const Scene& initial)
    : mMeshCount(initial.meshes.size()), mMaterialCount(initial.materials.size()) {
  for (const Instance& in : initial.instances) {
    Entry e;
    e.handle = mNextHandle++;
    e.mesh = in.mesh;
    e.sceneFromModel = in.roomFromModel;
    e.node = in.node;
    mInstances.push_back(std::move(e));
  }
}

InstanceHandle SceneEdits::addInstance(int mesh, const Mat4d& sceneFromModel, std::string node) {
  Entry e;
  e.handle = mNextHandle++;
  e.mesh = mesh;
  e.sceneFromModel = sceneFromModel;
  e.node = std::move(node);
  mInstances.push_back(std::move(e));
  mInstancesDirty = true;
  return mInstances.back().handle;
}

void SceneEdits::removeInstance(InstanceHandle h) {
  const auto it = std::find_if(mInstances.begin(), mInstances.end(), [h](const Entry& e) { return e.handle == h; });
  if (it == mInstances.end()) return;
  mInstances.erase(it);
  mInstancesDirty = true;
}

void SceneEdits::setTransform(InstanceHandle h, const Mat4d& m) {
  for (Entry& e : mInstances)
    if (e.handle == h) {
      e.sceneFromModel = m;
      mInstancesDirty = true;
    }
}

int SceneEdits::addMesh(Mesh mesh) {
  mNewMeshes.push_back(std::move(mesh));
  return static_cast<int>(mMeshCount++);
}

int SceneEdits::addMaterial(SceneMaterial material) {
  mNewMaterials.push_back(std::move(material));
  return static_cast<int>(mMaterialCount++);
}

void SceneEdits::setMaterial(int material, const SceneMaterial& m) { mMaterialEdits.emplace_back(material, m); }

void SceneEdits::setMeshMaterial(int mesh, int material) { mMeshMaterialEdits.emplace_back(mesh, material); }

bool SceneEdits::alive(InstanceHandle h) const noexcept {
  return std::any_of(mInstances.begin(), mInstances.end(), [h](const Entry& e) { return e.handle == h; });
}

std::optional<Mat4d> SceneEdits::sceneFromModel(InstanceHandle h) const {
  for (const Entry& e : mInstances)
    if (e.handle == h) return e.sceneFromModel;
  return std::nullopt;
}

int SceneEdits::meshOf(InstanceHandle h) const {
  for (const Entry& e : mInstances)
    if (e.handle == h) return e.mesh;
  return -1;
}

InstanceHandle SceneEdits::handleAt(uint32_t index) const noexcept {
  return index < mAppliedOrder.size() ? mAppliedOrder[index] : NO_INSTANCE;
}

std::size_t SceneEdits::instanceCount() const noexcept { return mInstances.size(); }

SceneEdits::Applied SceneEdits::apply(Scene& scene, const Mat4d& roomFromScene) {
  Applied a;
  if (!mNewMeshes.empty()) {
    for (Mesh& m : mNewMeshes) scene.meshes.push_back(std::move(m));
    mNewMeshes.clear();
    a.meshes = true;
  }
  if (!mNewMaterials.empty() || !mMaterialEdits.empty() || !mMeshMaterialEdits.empty()) {
    for (SceneMaterial& m : mNewMaterials) scene.materials.push_back(std::move(m));
    for (const auto& [i, m] : mMaterialEdits)
      if (i >= 0 && i < static_cast<int>(scene.materials.size())) scene.materials[i] = m;
    for (const auto& [mesh, mat] : mMeshMaterialEdits)
      if (mesh >= 0 && mesh < static_cast<int>(scene.meshes.size())) scene.meshes[mesh].material = mat;
    mNewMaterials.clear();
    mMaterialEdits.clear();
    mMeshMaterialEdits.clear();
    a.materials = true;
  }
  const bool navigated = !mHaveApplied || roomFromScene != mAppliedRoomFromScene;
  if (mInstancesDirty || navigated || a.meshes) {
    scene.instances.clear();
    mAppliedOrder.clear();
    uint32_t nextId = 0;
    for (const Entry& e : mInstances) {
      if (e.mesh < 0 || e.mesh >= static_cast<int>(scene.meshes.size())) continue;
      Instance in;
      in.mesh = e.mesh;
      in.roomFromModel = roomFromScene * e.sceneFromModel;
      in.mirrored = glm::determinant(Mat3d(in.roomFromModel)) < 0.0;
      in.firstPrimitiveId = nextId;
      in.node = e.node;
      nextId += scene.meshes[e.mesh].triangleCount();
      scene.instances.push_back(std::move(in));
      mAppliedOrder.push_back(e.handle);
    }
    mInstancesDirty = false;
    mHaveApplied = true;
    mAppliedRoomFromScene = roomFromScene;
    a.instances = true;
  }
  a.any = a.instances || a.materials || a.meshes;
  return a;
}

}  // namespace cavern
