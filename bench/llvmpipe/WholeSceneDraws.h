// The GL side's draw list: every instance of a scene whole, placed the way SceneDraws places it.
#pragma once

#include <vector>

#include "cavern/display/ViewSpec.h"
#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern::bench {

// One DrawItem per instance with its mesh's whole arrays (no culling of any kind: what a plain
// OpenGL renderer submits, e.g. 121,496 triangles per view for 2CylinderEngine.glb), composed as
// engine/frame/SceneDraws.cpp composes it: eyeFromModel = eyeFromRoom * roomFromModel and
// clipFromModel = clipFromEye * eyeFromModel in double, each rounded to float once; the normal
// matrix, mirroring, bounding sphere and material (base colour factor, Blinn-Phong weights,
// double-sided, unlit; textures are not used by the GL side) from the scene. `out` is reused.
void wholeSceneDraws(const Scene& scene, const ViewSpec& view, std::vector<raster::DrawItem>& out);

}  // namespace cavern::bench
