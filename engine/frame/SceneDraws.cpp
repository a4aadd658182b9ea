// Per-view draw lists: visible instances (hierarchy of room-space boxes), visible clusters
// (bounding sphere, normal cone), placement composed with eyeFromRoom in double, then rounded.
#include "cavern/frame/SceneDraws.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cavern {

namespace {

// The near and side planes of a clip-from-frame matrix in that frame (inside: dot(p.xyz, x) +
// p.w >= 0), in engine/raster's order and convention: near (w - z >= 0, reversed-Z), left, right,
// bottom, top. Not normalized (every test here is invariant to the planes' scale).
std::array<Vec4d, 5> frustumPlanes(const Mat4d& clipFromFrame) noexcept {
  const Mat4d& m = clipFromFrame;
  auto row = [&](int i) { return Vec4d(m[0][i], m[1][i], m[2][i], m[3][i]); };
  return {row(3) - row(2), row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1)};
}

// What a draw costs the rasterizer's front end, in vertex transforms (see DRAW_COST_VERTICES).
double frontEndCost(uint32_t vertices, uint32_t triangles) noexcept {
  return double(vertices) + TRIANGLE_COST_VERTICES * double(triangles) + DRAW_COST_VERTICES;
}

bool valid(const Scene& s, const Instance& inst) noexcept {
  return inst.mesh >= 0 && inst.mesh < static_cast<int>(s.meshes.size()) && !s.meshes[inst.mesh].indices.empty();
}

}  // namespace

SceneDraws::SceneDraws(const Scene& scene) : mScene(&scene), mTextures(std::make_unique<TextureViews>(scene)) {
  refreshMaterials();
  refreshMeshes();
  refreshInstances();
}

void SceneDraws::sceneChanged(SceneChange what) {
  if (what.textures) mTextures = std::make_unique<TextureViews>(*mScene);
  if (what.textures || what.materials) refreshMaterials();
  if (what.meshes) refreshMeshes();
  refreshInstances();  // cheap (a box per instance), and needed after any of the above
}

void SceneDraws::refreshMaterials() {
  const Scene& scene = *mScene;
  const std::vector<raster::TextureView>& textures = mTextures->views();
  mMaterials.clear();
  mMaterials.reserve(scene.materials.size() + 1);
  for (const SceneMaterial& m : scene.materials) {
    raster::Material r;
    r.baseColour = m.baseColour;
    r.baseColourTexture = (m.baseColourTexture >= 0 && m.baseColourTexture < static_cast<int>(textures.size()))
                              ? &textures[m.baseColourTexture]
                              : nullptr;
    r.specular = m.specular;
    r.shininess = m.shininess;
    r.doubleSided = m.doubleSided;
    r.unlit = m.unlit;
    mMaterials.push_back(r);
  }
  mMaterials.push_back(raster::Material{});  // default material (glTF: white, single-sided)
}

void SceneDraws::refreshMeshes() {
  // Meshes are only ever appended (SceneChange::meshes); their clusters are built once.
  mClustered.resize(std::min(mClustered.size(), mScene->meshes.size()));
  mClustered.reserve(mScene->meshes.size());
  for (std::size_t k = mClustered.size(); k < mScene->meshes.size(); ++k) mClustered.push_back(clusterMesh(mScene->meshes[k]));
}

void SceneDraws::refreshInstances() {
  const Scene& scene = *mScene;
  mCullable.clear();
  mWhole.clear();
  std::vector<Aabb> roomBoxes;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (!valid(scene, inst)) continue;
    const ClusteredMesh& cm = mClustered[inst.mesh];
    const Aabb room = cm.bounds.transformed(inst.roomFromModel);
    const bool finite = isFinite(room.lower) && isFinite(room.upper);
    if (cm.cullable && finite) {
      mCullable.push_back(i);
      roomBoxes.push_back(room);
    } else {
      mWhole.push_back(i);
    }
  }
  mInstanceBvh = InstanceBvh(roomBoxes);
}

