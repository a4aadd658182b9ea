// Checks a glTF file's JSON against the parts of the glTF 2.0 schema cavern relies on, before
// tinygltf reads it (tinygltf skips many wrongly typed properties silently).
#pragma once

#include <vector>

#include "GltfFile.h"

namespace cavern {

// What the checks learned that the loader needs before tinygltf has built its model.
struct GltfJsonFacts {
  std::vector<char> baseColourImage;  // per images[i]: 1 when some material's base colour uses it
};

// Throws InputError naming the file and the element ("meshes[0].primitives", "buffers[0].uri",
// ...) for: JSON syntax errors (with the line), wrongly typed or missing required properties,
// indices that point past their arrays, buffer views or accessors that run past their buffers,
// missing or wrongly sized buffer files and data URIs, unsupported required extensions or glTF
// versions. Properties cavern ignores (animations, skins, cameras) are only checked for shape.
GltfJsonFacts validateGltfJson(const GltfFile& file);

// The extensions cavern implements; a file that requires any other is refused.
bool isSupportedGltfExtension(std::string_view name) noexcept;

}  // namespace cavern
