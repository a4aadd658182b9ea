// glTF loading of the assimp sample files: the three BoxTextured forms, textures against an
// independent OpenImageIO decode, 2CylinderEngine's triangle counts and id numbering,
// strip/fan conversion, normal repair.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "cavern/base/Error.h"
#include "cavern/scene/GltfLoader.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

using test::assimpGltf;

Placement asAuthored() {
  Placement p;
  p.asAuthored = true;
  return p;
}

// The test's own sRGB decode (IEC 61966-2-1), in long double.
double srgbDecode(double c) {
  const long double x = c;
  return static_cast<double>(x <= 0.04045L ? x / 12.92L : std::pow((x + 0.055L) / 1.055L, 2.4L));
}

// The JSON chunk of a GLB, parsed independently of the loader.
nlohmann::json glbJson(const std::filesystem::path& file) {
  const std::string bytes = test::readBytes(file);
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

TEST(GltfLoader, BoxTexturedHasTheSameGeometryInAllThreeForms) {
  const Scene gltf = loadGltf(assimpGltf("BoxTextured-glTF/BoxTextured.gltf"), asAuthored());
  const Scene glb = loadGltf(assimpGltf("BoxTextured-glTF-Binary/BoxTextured.glb"), asAuthored());
  const Scene embedded = loadGltf(assimpGltf("BoxTextured-glTF-Embedded/BoxTextured.gltf"), asAuthored());
  for (const Scene* s : {&gltf, &glb, &embedded}) {
    SCOPED_TRACE(s->source);
    ASSERT_EQ(s->meshes.size(), 1u);
    ASSERT_EQ(s->instances.size(), 1u);
    EXPECT_EQ(s->meshes[0].vertexCount(), 24u);
    EXPECT_EQ(s->meshes[0].triangleCount(), 12u);
    EXPECT_EQ(s->primitiveCount(), 12u);
    EXPECT_EQ(s->meshes[0].uvs.size(), 48u);
    EXPECT_NE(s->source.find("BoxTextured"), std::string::npos);
    // A cube of edge 1 centred at the origin; the file's root node turns +z up into +y.
    const Aabb box = test::roomVertexBounds(*s);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(box.lower[k], -0.5, 1e-6);
      EXPECT_NEAR(box.upper[k], 0.5, 1e-6);
    }
    ASSERT_EQ(s->materials.size(), 1u);
    ASSERT_EQ(s->materials[0].baseColourTexture, 0);
    ASSERT_EQ(s->textures.size(), 1u);
    EXPECT_EQ(s->textures[0].width, 211);
    EXPECT_EQ(s->textures[0].height, 211);
    EXPECT_EQ(s->textures[0].texels.size(), 211u * 211u * 4u);
  }
  EXPECT_EQ(gltf.meshes[0].positions, glb.meshes[0].positions);
  EXPECT_EQ(gltf.meshes[0].positions, embedded.meshes[0].positions);
  EXPECT_EQ(gltf.meshes[0].indices, glb.meshes[0].indices);
  EXPECT_EQ(gltf.meshes[0].indices, embedded.meshes[0].indices);
  EXPECT_EQ(gltf.meshes[0].uvs, glb.meshes[0].uvs);
  EXPECT_EQ(gltf.textures[0].texels, glb.textures[0].texels);
  EXPECT_EQ(gltf.textures[0].texels, embedded.textures[0].texels);
  // Sampler wraps: the .gltf asks for MIRRORED_REPEAT / CLAMP_TO_EDGE, the others REPEAT.
  EXPECT_EQ(gltf.textures[0].wrapS, Texture::Wrap::MirroredRepeat);
  EXPECT_EQ(gltf.textures[0].wrapT, Texture::Wrap::ClampToEdge);
  EXPECT_TRUE(gltf.textures[0].repeatS);  // the legacy flags follow
  EXPECT_FALSE(gltf.textures[0].repeatT);
  EXPECT_TRUE(glb.textures[0].repeatS && glb.textures[0].repeatT);
  EXPECT_TRUE(embedded.textures[0].repeatS && embedded.textures[0].repeatT);
  // minFilter NEAREST_MIPMAP_LINEAR: trilinear, with the chain 211 -> 105 -> ... -> 1 built.
  EXPECT_EQ(gltf.textures[0].filter, Texture::Filter::Trilinear);
  ASSERT_EQ(gltf.textures[0].mips.size(), 7u);
  EXPECT_EQ(gltf.textures[0].mips[0].width, 105);
  EXPECT_EQ(gltf.textures[0].mips[6].width, 1);
}

