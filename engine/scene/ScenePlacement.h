// Places a loaded model in the room: glTF +Y to the room's up, then fitted into a box.
#pragma once

#include "cavern/scene/GltfLoader.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// `scene`'s instances hold the file's node transforms (glTF frame, metres). Unless
// placement.asAuthored, they are rotated so glTF +Y is placement.roomUp, then translated and
// uniformly scaled so the exact box of all drawn vertices is centred at boxCentre with its
// largest extent boxSize. asAuthored leaves the file's coordinates unchanged, with no rotation
// either: in a room whose up is not +y the model then stands on its side, as authored.
// Sets every Instance::mirrored from the final determinant; rotates the default lights to the
// room's up. Throws InputError (naming scene.source) for a model of zero extent, Error for a
// placement that is not finite or not positive.
void placeInRoom(Scene& scene, const Placement& placement);

// Sets Instance::mirrored (determinant of roomFromModel's linear part below zero).
void markMirrored(Scene& scene) noexcept;

// The scene's room-space box over every drawn vertex (exact, unlike Scene::roomBounds, which
// transforms each mesh's box).
Aabb exactRoomBounds(const Scene& scene) noexcept;

}  // namespace cavern
