// Mesh helpers shared by the glTF loader and the default scene: bounds, normals, strip/fan lists.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cavern/math/Bounds.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Axis-aligned box of xyz positions (model frame, metres); empty for no positions.
Aabb positionBounds(const std::vector<float>& positions) noexcept;

// Flat normals, as glTF 2.0 requires when a primitive has no NORMAL: every triangle's corners get
// its face normal. A vertex shared by faces facing different ways is duplicated (position and uv
// copied, indices rewritten), so triangle order and count are unchanged. Degenerate triangles
// take an existing copy of their vertices (or +z when there is none). Returns vertices added.
size_t computeFlatNormals(Mesh& mesh);

struct NormalRepair {
  size_t replaced = 0;      // non-finite or (near) zero: replaced by the area-weighted face normal
  size_t renormalized = 0;  // finite but not unit length (off by more than 1e-3): normalized
};

// Makes every normal finite and unit: bad ones (non-finite, length < 1e-6) become the
// area-weighted average of the faces around the vertex (+z when those are all degenerate);
// the rest are normalized. `mesh.normals` must hold one xyz per vertex.
NormalRepair repairNormals(Mesh& mesh);

// Triangle lists from strips and fans, in the glTF 2.0 order (section 3.7.2.1):
// strip triangle i = {v[i], v[i + 1 + i%2], v[i + 2 - i%2]}; fan triangle i = {v[i+1], v[i+2], v[0]}.
std::vector<uint32_t> stripToTriangles(const std::vector<uint32_t>& strip);
std::vector<uint32_t> fanToTriangles(const std::vector<uint32_t>& fan);

}  // namespace cavern
