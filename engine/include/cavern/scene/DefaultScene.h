// The embedded default scene: objects in front of, on and behind the walls, and across the seams.
#pragma once

#include "cavern/math/UpAxis.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Built in code (no files needed), laid out for a 3 m CAVE centred at the origin with its floor
// 1 m below it; `up` is the room's up axis.
Scene makeDefaultScene(UpAxis up = UpAxis::PosY);

}  // namespace cavern
