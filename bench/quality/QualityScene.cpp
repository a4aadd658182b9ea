// The quality benchmark's scene, built by hand around an optional glTF box.
#include "QualityScene.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "cavern/scene/GltfLoader.h"

namespace cavern::bench {

namespace {

constexpr double DEG = std::numbers::pi / 180.0;

void pushVertex(Mesh& m, const Vec3d& p, const Vec3d& n) {
  for (int k = 0; k < 3; ++k) {
    m.positions.push_back(static_cast<float>(p[k]));
    m.normals.push_back(static_cast<float>(n[k]));
  }
  m.bounds.extend(p);
}

// The unit cube [-0.5, 0.5]^3 with flat normals, counter-clockwise seen from outside.
Mesh unitCube() {
  Mesh m;
  m.name = "unitCube";
  // (normal, u, v) with u x v = normal: corners normal/2 +- u/2 +- v/2 in the order (-,-) (+,-)
  // (+,+) (-,+) are counter-clockwise seen from outside.
  const Vec3d faces[6][3] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                             {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                             {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  for (const auto& f : faces) {
    const uint32_t base = m.vertexCount();
    const double corners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    for (const auto& c : corners) pushVertex(m, 0.5 * f[0] + c[0] * f[1] + c[1] * f[2], f[0]);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

// A square grid on the plane y = groundY, x in [x0, x1], z in [z0, z1]; uv = (x, z) / repeatM.
Mesh groundGrid(double x0, double x1, double z0, double z1, double groundY, int nx, int nz, double repeatM) {
  Mesh m;
  m.name = "ground";
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (x1 - x0) * i / nx, z = z0 + (z1 - z0) * j / nz;
      pushVertex(m, Vec3d(x, groundY, z), Vec3d(0, 1, 0));
      m.uvs.push_back(static_cast<float>(x / repeatM));
      m.uvs.push_back(static_cast<float>(z / repeatM));
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      // With x1 > x0 and z1 > z0, (p00, p01, p10) and (p10, p01, p11) face +y.
      const uint32_t p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1), p11 = at(i + 1, j + 1);
      m.indices.insert(m.indices.end(), {p00, p01, p10, p10, p01, p11});
    }
  return m;
}

// size x size linear-light RGBA checker with square x square texel squares.
Texture checker(int size, int square, const Vec3f& light, const Vec3f& dark) {
  Texture t;
  t.name = "checker";
  t.width = t.height = size;
  t.texels.resize(static_cast<size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const Vec3f c = ((x / square + y / square) % 2 == 0) ? light : dark;
      float* p = &t.texels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 1.0f;
    }
  t.filter = Texture::Filter::Trilinear;  // mips are built by TextureViews
  return t;
}

void addInstance(Scene& s, int mesh, const Mat4d& roomFromModel) {
  uint32_t first = 0;
  for (const Instance& i : s.instances) first += s.meshes[i.mesh].triangleCount();
  Instance inst;
  inst.mesh = mesh;
  inst.roomFromModel = roomFromModel;
  inst.mirrored = glm::determinant(Mat3d(roomFromModel)) < 0.0;
  inst.firstPrimitiveId = first;
  inst.node = s.meshes[mesh].name;
  s.instances.push_back(inst);
}

}  // namespace

Scene makeQualityScene(const std::filesystem::path& boxGlb) {
  Scene s;
  const Vec3d boxCentre(-0.55, -0.35, -2.3);
  if (std::filesystem::exists(boxGlb)) {
    Placement placement;
    placement.boxSize = 0.6;
    placement.boxCentre = boxCentre;
    s = loadGltf(boxGlb, placement);
    const Mat4d turn = glm::translate(Mat4d(1.0), boxCentre) * glm::rotate(Mat4d(1.0), 20 * DEG, Vec3d(1, 0, 0)) *
                       glm::rotate(Mat4d(1.0), 35 * DEG, Vec3d(0, 1, 0)) * glm::translate(Mat4d(1.0), -boxCentre);
    for (Instance& i : s.instances) i.roomFromModel = turn * i.roomFromModel;
  } else {
    s.notes.push_back("box " + boxGlb.string() + " not found: scene without it");
  }
  s.source = "quality scene (" + boxGlb.filename().string() + " + checker ground + bars)";

  // Ground: 1024^2 checker, 8-texel squares, repeated every 2 m.
  const int groundTexture = static_cast<int>(s.textures.size());
  s.textures.push_back(checker(1024, 8, Vec3f(0.8f, 0.8f, 0.75f), Vec3f(0.03f, 0.03f, 0.05f)));
  SceneMaterial groundMaterial;
  groundMaterial.name = "ground";
  groundMaterial.baseColourTexture = groundTexture;
  groundMaterial.specular = 0.05f;
  const int groundMaterialIndex = static_cast<int>(s.materials.size());
  s.materials.push_back(groundMaterial);
  Mesh ground = groundGrid(-100.0, 100.0, -201.0, -1.5, -1.0, 16, 64, 2.0);
  ground.material = groundMaterialIndex;
  s.meshes.push_back(std::move(ground));
  addInstance(s, static_cast<int>(s.meshes.size()) - 1, Mat4d(1.0));

  // Bars: a fan of thin boxes through (0.45, 0.15, -1.5), each turned 25 degrees about y so it
  // pierces the wall plane, offset 4 cm in depth from the previous one.
  const double anglesDeg[] = {2, 10, 30, 60, 88, 120, 178};
  const Vec3f colours[] = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.7f, 0.2f}, {0.1f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.1f},
                           {0.8f, 0.2f, 0.8f}, {0.1f, 0.8f, 0.8f}, {0.95f, 0.95f, 0.95f}};
  for (int k = 0; k < 7; ++k) {
    SceneMaterial m;
    m.name = "bar" + std::to_string(k);
    m.baseColour = Vec4f(colours[k], 1.0f);
    s.materials.push_back(m);
    // One mesh per bar so each has its own material (meshes are cheap: 12 triangles).
    Mesh bar = unitCube();
    bar.name = m.name;
    bar.material = static_cast<int>(s.materials.size()) - 1;
    s.meshes.push_back(std::move(bar));
    const Mat4d roomFromBar = glm::translate(Mat4d(1.0), Vec3d(0.45, 0.15, -1.5 - 0.04 * k)) *
                              glm::rotate(Mat4d(1.0), 25 * DEG, Vec3d(0, 1, 0)) *
                              glm::rotate(Mat4d(1.0), anglesDeg[k] * DEG, Vec3d(0, 0, 1)) *
                              glm::scale(Mat4d(1.0), Vec3d(2.0, 0.03, 0.03));
    addInstance(s, static_cast<int>(s.meshes.size()) - 1, roomFromBar);
  }
  return s;
}

}  // namespace cavern::bench
