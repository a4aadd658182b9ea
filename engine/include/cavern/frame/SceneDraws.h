// Turns a Scene into per-view rasterizer draws: double-precision placement, eye subtracted first,
// and only the clusters of triangles the view can see.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "cavern/display/ViewSpec.h"
#include "cavern/frame/Clusters.h"
#include "cavern/frame/InstanceBvh.h"
#include "cavern/frame/TextureViews.h"
#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// What SceneDraws::build leaves out. Everything it leaves out is outside the frustum or faces
// away from the eye (by CLUSTER_CONE_MARGIN at least), so it draws no pixel: images and id
// buffers are bit-identical to those of the whole scene drawn uncut.
struct DrawCulling {
  // Clusters (and instances, through a hierarchy of their room-space boxes) whose bounds lie
  // outside the view's frustum (the near and side planes of clipFromEye).
  bool frustum = true;
  // Clusters of single-sided materials whose normal cone faces away from the eye. Only right for
  // rasterizer views that cull back faces (ShadingMode::Lit); CoverageCount views draw them.
  bool backFaces = true;
};

// What the rasterizer's front end pays for a draw and for a triangle it rejects (outside the
// frustum or back-facing), in vertex transforms. Measured with callgrind (2CylinderEngine in
// cave4, 16 views, engine/raster as of commit c4518dd): a vertex costs about 235 instructions
// (transform, outcodes, snapping), a rejected triangle about 85 (index check, outcodes or the
// snapped area), a draw about 800 (state set-up, a transform job, a chunk segment). An instance
// is sent as its surviving clusters only when they cost less than its whole mesh as one draw.
inline constexpr double DRAW_COST_VERTICES = 3.5;
inline constexpr double TRIANGLE_COST_VERTICES = 0.35;

// What changed in a scene since SceneDraws last looked (SceneDraws::sceneChanged).
struct SceneChange {
  bool instances = true;   // instances added, removed or moved (always refreshed: it is cheap)
  bool materials = false;  // Scene::materials edited or appended
  bool meshes = false;     // meshes appended (existing meshes must not change: their clusters are kept)
  bool textures = false;   // textures edited or appended (refreshes the materials too)
};

// Holds the rasterizer's views of a scene's textures and materials and the scene's meshes cut
// into clusters (built once per scene), and fills the per-view draw list (eyeFromModel =
// eyeFromRoom * roomFromModel in double, rounded to float once: the "eye-relative float with
// double set-up" path). Per view: instances whose room-space box is outside the frustum are
// skipped (InstanceBvh); of the rest, clusters outside the frustum or facing away from the eye
// are dropped, and an instance is sent as its surviving clusters' draws when they cost the
// rasterizer less than the whole mesh (see DRAW_COST_VERTICES), else as one whole draw. Draws
// come in instance order, then triangle order; a cluster's draw has firstPrimitiveId = the
// instance's + the cluster's first triangle, so primitive ids and the submission order of the
// triangles drawn are those of the whole scene. Meshes that cannot be cut (see clusterMesh) are
// drawn whole and never culled. build() is const and keeps no state: views may be built on
// several threads at once.
class SceneDraws {
public:
  explicit SceneDraws(const Scene& scene);

  // The scene was edited (between frames; never while a view is being built): refreshes what
  // depends on it. Instance edits cost a box per instance; materials a pass over them; new meshes
  // are clustered (existing ones keep their clusters); textures rebuild every texture view.
  void sceneChanged(SceneChange what);

  // Draws for one view; `out` is reused between calls. With DrawCulling{false, false}: one
  // draw per instance with the mesh's own arrays and bounds (the scene as given).
  void build(const ViewSpec& view, std::vector<raster::DrawItem>& out, DrawCulling culling = {}) const;
  // The scene's lights in the view's eye frame.
  raster::Lights lights(const ViewSpec& view) const;
  const Scene& scene() const noexcept { return *mScene; }

  // Per scene mesh, its clusters (same order as Scene::meshes).
  const std::vector<ClusteredMesh>& clusteredMeshes() const noexcept { return mClustered; }

private:
  // The draw of a whole instance; eyeFromModel = eyeFromRoom * roomFromModel, in double (the eye
  // is subtracted, inside eyeFromRoom, before anything is rounded to float).
  raster::DrawItem instanceDraw(const ViewSpec& view, const Mat4d& eyeFromModel, const Instance& inst,
                                const Mesh& mesh) const;
  void buildWhole(const ViewSpec& view, std::vector<raster::DrawItem>& out) const;
  void refreshMaterials();
  void refreshMeshes();
  void refreshInstances();

  const Scene* mScene;
  std::unique_ptr<TextureViews> mTextures;  // owned on the heap: materials point into it
  std::vector<raster::Material> mMaterials;  // one per scene material, plus a default at the end
  std::vector<ClusteredMesh> mClustered;     // per scene mesh
  std::vector<uint32_t> mCullable;           // instances with a cullable, non-empty mesh, increasing
  std::vector<uint32_t> mWhole;              // drawable instances of meshes that are never culled
  InstanceBvh mInstanceBvh;                  // over mCullable's room-space boxes (item k: mCullable[k])
};

// The rasterizer's view for a ViewSpec at a pixel size.
raster::View rasterView(const ViewSpec& view, int width, int height, const raster::Lights& lights,
                        const Vec4f& clearColour);

}  // namespace cavern