TEST(GltfLoader, BaseColourTextureMatchesAnIndependentDecode) {
  const std::filesystem::path png = assimpGltf("BoxTextured-glTF/CesiumLogoFlat.png");
  OIIO::ImageBuf reference(png.string());
  ASSERT_TRUE(reference.read(0, 0, true, OIIO::TypeDesc::UINT8)) << reference.geterror();
  const OIIO::ImageSpec& spec = reference.spec();
  const Scene s = loadGltf(assimpGltf("BoxTextured-glTF/BoxTextured.gltf"), asAuthored());
  const Texture& t = s.textures.at(0);
  ASSERT_EQ(t.width, spec.width);
  ASSERT_EQ(t.height, spec.height);
  int checked = 0;
  double maxError = 0;
  for (int y = 0; y < spec.height; y += 7)
    for (int x = 0; x < spec.width; x += 5) {
      float ref[4] = {0, 0, 0, 1};
      reference.getpixel(x, y, ref, std::min(spec.nchannels, 4));
      // OIIO gives the 8-bit code / 255; decode sRGB colour, keep alpha linear.
      for (int c = 0; c < 4; ++c) {
        const double expected = c < 3 ? srgbDecode(ref[c]) : (spec.nchannels == 4 ? ref[3] : 1.0);
        const double got = t.texels[(size_t(y) * size_t(t.width) + size_t(x)) * 4 + size_t(c)];
        maxError = std::max(maxError, std::abs(got - expected));
      }
      ++checked;
    }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(maxError, 1e-6);
  // The logo has dark and bright texels (so the comparison is not of a flat image).
  float lo = 1, hi = 0;
  for (size_t i = 0; i < t.texels.size(); ++i) {
    if (i % 4 == 3) continue;
    lo = std::min(lo, t.texels[i]);
    hi = std::max(hi, t.texels[i]);
  }
  EXPECT_GT(hi - lo, 0.5f);
}

// Triangles in the file (each mesh once) and drawn (every node that instances a mesh), counted
// from the JSON without the loader.
struct TriangleCounts {
  uint64_t inFile = 0;
  uint64_t drawn = 0;
};

TriangleCounts countTriangles(const nlohmann::json& j) {
  std::vector<uint64_t> perMesh;
  TriangleCounts counts;
  for (const auto& mesh : j["meshes"]) {
    uint64_t n = 0;
    for (const auto& prim : mesh["primitives"]) {
      EXPECT_EQ(prim.value("mode", 4), 4);
      n += j["accessors"][prim["indices"].get<size_t>()]["count"].get<uint64_t>() / 3;
    }
    perMesh.push_back(n);
    counts.inFile += n;
  }
  std::function<void(size_t)> visit = [&](size_t node) {
    const auto& n = j["nodes"][node];
    if (n.contains("mesh")) counts.drawn += perMesh[n["mesh"].get<size_t>()];
    if (n.contains("children"))
      for (const auto& c : n["children"]) visit(c.get<size_t>());
  };
  for (const auto& root : j["scenes"][j.value("scene", 0)]["nodes"]) visit(root.get<size_t>());
  return counts;
}

