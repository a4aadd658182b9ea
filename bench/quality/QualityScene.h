// The quality benchmark's scene: a checker ground seen at a grazing angle, a textured box, thin bars.
#pragma once

#include <filesystem>

#include "cavern/scene/Scene.h"

namespace cavern::bench {

// Built for cave4's front wall (z = -1.5, floor y = -1, +y up) seen from the default head:
//   ground: a 200 m x 200 m plane at y = -1 behind the front wall (z from -1.5 to -201), a
//     1024 x 1024 checker texture (8-texel squares, repeated every 2 m: 1.6 cm squares), so
//     squares are a few pixels wide at the wall's foot and far below a pixel at the horizon
//     (minification up to hundreds of texels per pixel, strongly anisotropic);
//   box: boxGlb (BoxTextured.glb: a 256 x 256 texture) fitted into 0.6 m, turned 35 degrees
//     about y and tilted 20 degrees about x, behind the wall; skipped when the file is missing
//     (the returned scene's notes say so);
//   bars: seven thin (3 cm) untextured bars, 2 m long, in a fan at angles from 2 to 178 degrees
//     to the horizontal (near-horizontal and near-vertical edges: the worst cases for coverage
//     aliasing), half in front of the wall, half behind it.
Scene makeQualityScene(const std::filesystem::path& boxGlb);

}  // namespace cavern::bench
