// Loads glTF 2.0 (.gltf, .glb, embedded buffers) into a Scene, placed in the room.
#pragma once

#include <filesystem>

#include "cavern/math/UpAxis.h"
#include "cavern/scene/Scene.h"

namespace cavern {

struct Placement {
  bool asAuthored = false;   // true: the file's coordinates unchanged (metres), no fitting
  double boxSize = 1.0;      // metres: the model's largest extent is scaled to this
  Vec3d boxCentre{0.0};      // room frame, metres: the model's bounding-box centre lands here
  UpAxis roomUp = UpAxis::PosY;  // glTF +Y is mapped to this axis
};

// Throws InputError naming the file and what is wrong (missing buffer, index out of range,
// wrong accessor type, ...) for an invalid file; never crashes on one.
Scene loadGltf(const std::filesystem::path& file, const Placement& placement);

}  // namespace cavern
