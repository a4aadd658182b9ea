// Per-view draw lists: instance placement composed with eyeFromRoom in double, then rounded.
#include "cavern/frame/SceneDraws.h"

#include <cmath>

namespace cavern {

SceneDraws::SceneDraws(const Scene& scene) : mScene(&scene), mTextures(scene) {
  const std::vector<raster::TextureView>& textures = mTextures.views();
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

void SceneDraws::build(const ViewSpec& view, std::vector<raster::DrawItem>& out) const {
  out.clear();
  const Scene& s = *mScene;
  out.reserve(s.instances.size());
  for (const Instance& inst : s.instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(s.meshes.size())) continue;
    const Mesh& mesh = s.meshes[inst.mesh];
    if (mesh.indices.empty()) continue;
    raster::DrawItem d;
    d.positions = mesh.positions.data();
    d.normals = mesh.normals.empty() ? nullptr : mesh.normals.data();
    d.uvs = mesh.uvs.empty() ? nullptr : mesh.uvs.data();
    d.indices = mesh.indices.data();
    d.vertexCount = mesh.vertexCount();
    d.triangleCount = mesh.triangleCount();
    d.firstPrimitiveId = inst.firstPrimitiveId;
    // Double-precision composition: the eye is subtracted (inside eyeFromRoom) before rounding.
    const Mat4d eyeFromModel = view.eyeFromRoom * inst.roomFromModel;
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
    const int mi = (mesh.material >= 0 && mesh.material < static_cast<int>(s.materials.size()))
                       ? mesh.material
                       : static_cast<int>(mMaterials.size()) - 1;
    d.material = mMaterials[mi];
    out.push_back(d);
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
