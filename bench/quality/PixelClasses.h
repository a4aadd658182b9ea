// Which pixels of a view are object edges and which are textured ground: masks for split errors.
#pragma once

#include <cstdint>
#include <vector>

#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern::bench {

enum class PixelClass : uint8_t {
  Edge,    // an 8-neighbour shows another instance or the background (silhouettes, contacts)
  Ground,  // inside the instance named "ground", no edge (texture minification only)
  Other,   // inside another instance (box, bars), or background with no edge
};

// Classes from a one-sample id buffer of the view (Target::id, primitive ids as Scene assigns
// them: instance i owns [firstPrimitiveId, firstPrimitiveId + its mesh's triangles)). Edges are
// between instances only, so creases inside one mesh (the box's corners) count as Other.
std::vector<PixelClass> classifyPixels(const raster::Target& ids, const Scene& scene);

// 1 where classes[i] == c, else 0 (a mask for imageError).
std::vector<uint8_t> maskOf(const std::vector<PixelClass>& classes, PixelClass c);

}  // namespace cavern::bench
