// The scenes and the single view of llvmpipe_compare: generated meshes built as cavern Scenes.
#pragma once

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/scene/Scene.h"

namespace cavern::bench {

// Pixel size of the single-view tests.
inline constexpr int SINGLE_VIEW_WIDTH = 1280;
inline constexpr int SINGLE_VIEW_HEIGHT = 1024;

// The single off-axis view: the config's first wall (cave4.json: the front wall, 3 x 2.25 m),
// narrowed about its centre to SINGLE_VIEW_WIDTH:SINGLE_VIEW_HEIGHT (5:4, square pixels), seen by
// a mono eye 2.4 m in front of it, 0.15 m right of and 0.025 m below its centre (in cave4 the
// room point (0.15, 0.1, 0.9), 0.92 m from the centred model): an asymmetric frustum both ways.
ViewSpec singleView(const DisplayConfig& display);

// A 5 x 5 field of tilted tori filling the view, in a layer 1 m in front of the eye (alternate
// tori 0.12 m nearer and farther, so they overlap on screen without intersecting), each torus
// majorSegments x minorSegments x 2 triangles, one mesh instanced 25 times: the triangle count
// changes, the geometry does not. Counter-clockwise outward faces, smooth normals.
Scene torusField(const ViewSpec& view, int majorSegments, int minorSegments);

// The fill-bound scene: `layers` quads (two triangles each) parallel to the screen, each 1.25
// times the frustum's cross-section at its distance, from 2.4 m to 0.3 m in front of the eye,
// in back-to-front order so every layer passes the depth test at every pixel (overdraw =
// layers), two alternating materials.
Scene overdrawQuads(const ViewSpec& view, int layers);

}  // namespace cavern::bench
