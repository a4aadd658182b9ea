// Ray picking against a scene: which instance, triangle and point a ray (a wand, a mouse) hits first.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cavern/frame/RayBvh.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Rays and hits are in the scene frame: the frame Instance::roomFromModel maps into (the room
// before navigation; with navigation, turn a room ray into it with
// NavigationTransform::sceneFromRoomPoint/Vector first).
struct PickHit {
  uint32_t instance = 0;     // index into Scene::instances
  uint32_t triangle = 0;     // triangle of the instance's mesh
  uint32_t primitiveId = 0;  // Instance::firstPrimitiveId + triangle: the id AOV's value
  double distance = 0.0;     // along the ray, in units of |dir| (scene metres for a unit dir)
  Vec3d point{0.0};          // scene frame
  Vec3d normal{0.0};         // the triangle's geometric normal, unit, facing the ray's origin
  Vec3d barycentric{0.0};    // weights of the triangle's vertices 0, 1, 2
  bool backFace = false;     // the ray met the triangle's back (clockwise) side
};

class ScenePicker {
public:
  // Builds a hierarchy per mesh (model frame) and one over the instances (scene frame). The scene
  // must outlive the picker; after edits call sceneChanged.
  explicit ScenePicker(const Scene& scene);
  // The scene's instances changed (moved, added, removed), and with meshesChanged meshes were
  // appended: refreshes the hierarchies (instances: a box each; only new meshes are built).
  void sceneChanged(bool meshesChanged);

  // The nearest hit along origin + t dir with t in (0, maxDistance], front or back faces, or
  // nothing. Watertight (Woop, Benthin and Wald 2013) in double: a ray through a shared edge or
  // vertex of a closed mesh hits one of its triangles, never slips between them. Exact ties
  // (coplanar overlapping triangles) go to the lower primitive id, the one the rasterizer keeps.
  std::optional<PickHit> pick(const Vec3d& originScene, const Vec3d& dirScene,
                              double maxDistance = 1e300) const;

  // Walk-mode ground query: distance along a unit dir to the first surface (GroundQuery shape).
  std::optional<double> distanceTo(const Vec3d& originScene, const Vec3d& dirScene) const;

private:
  struct MeshHierarchy {
    RayBvh bvh;  // over the mesh's triangles, model frame
  };
  const Scene* mScene;
  std::vector<MeshHierarchy> mMeshes;
  std::vector<Mat4d> mModelFromScene;  // per instance
  RayBvh mInstances;                   // over the instances' scene-frame boxes
};

}  // namespace cavern