raster::DrawItem SceneDraws::instanceDraw(const ViewSpec& view, const Mat4d& eyeFromModel, const Instance& inst,
                                          const Mesh& mesh) const {
  raster::DrawItem d;
  d.positions = mesh.positions.data();
  d.normals = mesh.normals.empty() ? nullptr : mesh.normals.data();
  d.uvs = mesh.uvs.empty() ? nullptr : mesh.uvs.data();
  d.indices = mesh.indices.data();
  d.vertexCount = mesh.vertexCount();
  d.triangleCount = mesh.triangleCount();
  d.firstPrimitiveId = inst.firstPrimitiveId;
  d.eyeFromModel = Mat4f(eyeFromModel);
  d.clipFromModel = Mat4f(view.clipFromEye * eyeFromModel);  // one rounding of the double product
  const Mat3d linear(eyeFromModel);
  d.eyeNormalFromModel = Mat3f(glm::transpose(glm::inverse(linear)));
  d.mirrored = glm::determinant(linear) < 0.0;
  if (!mesh.bounds.empty()) {
    const Sphere sphere = boundingSphere(mesh.bounds);
    d.boundsCentre = Vec3f(sphere.centre);
    d.boundsRadius = static_cast<float>(sphere.radius);
  }
  const int mi = (mesh.material >= 0 && mesh.material < static_cast<int>(mScene->materials.size()))
                     ? mesh.material
                     : static_cast<int>(mMaterials.size()) - 1;
  d.material = mMaterials[mi];
  return d;
}

void SceneDraws::buildWhole(const ViewSpec& view, std::vector<raster::DrawItem>& out) const {
  const Scene& s = *mScene;
  out.reserve(s.instances.size());
  for (const Instance& inst : s.instances)
    if (valid(s, inst)) out.push_back(instanceDraw(view, view.eyeFromRoom * inst.roomFromModel, inst, s.meshes[inst.mesh]));
}

