// The room frame's declared up axis, and the rotation between two up conventions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "cavern/math/Types.h"

namespace cavern {

enum class UpAxis { PosY, PosZ, NegY, NegZ, PosX, NegX };

// Parses "y", "+y", "-y", "z", "+z", "-z", "x", "+x", "-x" (case-insensitive).
std::optional<UpAxis> parseUpAxis(std::string_view s) noexcept;
std::string upAxisName(UpAxis a);  // "+y", "+z", ...
Vec3d upVector(UpAxis a) noexcept;

// Proper rotation (det +1) taking `from`'s up vector to `to`'s, by the smallest angle about a
// coordinate axis (identity when equal; 180 degrees about x for opposite y or z).
Quatd rotationBetweenUpAxes(UpAxis from, UpAxis to) noexcept;

}  // namespace cavern
