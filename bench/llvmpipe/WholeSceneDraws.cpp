// Whole-instance draw lists with double-precision placement (the GL side of llvmpipe_compare).
#include "WholeSceneDraws.h"

namespace cavern::bench {

namespace {

raster::Material material(const Scene& scene, int index) {
  raster::Material r;  // the default material (glTF: white, single-sided) when index is invalid
  if (index < 0 || index >= static_cast<int>(scene.materials.size())) return r;
  const SceneMaterial& m = scene.materials[size_t(index)];
  r.baseColour = m.baseColour;
  r.specular = m.specular;
  r.shininess = m.shininess;
  r.doubleSided = m.doubleSided;
  r.unlit = m.unlit;
  return r;
}

}  // namespace

void wholeSceneDraws(const Scene& scene, const ViewSpec& view, std::vector<raster::DrawItem>& out) {
  out.clear();
  out.reserve(scene.instances.size());
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    if (mesh.indices.empty()) continue;
    raster::DrawItem d;
    d.positions = mesh.positions.data();
    d.normals = mesh.normals.empty() ? nullptr : mesh.normals.data();
    d.uvs = mesh.uvs.empty() ? nullptr : mesh.uvs.data();
    d.indices = mesh.indices.data();
    d.vertexCount = mesh.vertexCount();
    d.triangleCount = mesh.triangleCount();
    d.firstPrimitiveId = inst.firstPrimitiveId;
    const Mat4d eyeFromModel = view.eyeFromRoom * inst.roomFromModel;  // the eye subtracted in double
    d.eyeFromModel = Mat4f(eyeFromModel);
    d.clipFromModel = Mat4f(view.clipFromEye * eyeFromModel);
    const Mat3d linear(eyeFromModel);
    d.eyeNormalFromModel = Mat3f(glm::transpose(glm::inverse(linear)));
    d.mirrored = glm::determinant(linear) < 0.0;
    if (!mesh.bounds.empty()) {
      const Sphere sphere = boundingSphere(mesh.bounds);
      d.boundsCentre = Vec3f(sphere.centre);
      d.boundsRadius = static_cast<float>(sphere.radius);
    }
    d.material = material(scene, mesh.material);
    out.push_back(d);
  }
}

}  // namespace cavern::bench