void SceneDraws::build(const ViewSpec& view, std::vector<raster::DrawItem>& out, DrawCulling culling) const {
  out.clear();
  if (!culling.frustum && !culling.backFaces) {
    buildWhole(view, out);
    return;
  }
  const Scene& s = *mScene;
  // Candidate instances, in instance order: the hierarchy's hits (with the frustum planes each
  // one's box straddles) merged with the instances that are never culled.
  std::vector<InstanceBvh::Hit> hits;
  hits.reserve(mCullable.size());
  if (culling.frustum) {
    const std::array<Vec4d, 5> roomPlanes = frustumPlanes(view.clipFromEye * view.eyeFromRoom);
    mInstanceBvh.query(roomPlanes, hits);
  } else {
    for (uint32_t k = 0; k < mCullable.size(); ++k) hits.push_back(InstanceBvh::Hit{k, 0});
  }
  std::vector<uint32_t> kept;  // the current instance's clusters that survive
  size_t nextHit = 0, nextWhole = 0;
  while (nextHit < hits.size() || nextWhole < mWhole.size()) {
    const bool takeWhole =
        nextHit == hits.size() || (nextWhole < mWhole.size() && mWhole[nextWhole] < mCullable[hits[nextHit].item]);
    if (takeWhole) {
      const Instance& inst = s.instances[mWhole[nextWhole++]];
      out.push_back(instanceDraw(view, view.eyeFromRoom * inst.roomFromModel, inst, s.meshes[inst.mesh]));
      continue;
    }
    const InstanceBvh::Hit hit = hits[nextHit++];
    const Instance& inst = s.instances[mCullable[hit.item]];
    const Mesh& mesh = s.meshes[inst.mesh];
    const ClusteredMesh& cm = mClustered[inst.mesh];
    const Mat4d eyeFromModel = view.eyeFromRoom * inst.roomFromModel;
    raster::DrawItem d = instanceDraw(view, eyeFromModel, inst, mesh);
    if (d.material.alphaMode == raster::AlphaMode::Blend) {
      // Blended draws are sorted back to front by the rasterizer, draw by draw: cutting one into
      // clusters would change that order. Drawn whole (its box is in the frustum).
      out.push_back(d);
      continue;
    }
    // The frustum planes still to test, in the model frame (rows of clipFromModel, in double).
    const std::array<Vec4d, 5> modelPlanes = frustumPlanes(view.clipFromEye * eyeFromModel);
    std::array<Vec4d, 5> planes;
    int planeCount = 0;
    for (int p = 0; p < 5; ++p)
      if (hit.straddled & (1u << p)) planes[planeCount++] = modelPlanes[p];
    // Facing is decided in the model frame: an affine map keeps which side of a triangle's plane
    // the eye is on, and a mirroring one (det < 0) flips both the winding and the front winding
    // (DrawItem::mirrored), so "the eye is in front of the counter-clockwise side" stays true.
    const bool cullFacing = culling.backFaces && !d.material.doubleSided;
    const Mat3d modelFromEyeLinear = glm::inverse(Mat3d(eyeFromModel));
    const Vec3d eyeInModel = -(modelFromEyeLinear * Vec3d(eyeFromModel[3]));
    kept.clear();
    double clusterCost = 0.0;
    for (uint32_t k = 0; k < cm.clusters.size(); ++k) {
      const Cluster& c = cm.clusters[k];
      bool outside = false;
      for (int p = 0; p < planeCount && !outside; ++p) outside = clusterOutsidePlane(c, planes[p]);
      if (outside || (cullFacing && clusterFacesAway(c, eyeInModel))) continue;
      kept.push_back(k);
      clusterCost += frontEndCost(c.vertexCount, c.triangleCount);
    }
    if (kept.empty()) continue;
    // The whole mesh as one draw when that costs the rasterizer less: clusters copy the vertices
    // they share, so a mesh whose triangles mostly survive is cheaper uncut (and a mesh whose
    // triangle order is spatially scattered, as CAD exports often are, gains little from cuts).
    if (kept.size() == cm.clusters.size() || !(clusterCost < frontEndCost(mesh.vertexCount(), mesh.triangleCount()))) {
      out.push_back(d);
      continue;
    }
    const float* positions = cm.ownArrays ? cm.positions.data() : mesh.positions.data();
    const float* normals = cm.ownArrays ? (cm.normals.empty() ? nullptr : cm.normals.data()) : d.normals;
    const float* uvs = cm.ownArrays ? (cm.uvs.empty() ? nullptr : cm.uvs.data()) : d.uvs;
    const uint32_t* indices = cm.ownArrays ? cm.indices.data() : mesh.indices.data();
    for (uint32_t k : kept) {
      const Cluster& c = cm.clusters[k];
      raster::DrawItem& cd = out.emplace_back(d);
      cd.positions = positions + 3 * size_t(c.firstVertex);
      cd.normals = normals ? normals + 3 * size_t(c.firstVertex) : nullptr;
      cd.uvs = uvs ? uvs + 2 * size_t(c.firstVertex) : nullptr;
      cd.indices = indices + c.firstIndex;
      cd.vertexCount = c.vertexCount;
      cd.triangleCount = c.triangleCount;
      cd.firstPrimitiveId = inst.firstPrimitiveId + c.firstTriangle;
      cd.boundsCentre = c.sphereCentre;
      cd.boundsRadius = c.sphereRadius;
    }
  }
}

raster::Lights SceneDraws::lights(const ViewSpec& view) const {
  const SceneLights& l = mScene->lights;
  raster::Lights out;
  out.ambient = Vec3f(l.ambient);
  Vec3d dir = l.directionalTowardsLight;
  const double len = glm::length(dir);
  dir = len > 0 ? dir / len : Vec3d(0, 1, 0);
  out.directional.towardsLight = Vec3f(transformVector(view.eyeFromRoom, dir));
  out.directional.colour = Vec3f(l.directionalColour);
  out.point.position = Vec3f(transformPoint(view.eyeFromRoom, l.pointPosition));
  out.point.colour = Vec3f(l.pointColour);
  return out;
}

raster::View rasterView(const ViewSpec& view, int width, int height, const raster::Lights& lights,
                        const Vec4f& clearColour) {
  raster::View v;
  v.clipFromEye = Mat4f(view.clipFromEye);
  v.width = width;
  v.height = height;
  v.lights = lights;
  v.clearColour = clearColour;
  return v;
}

}  // namespace cavern
