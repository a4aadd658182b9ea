// Triangle strips and fans longer than a quad, converted in the order glTF 2.0 section 3.7.2.1
// gives, and points/lines primitives skipped beside triangles with a note.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>

#include "cavern/scene/GltfLoader.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

using Json = nlohmann::json;

// Seven vertices with distinct positions along a zigzag in the xy plane.
const std::vector<float> ZIGZAG = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0, 3, 0, 0};

std::filesystem::path writeModes(const test::TempDir& dir, const std::string& name, int mode, bool withLines) {
  const std::string bin = test::floatBytes(ZIGZAG);
  Json prims = Json::array();
  if (withLines) prims.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 1}});
  prims.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", mode}});
  Json doc = {{"asset", {{"version", "2.0"}}},
              {"scene", 0},
              {"scenes", Json::array({Json{{"nodes", Json::array({0})}}})},
              {"nodes", Json::array({Json{{"mesh", 0}}})},
              {"meshes", Json::array({Json{{"primitives", prims}}})},
              {"accessors", Json::array({Json{{"bufferView", 0}, {"componentType", 5126}, {"count", 7}, {"type", "VEC3"}}})},
              {"bufferViews", Json::array({Json{{"buffer", 0}, {"byteLength", bin.size()}}})},
              {"buffers", Json::array({Json{{"byteLength", bin.size()},
                                            {"uri", "data:application/octet-stream;base64," + test::base64(bin)}}})}};
  return dir.write(name, doc.dump());
}

// The corners of triangle t as file vertex numbers, recovered from positions (all distinct).
std::array<int, 3> corners(const Mesh& m, uint32_t t) {
  std::array<int, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const uint32_t v = m.indices[t * 3 + c];
    out[c] = -1;
    for (int k = 0; k < 7; ++k)
      if (m.positions[v * 3] == ZIGZAG[k * 3] && m.positions[v * 3 + 1] == ZIGZAG[k * 3 + 1]) out[c] = k;
  }
  return out;
}

TEST(GltfModes, StripsFollowTheSpecOrder) {
  test::TempDir dir;
  Placement p;
  p.asAuthored = true;
  const Scene s = loadGltf(writeModes(dir, "strip.gltf", 5, false), p);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.triangleCount(), 5u);
  for (uint32_t i = 0; i < 5; ++i) {
    const std::array<int, 3> want = {int(i), int(i + 1 + i % 2), int(i + 2 - i % 2)};
    EXPECT_EQ(corners(m, i), want) << "triangle " << i;
  }
}

TEST(GltfModes, FansFollowTheSpecOrder) {
  test::TempDir dir;
  Placement p;
  p.asAuthored = true;
  const Scene s = loadGltf(writeModes(dir, "fan.gltf", 6, false), p);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.triangleCount(), 5u);
  for (uint32_t i = 0; i < 5; ++i) {
    const std::array<int, 3> want = {int(i + 1), int(i + 2), 0};
    EXPECT_EQ(corners(m, i), want) << "triangle " << i;
  }
}

TEST(GltfModes, LinesBesideTrianglesAreSkippedWithANote) {
  test::TempDir dir;
  const Scene s = loadGltf(writeModes(dir, "mixed.gltf", 5, true), Placement{});
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.primitiveCount(), 5u);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("meshes[0].primitives[0]: LINES skipped"), std::string::npos) << s.notes[0];
}

}  // namespace
}  // namespace cavern
