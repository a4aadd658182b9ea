// Shared helpers for the scene tests (paths, temporary files, base64, room-space vertices).
#include "scene_test_support.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cavern::test {

std::filesystem::path assimpGltf(const std::string& relative) {
  return std::filesystem::path("/usr/share/assimp/models/glTF2") / relative;
}

std::filesystem::path sceneData(const std::string& relative) {
  return std::filesystem::path(CAVERN_SOURCE_DIR) / "tests/data/scene" / relative;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  mPath = std::filesystem::temp_directory_path() /
          ("cavern_scene_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(mPath);
  std::filesystem::create_directories(mPath);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(mPath, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& bytes) const {
  const std::filesystem::path p = mPath / name;
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* ALPHABET = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8) | uint8_t(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += ALPHABET[(v >> (6 * k)) & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    out += ALPHABET[(v >> 18) & 63];
    out += ALPHABET[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8);
    out += ALPHABET[(v >> 18) & 63];
    out += ALPHABET[(v >> 12) & 63];
    out += ALPHABET[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string floatBytes(const std::vector<float>& values) {
  std::string out;
  for (float f : values) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int k = 0; k < 4; ++k) out += static_cast<char>((u >> (8 * k)) & 0xFF);
  }
  return out;
}

std::string u16Bytes(const std::vector<uint16_t>& values) {
  std::string out;
  for (uint16_t v : values) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>(v >> 8);
  }
  return out;
}

Vec3d roomVertex(const Scene& scene, const Instance& inst, uint32_t v) {
  const Mesh& m = scene.meshes.at(static_cast<size_t>(inst.mesh));
  const Vec3d p(m.positions.at(size_t{v} * 3), m.positions.at(size_t{v} * 3 + 1), m.positions.at(size_t{v} * 3 + 2));
  return transformPoint(inst.roomFromModel, p);
}

Aabb instanceRoomBounds(const Scene& scene, const Instance& inst) {
  Aabb box;
  const Mesh& m = scene.meshes.at(static_cast<size_t>(inst.mesh));
  for (uint32_t v = 0; v < m.vertexCount(); ++v) box.extend(roomVertex(scene, inst, v));
  return box;
}

Aabb roomVertexBounds(const Scene& scene) {
  Aabb box;
  for (const Instance& inst : scene.instances) box.extend(instanceRoomBounds(scene, inst));
  return box;
}

const Instance& instanceNamed(const Scene& scene, const std::string& node) {
  for (const Instance& inst : scene.instances)
    if (inst.node == node) return inst;
  ADD_FAILURE() << "no instance named " << node;
  static const Instance NONE;
  return NONE;
}

}  // namespace cavern::test
