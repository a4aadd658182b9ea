// The scaling benchmark's scene: one tessellated height field filling cave4's front-wall view.
#pragma once

#include <cstdint>

#include "cavern/scene/Scene.h"

namespace cavern::bench {

// A 4 m x 3 m sheet in the plane z = -2 (0.5 m behind cave4's front wall, x in [-2, 2], y in
// [-1.5, 1.5]: it covers the whole front-wall view from the default head), displaced along z by
// 4 cm bumps (0.6 m wavelength) with analytic normals, facing +z (the viewer), as a grid of
// nx x ny quads, two triangles each, with nx / ny close to 4 / 3 and 2 nx ny close to
// `triangles`. Untextured, the default (Phong) material. One instance, identity placement.
Scene makeHeightField(uint32_t triangles);

}  // namespace cavern::bench
