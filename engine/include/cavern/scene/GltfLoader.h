// Loads glTF 2.0 (.gltf, .glb, embedded buffers) into a Scene, placed in the room.
#pragma once

#include <filesystem>

#include "cavern/math/UpAxis.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Where a loaded model goes in the room.
//
// Default (asAuthored false): glTF's +Y is turned to roomUp (rotationBetweenUpAxes), then the
// exact room-space box of every drawn vertex is centred at boxCentre and uniformly scaled so its
// largest extent is boxSize.
//
// asAuthored: the file's coordinates are used unchanged, in metres, with no rotation either.
// glTF is +Y up, so in a room whose up is +z (UpAxis::PosZ) an as-authored model keeps +Y as
// its up and lies on its side; that is what "as authored" means.
struct Placement {
  bool asAuthored = false;   // true: the file's coordinates unchanged (metres), no fitting, no rotation
  double boxSize = 1.0;      // metres: the model's largest extent is scaled to this
  Vec3d boxCentre{0.0};      // room frame, metres: the model's bounding-box centre lands here
  UpAxis roomUp = UpAxis::PosY;  // glTF +Y is mapped to this axis (not when asAuthored)
};

// Reads a .gltf (external or data-URI buffers) or .glb file (the format is told by its first
// bytes, not its name). What comes out:
// - one Mesh per glTF mesh primitive that draws triangles (TRIANGLES, or TRIANGLE_STRIP/FAN
//   converted in the spec's order); POINTS and LINES primitives are skipped with a note;
// - instances in depth-first node order (pre-order, children in file order, scene roots in the
//   scene's order), then primitive order; firstPrimitiveId counts triangles cumulatively in that
//   order, so the id AOV numbers node, then primitive, then triangle;
// - Instance::roomFromModel composed in double from the node matrices or TRS and the placement;
//   Instance::mirrored set when its determinant is negative (the renderer flips winding);
// - normals unit everywhere: flat normals when NORMAL is absent (as glTF requires; corners
//   shared by differently facing triangles are duplicated), zero or non-finite ones replaced by
//   the area-weighted face normal, others normalized;
// - materials: base colour factor and texture (decoded to linear-light RGBA floats, sRGB
//   8/16-bit images decoded; sampler wrapS/wrapT to Texture::wrapS/wrapT (REPEAT, CLAMP_TO_EDGE,
//   MIRRORED_REPEAT, and the legacy repeatS/repeatT kept in sync), minFilter to Texture::filter
//   (NEAREST, LINEAR, else trilinear), the mip chain built in linear light: Texture::mips),
//   doubleSided, KHR_materials_unlit; roughness/metallic become Blinn-Phong specular/shininess;
// - Scene::notes: everything skipped or repaired.
// Files are looked up beside the glTF only. Throws InputError naming the file and the element
// ("meshes[0].primitives[0].indices: index 27 out of range (24 vertices) at element 5") for an
// invalid file: malformed JSON or GLB, wrongly typed or missing properties, dangling indices,
// byte ranges past their buffers, missing or wrongly sized buffers, wrong accessor types,
// indices out of range, non-finite positions, node cycles or shared nodes, undecodable base
// colour images, unsupported required extensions, nothing to draw. Never crashes on one.
// Throws Error for a placement that is not finite or whose boxSize is not positive.
Scene loadGltf(const std::filesystem::path& file, const Placement& placement);

}  // namespace cavern
