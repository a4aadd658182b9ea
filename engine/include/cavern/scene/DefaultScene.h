// The embedded default scene: objects in front of, on and behind the walls, and across the seams.
#pragma once

#include "cavern/math/UpAxis.h"
#include "cavern/scene/Scene.h"

namespace cavern {

// Built in code (no files needed), laid out for cavern's shipped cave4 display: a 3 m CAVE
// centred at the origin with its floor 1 m below it (front wall z = -1.5, side walls x = -+1.5,
// 2.25 m tall from y = -1; the viewer's head near (0, 0.65, 0.3)). Instances, by node name:
//   on the wall planes (zero parallax): floorGrid (y = -1, running on beyond the walls),
//     frontWallPanel (a procedural checkerboard exactly in z = -1.5), leftWallPanel, rightWallPanel;
//   in front of the walls: floatingSphere, floatingCube (checker-textured), 0.5-1 m from the head;
//   behind the walls: columnBehindFrontLeft/Right, boxBehindFront, boxBehindFrontTop (z = -3),
//     columnBeyondLeft, boxBeyondRight;
//   across the seams: cornerRing (through the front-left and front-right corners), floorSeamBar
//     (through the floor/front-wall seam line), sideWallsBar (through both side walls).
// About 8k triangles. `up` is the room's up axis: the whole layout, lights included, is turned
// from +y to it (rotationBetweenUpAxes).
Scene makeDefaultScene(UpAxis up = UpAxis::PosY);

}  // namespace cavern
