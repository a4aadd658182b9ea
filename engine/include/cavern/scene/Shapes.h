// Procedural meshes (the default scene, applications): boxes, spheres, cylinders, tori, quads, floor grids.
#pragma once

#include "cavern/scene/Scene.h"

namespace cavern {

// Every shape is centred at its model origin, with counter-clockwise front faces, unit normals,
// texture coordinates (v = 0 at the image's top row) and bounds filled in. Lengths in metres.

// Axis-aligned box of the given half extents; each face maps the whole texture.
Mesh makeBox(const Vec3d& halfExtent);
// UV sphere: `slices` around +y, `stacks` from pole to pole; u around, v from the top.
Mesh makeSphere(double radius, int slices, int stacks);
// Capped cylinder along +y from -height/2 to +height/2.
Mesh makeCylinder(double radius, double height, int sides);
// Torus about +y: the tube's centre circle has radius `ringRadius` in the xz plane.
Mesh makeTorus(double ringRadius, double tubeRadius, int ringSegments, int tubeSegments);
// Rectangle in the xy plane facing +z; the texture maps once, its top row at +y.
Mesh makeQuad(double width, double height);
// Lines `lineWidth` wide every `spacing` over [xMin, xMax] x [zMin, zMax] in the y = 0 plane,
// facing +y (one flat quad per line).
Mesh makeFloorGrid(double xMin, double xMax, double zMin, double zMax, double spacing, double lineWidth);

}  // namespace cavern
