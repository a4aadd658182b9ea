// Invalid glTF input: every broken assimp sample and a set of hand-made faults must give an
// InputError that names the file and the element, never a crash; mutated files likewise.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

#include "cavern/base/Error.h"
#include "cavern/scene/GltfLoader.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

using Json = nlohmann::json;
using test::assimpGltf;

// Loads `file` expecting an InputError whose file is `file`, whose path contains `path` and
// whose problem contains `problem`; returns the error's message.
std::string expectInputError(const std::filesystem::path& file, const std::string& path, const std::string& problem) {
  try {
    const Scene s = loadGltf(file, Placement{});
    ADD_FAILURE() << file << " loaded (" << s.primitiveCount() << " triangles) but should not";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(e.path().find(path), std::string::npos) << "path '" << e.path() << "' lacks '" << path << "'";
    EXPECT_NE(e.problem().find(problem), std::string::npos) << "problem '" << e.problem() << "' lacks '" << problem << "'";
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": not an InputError: " << e.what();
  }
  return {};
}

TEST(GltfInvalid, EveryBrokenAssimpSampleIsAnInputError) {
  struct Case {
    const char* file;
    const char* path;
    const char* problem;
  };
  const Case cases[] = {
      {"MissingBin/BoxTextured.gltf", "buffers[0].uri", "not found"},
      {"IndexOutOfRange/IndexOutOfRange.gltf", "meshes[0].primitives[0].indices", "index 255 out of range (24 vertices)"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "meshes[0].primitives[0].indices", "out of range (24 vertices)"},
      {"wrongTypes/badArray.gltf", "meshes[0].primitives", "must be an array"},
      {"wrongTypes/badExtension.gltf", "baseColorTexture.extensions.KHR_texture_transform", "must be an object"},
      {"wrongTypes/badNumber.gltf", "materials[0].normalTexture", ""},
      {"wrongTypes/badObject.gltf", "materials[0].pbrMetallicRoughness", "must be an object"},
      {"wrongTypes/badString.gltf", "scenes[0].name", "must be a string"},
      {"wrongTypes/badUint.gltf", "baseColorTexture.index", "non-negative integer"},
      {"IncorrectVertexArrays/Cube.gltf", "bufferViews[2]", "past the end of buffers[0]"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "meshes[0].primitives[0].attributes.POSITION", "not finite"},
      {"SchemaFailures/sceneWrongType.gltf", "scene", "must be an index"},
      {"RecursiveNodes/RecursiveNodes.gltf", "nodes[1].children", "cycle"},
      {"TestNoRootNode/NoScene.gltf", "scene", "out of range (0 scenes)"},
      {"TestNoRootNode/SceneWithoutNodes.gltf", "scenes[0]", "nothing to draw"},
      {"draco/2CylinderEngine.gltf", "extensionsRequired[0]", "KHR_draco_mesh_compression"},
      {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "extensionsRequired[0]", "KHR_technique_webgl"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    expectInputError(assimpGltf(c.file), c.path, c.problem);
  }
}

// One triangle (0,0,0) (1,0,0) (0,1,0) with UNSIGNED_SHORT indices in an embedded buffer, plus
// spare bytes the cases below point at: bytes [44, 48) hold the sparse index 2, [48, 60) the
// sparse value (0, 0, 7), [60, 64) the sparse index 9.
const std::string BIN = test::floatBytes({0, 0, 0, 1, 0, 0, 0, 1, 0}) + test::u16Bytes({0, 1, 2, 0}) +
                        test::u16Bytes({2, 0}) + test::floatBytes({0, 0, 7}) + test::u16Bytes({9, 0});

Json triangleDoc() {
  Json prim = {{"attributes", {{"POSITION", 0}}}, {"indices", 1}};
  Json doc = Json::object();
  doc["asset"] = {{"version", "2.0"}};
  doc["scene"] = 0;
  doc["scenes"] = Json::array({Json{{"nodes", Json::array({0})}}});
  doc["nodes"] = Json::array({Json{{"mesh", 0}, {"name", "tri"}}});
  doc["meshes"] = Json::array({Json{{"primitives", Json::array({prim})}}});
  doc["accessors"] = Json::array({Json{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                  Json{{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}});
  doc["bufferViews"] = Json::array({Json{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                    Json{{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 8}},
                                    Json{{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 4}},
                                    Json{{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 12}},
                                    Json{{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 4}}});
  doc["buffers"] = Json::array({Json{{"byteLength", BIN.size()},
                                     {"uri", "data:application/octet-stream;base64," + test::base64(BIN)}}});
  return doc;
}

TEST(GltfInvalid, TheHandMadeTriangleIsValid) {
  test::TempDir dir;
  const Scene s = loadGltf(dir.write("tri.gltf", triangleDoc().dump()), Placement{});
  EXPECT_EQ(s.primitiveCount(), 1u);
  EXPECT_TRUE(s.notes.empty());
}

TEST(GltfInvalid, SparseAccessorsSubstituteValues) {
  test::TempDir dir;
  Json doc = triangleDoc();
  doc["accessors"][0]["sparse"] = {{"count", 1},
                                   {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                   {"values", {{"bufferView", 3}}}};
  Placement p;
  p.asAuthored = true;
  const Scene s = loadGltf(dir.write("sparse.gltf", doc.dump()), p);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.vertexCount(), 3u);
  EXPECT_EQ(m.positions[6], 0.0f);
  EXPECT_EQ(m.positions[7], 0.0f);
  EXPECT_EQ(m.positions[8], 7.0f);  // vertex 2 replaced by the sparse value
  EXPECT_EQ(m.positions[3], 1.0f);  // vertex 1 untouched
}

TEST(GltfInvalid, HandMadeFaultsNameTheElement) {
  struct Case {
    const char* name;
    std::function<void(Json&)> mutate;
    const char* path;
    const char* problem;
  };
  const Case cases[] = {
      {"positionVec2", [](Json& d) { d["accessors"][0]["type"] = "VEC2"; },
       "meshes[0].primitives[0].attributes.POSITION", "POSITION must be VEC3 FLOAT"},
      {"positionShorts", [](Json& d) { d["accessors"][0]["componentType"] = 5122; },
       "meshes[0].primitives[0].attributes.POSITION", "VEC3 SHORT"},
      {"indicesAreFloats", [](Json& d) { d["meshes"][0]["primitives"][0]["indices"] = 0; },
       "meshes[0].primitives[0].indices", "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
      {"indexOutOfRange", [](Json& d) {
         // Indices 9, 0 (bytes 60..64) as a 2-index strip: the index is checked before the strip
         // turns out to draw nothing.
         d["bufferViews"][1] = {{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 4}};
         d["accessors"][1]["count"] = 2;
         d["meshes"][0]["primitives"][0]["mode"] = 5;
       }, "meshes[0].primitives[0].indices", "index 9 out of range (3 vertices) at element 0"},
      {"countNotMultipleOf3", [](Json& d) { d["accessors"][1]["count"] = 2; },
       "meshes[0].primitives[0].indices", "not a multiple of 3"},
      {"matrixAndTrs", [](Json& d) {
         d["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
         d["nodes"][0]["translation"] = {1, 2, 3};
       }, "nodes[0]", "both a matrix and"},
      {"matrixTooShort", [](Json& d) { d["nodes"][0]["matrix"] = {1, 0, 0, 0}; }, "nodes[0].matrix", "16 numbers"},
      {"dataUriShorterThanByteLength", [](Json& d) { d["buffers"][0]["byteLength"] = 68; },
       "buffers[0].uri", "holds 64 bytes but byteLength is 68"},
      {"dataUriNotBase64", [](Json& d) { d["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@@@"; },
       "buffers[0].uri", "base64"},
      {"accessorPastItsView", [](Json& d) { d["accessors"][0]["count"] = 4; }, "accessors[0]", "bufferViews[0] has 36"},
      {"viewPastItsBuffer", [](Json& d) { d["bufferViews"][4]["byteLength"] = 8; }, "bufferViews[4]", "past the end"},
      {"attributeIndexMissing", [](Json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 7; },
       "meshes[0].primitives[0].attributes.NORMAL", "index 7 out of range (2 accessors)"},
      {"nodeIsItsOwnChild", [](Json& d) { d["nodes"][0]["children"] = {0}; }, "nodes[0].children", "cycle"},
      {"nodeWithTwoParents", [](Json& d) {
         d["nodes"] = Json::array({Json{{"children", {2}}}, Json{{"children", {2}}}, Json{{"mesh", 0}}});
         d["scenes"][0]["nodes"] = {0, 1};
       }, "nodes[2]", "two parents"},
      {"rootListedTwice", [](Json& d) { d["scenes"][0]["nodes"] = {0, 0}; }, "scenes[0].nodes[1]", "listed twice"},
      {"zeroQuaternion", [](Json& d) { d["nodes"][0]["rotation"] = {0, 0, 0, 0}; }, "nodes[0].rotation", "not a rotation"},
      {"glTF1", [](Json& d) { d["asset"]["version"] = "1.0"; }, "asset.version", "glTF 1.0 is not supported"},
      {"noAsset", [](Json& d) { d.erase("asset"); }, "asset", "required"},
      {"unsupportedRequiredExtension", [](Json& d) {
         d["extensionsUsed"] = {"EXT_meshopt_compression"};
         d["extensionsRequired"] = {"EXT_meshopt_compression"};
       }, "extensionsRequired[0]", "EXT_meshopt_compression"},
      {"badMode", [](Json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; }, "meshes[0].primitives[0].mode", "one of"},
      {"negativeMesh", [](Json& d) { d["nodes"][0]["mesh"] = -1; }, "nodes[0].mesh", "non-negative"},
      {"sparseIndexOutOfRange", [](Json& d) {
         d["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 4}, {"componentType", 5123}}},
                                        {"values", {{"bufferView", 3}}}};
       }, "meshes[0].primitives[0].attributes.POSITION", "index 9 out of range (3 elements)"},
      {"remoteBuffer", [](Json& d) { d["buffers"][0]["uri"] = "https://example.org/tri.bin"; },
       "buffers[0].uri", "not a relative file reference"},
      {"missingBufferFile", [](Json& d) { d["buffers"][0]["uri"] = "tri%20data.bin"; }, "buffers[0].uri", "not found"},
      {"missingTextureImage", [](Json& d) {
         d["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
         d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
         d["meshes"][0]["primitives"][0]["material"] = 0;
         d["materials"] = Json::array({Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
         d["textures"] = Json::array({Json{{"source", 0}}});
         d["images"] = Json::array({Json{{"uri", "nothere.png"}}});
       }, "images[0].uri", "'nothere.png' not found"},
      {"undecodableTextureImage", [](Json& d) {
         d["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
         d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
         d["meshes"][0]["primitives"][0]["material"] = 0;
         d["materials"] = Json::array({Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
         d["textures"] = Json::array({Json{{"source", 0}}});
         d["images"] = Json::array({Json{{"uri", "data:image/png;base64,AAAAAAAAAAAA"}}});
       }, "images[0]", "cannot decode"},
      {"baseColourOutOfRange", [](Json& d) {
         d["meshes"][0]["primitives"][0]["material"] = 0;
         d["materials"] = Json::array({Json{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 2, 0, 1}}}}}});
       }, "materials[0].pbrMetallicRoughness.baseColorFactor[1]", "out of range"},
  };
  test::TempDir dir;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Json doc = triangleDoc();
    c.mutate(doc);
    expectInputError(dir.write(std::string(c.name) + ".gltf", doc.dump(1)), c.path, c.problem);
  }
}

TEST(GltfInvalid, JsonSyntaxErrorsGiveTheLine) {
  test::TempDir dir;
  const auto file = dir.write("syntax.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"scenes\": [ {\"nodes\": [0]} \n  \"nodes\": []\n}\n");
  try {
    loadGltf(file, Placement{});
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(e.problem().find("invalid JSON"), std::string::npos);
  }
  expectInputError(dir.write("overflow.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"translation\": [1e999, 0, 0]}]}"),
                   "", "number overflow");
  expectInputError(dir.write("array.gltf", "[1, 2, 3]"), "", "top level must be a JSON object");
}

TEST(GltfInvalid, BrokenFilesAndContainers) {
  test::TempDir dir;
  expectInputError(dir.path() / "absent.glb", "", "file not found");
  expectInputError(dir.write("empty.gltf", ""), "", "file is empty");
  const std::string glb = test::readBytes(assimpGltf("BoxTextured-glTF-Binary/BoxTextured.glb"));
  expectInputError(dir.write("half.glb", glb.substr(0, glb.size() / 2)), "GLB header", "truncated");
  expectInputError(dir.write("tiny.glb", glb.substr(0, 12)), "GLB header", "shorter than a GLB header");
  std::string v1 = glb;
  v1[4] = 1;
  expectInputError(dir.write("v1.glb", v1), "GLB header", "GLB version 1");
  std::string longJson = glb;
  longJson[14] = '\x7f';  // JSON chunk length far past the end
  expectInputError(dir.write("longjson.glb", longJson), "GLB header", "does not fit");
  // A buffer file of the wrong size.
  Json doc = triangleDoc();
  doc["buffers"][0]["uri"] = "tri.bin";
  dir.write("tri.bin", BIN.substr(0, 40));
  expectInputError(dir.write("shortbin.gltf", doc.dump()), "buffers[0].uri", "'tri.bin' has 40 bytes but byteLength is 64");
}

// Deterministic xorshift so the mutations are the same on every run.
struct Rng {
  uint64_t s;
  uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
};

void expectLoadsCleanlyOrInputError(const std::filesystem::path& file, int& loaded, int& refused) {
  try {
    const Scene s = loadGltf(file, Placement{});
    ++loaded;
    for (const Mesh& m : s.meshes) {
      for (float p : m.positions) ASSERT_TRUE(std::isfinite(p));
      for (float n : m.normals) ASSERT_TRUE(std::isfinite(n));
      for (float t : m.uvs) ASSERT_TRUE(std::isfinite(t));
      for (uint32_t i : m.indices) ASSERT_LT(i, m.vertexCount());
    }
    for (const Texture& t : s.textures) ASSERT_EQ(t.texels.size(), size_t(t.width) * size_t(t.height) * 4);
    for (const Instance& inst : s.instances) ASSERT_TRUE(isFinite(inst.roomFromModel));
  } catch (const InputError&) {
    ++refused;
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": " << typeid(e).name() << ": " << e.what();
  }
}

TEST(GltfInvalid, MutatedFilesLoadOrGiveInputErrors) {
  test::TempDir dir;
  Rng rng{0x9E3779B97F4A7C15ull};
  int loaded = 0, refused = 0;
  const std::string glb = test::readBytes(assimpGltf("BoxTextured-glTF-Binary/BoxTextured.glb"));
  for (int i = 0; i < 150; ++i) {
    std::string bytes = glb;
    if (i % 5 == 0) {
      bytes.resize(rng.next() % bytes.size());
    } else {
      const int flips = 1 + static_cast<int>(rng.next() % 4);
      for (int k = 0; k < flips; ++k) {
        // Mostly the headers and JSON (the first 2 KiB), sometimes the binary chunk.
        const size_t at = (rng.next() % 4 == 0) ? rng.next() % bytes.size() : rng.next() % std::min<size_t>(2048, bytes.size());
        bytes[at] = static_cast<char>(rng.next() & 0xFF);
      }
    }
    expectLoadsCleanlyOrInputError(dir.write("m" + std::to_string(i) + ".glb", bytes), loaded, refused);
  }
  const std::string gltf = test::readBytes(test::sceneData("hierarchy.gltf"));
  const char* tokens = "0123456789-.e,:[]{}\" ";
  for (int i = 0; i < 150; ++i) {
    std::string text = gltf;
    const int edits = 1 + static_cast<int>(rng.next() % 3);
    for (int k = 0; k < edits; ++k) {
      // Edit the JSON outside the base64 payload (the last buffer's URI).
      const size_t limit = text.find("data:");
      text[rng.next() % limit] = tokens[rng.next() % 22];
    }
    expectLoadsCleanlyOrInputError(dir.write("h" + std::to_string(i) + ".gltf", text), loaded, refused);
  }
  EXPECT_EQ(loaded + refused, 300);
  EXPECT_GT(refused, 0);
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace cavern
