// A view's eye and clip-from-room matrix as hexadecimal floats: equal text means equal bits (the cluster determinism tests compare them).
#pragma once

#include <string>

#include "cavern/display/ViewSpec.h"

namespace cavern {

// "eye_in_room <3 hex floats>\nclip_from_room_column_major <16 hex floats>\n"
std::string viewManifest(const ViewSpec& view);

}  // namespace cavern
