// Reads a .gltf or .glb file into memory and checks the GLB container; resolves relative URIs.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cavern {

struct GltfFile {
  std::string name;                  // the path as given, for messages
  std::filesystem::path baseDir;     // absolute folder that relative URIs resolve against
  std::vector<unsigned char> bytes;  // the whole file
  bool binary = false;               // GLB container (magic "glTF")
  size_t jsonOffset = 0;             // the JSON text: bytes[jsonOffset, jsonOffset + jsonLength)
  size_t jsonLength = 0;
  std::optional<size_t> binLength;   // GLB only: BIN chunk payload bytes, when there is one

  std::string_view json() const noexcept {
    return {reinterpret_cast<const char*>(bytes.data()) + jsonOffset, jsonLength};
  }
};

// Throws InputError when the file cannot be read, is empty or too large, or its GLB header or
// chunks are malformed (wrong version, lengths past the end, JSON chunk missing).
GltfFile readGltfFile(const std::filesystem::path& file);

// A relative URI (percent-encoding decoded, and '+' read as a space as tinygltf reads it) as a
// path under `baseDir`; empty when the URI has a scheme ("http:", "file:", ...), is absolute,
// or decodes to a NUL byte.
std::optional<std::filesystem::path> resolveRelativeUri(const std::filesystem::path& baseDir,
                                                        std::string_view uri);

}  // namespace cavern