TEST(GltfLoader, TwoCylinderEngineTriangleCountsAndIds) {
  const std::filesystem::path file = assimpGltf("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  const TriangleCounts counts = countTriangles(glbJson(file));
  EXPECT_EQ(counts.inFile, 75730u);
  EXPECT_EQ(counts.drawn, 121496u);
  const Scene s = loadGltf(file, Placement{});
  uint64_t meshTriangles = 0;
  for (const Mesh& m : s.meshes) meshTriangles += m.triangleCount();
  EXPECT_EQ(meshTriangles, counts.inFile);  // every primitive built once, however often drawn
  EXPECT_EQ(s.primitiveCount(), counts.drawn);
  EXPECT_EQ(s.primitiveCount(), 121496u);
  // firstPrimitiveId: cumulative in instance order, starting at 0.
  uint64_t next = 0;
  for (const Instance& inst : s.instances) {
    EXPECT_EQ(inst.firstPrimitiveId, next) << inst.node;
    next += s.meshes.at(static_cast<size_t>(inst.mesh)).triangleCount();
  }
  EXPECT_EQ(next, s.primitiveCount());
  for (const Mesh& m : s.meshes) {
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    for (size_t v = 0; v < m.normals.size(); v += 3) {
      const double len = std::hypot(m.normals[v], m.normals[v + 1], m.normals[v + 2]);
      ASSERT_NEAR(len, 1.0, 1e-5);
    }
  }
}

// The Khronos asset generator's primitive-mode models draw one 1 x 1 square facing +z whatever
// the mode (strip, fan, list; with and without indices of each size). Points and lines draw nothing.
TEST(GltfLoader, StripsAndFansBecomeTheSameFrontFacingSquare) {
  for (int model : {4, 5, 6, 11, 12, 13, 14, 15}) {
    char name[128];
    std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", model);
    SCOPED_TRACE(name);
    const Scene s = loadGltf(assimpGltf(name), asAuthored());
    ASSERT_EQ(s.primitiveCount(), 2u);
    long double area = 0;
    const Instance& inst = s.instances.at(0);
    const Mesh& m = s.meshes.at(static_cast<size_t>(inst.mesh));
    for (uint32_t t = 0; t < m.triangleCount(); ++t) {
      const Vec3d a = test::roomVertex(s, inst, m.indices[t * 3]);
      const Vec3d b = test::roomVertex(s, inst, m.indices[t * 3 + 1]);
      const Vec3d c = test::roomVertex(s, inst, m.indices[t * 3 + 2]);
      // z of the cross product: twice the signed area seen from +z.
      const long double cz = (static_cast<long double>(b.x) - a.x) * (static_cast<long double>(c.y) - a.y) -
                             (static_cast<long double>(b.y) - a.y) * (static_cast<long double>(c.x) - a.x);
      EXPECT_GT(cz, 0) << "triangle " << t << " faces away";
      area += cz / 2;
    }
    EXPECT_NEAR(static_cast<double>(area), 1.0, 1e-6);
    // No NORMAL in these files: flat normals, all +z.
    for (size_t v = 0; v < m.normals.size(); v += 3) {
      EXPECT_FLOAT_EQ(m.normals[v + 2], 1.0f);
      EXPECT_FLOAT_EQ(m.normals[v], 0.0f);
    }
  }
  for (int model : {0, 1, 2, 3, 7, 8, 9, 10}) {
    char name[128];
    std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", model);
    EXPECT_THROW(loadGltf(assimpGltf(name), Placement{}), InputError) << name << ": only points or lines";
  }
}

TEST(GltfLoader, BadNormalsAreRepairedNotFatal) {
  const Scene s = loadGltf(assimpGltf("BoxBadNormals-glTF-Binary/BoxBadNormals.glb"), asAuthored());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.triangleCount(), 12u);
  // Each corner's normal now agrees with its triangle's face normal (the box's faces are flat).
  for (uint32_t t = 0; t < m.triangleCount(); ++t) {
    Vec3d p[3];
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.indices[t * 3 + c];
      p[c] = Vec3d(m.positions[v * 3], m.positions[v * 3 + 1], m.positions[v * 3 + 2]);
    }
    const Vec3d face = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.indices[t * 3 + c];
      const Vec3d n(m.normals[v * 3], m.normals[v * 3 + 1], m.normals[v * 3 + 2]);
      EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
      EXPECT_GT(glm::dot(n, face), 0.999) << "triangle " << t;
    }
  }
  EXPECT_FALSE(s.notes.empty());  // the repair is reported
}

}  // namespace
}  // namespace cavern
