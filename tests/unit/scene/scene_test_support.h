// Shared helpers for the scene tests: asset paths, temporary files, base64, room-space vertices.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cavern/scene/Scene.h"

namespace cavern::test {

// A file of the Debian assimp-testmodels package's glTF2 folder.
std::filesystem::path assimpGltf(const std::string& relative);
// A file of this repository's tests/data/scene folder.
std::filesystem::path sceneData(const std::string& relative);

// A fresh folder under the system temporary directory, removed with everything in it.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const noexcept { return mPath; }
  std::filesystem::path write(const std::string& name, const std::string& bytes) const;

private:
  std::filesystem::path mPath;
};

std::string readBytes(const std::filesystem::path& file);
std::string base64(const std::string& bytes);
// Little-endian bytes of floats / unsigned values.
std::string floatBytes(const std::vector<float>& values);
std::string u16Bytes(const std::vector<uint16_t>& values);

// Vertex v of an instance's mesh in the room frame, composed in double.
Vec3d roomVertex(const Scene& scene, const Instance& inst, uint32_t v);
// The exact box of every vertex of every instance in the room frame.
Aabb roomVertexBounds(const Scene& scene);
// The exact box of one instance's vertices in the room frame.
Aabb instanceRoomBounds(const Scene& scene, const Instance& inst);
// The instance whose node name is `node` (test failure when absent).
const Instance& instanceNamed(const Scene& scene, const std::string& node);

}  // namespace cavern::test
