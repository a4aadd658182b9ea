// Independent long-double ground truth for projections: own vectors, quaternions and ray-plane
// hits from raw corners. Links nothing from engine/ so it cannot share the engine's mistakes.
#pragma once

namespace gt {

using Real = long double;

struct V3 {
  Real x = 0, y = 0, z = 0;
};

struct Q {
  Real w = 1, x = 0, y = 0, z = 0;  // w x y z, normalized at use
};

V3 add(V3 a, V3 b);
V3 sub(V3 a, V3 b);
V3 scale(V3 a, Real s);
Real dot(V3 a, V3 b);
V3 cross(V3 a, V3 b);
Real length(V3 a);

// Rotates v by q (q normalized first), via the quaternion sandwich q v q*.
V3 rotate(Q q, V3 v);

// The eye in the room: head position + head orientation applied to the eye's head coordinates.
V3 eyeInRoom(V3 headPosition, Q headOrientation, V3 eyeInHead);

// A wall from raw corners (room frame) and its pixel grid.
struct Wall {
  V3 lowerLeft, lowerRight, upperLeft;
  int pixelsX = 1920, pixelsY = 1080;
};

// Where the ray from `eye` through `point` meets the wall's plane, as (u, v): u from 0 at the
// left edge to 1 at the right, v from 0 at the bottom to 1 at the top (solving
// hit = ll + u (lr - ll) + v (ul - ll)). `inFront` is false when the plane is not hit in the
// ray's forward direction or the ray is parallel to it.
struct Hit {
  bool inFront = false;
  Real u = 0, v = 0;
  Real t = 0;  // hit = eye + t (point - eye)
};
Hit hitWall(const Wall& wall, V3 eye, V3 point);

// The same hit in pixels of the wall's image: x right from the left edge, y down from the top
// edge (pixel (0,0) is the top-left pixel; its centre is (0.5, 0.5)).
struct Pixel {
  bool inFront = false;
  Real x = 0, y = 0;
};
Pixel hitPixel(const Wall& wall, V3 eye, V3 point);

// Signed distance of the eye from the wall plane along the wall's normal (ll->lr x ll->ul).
Real eyeDistance(const Wall& wall, V3 eye);

}  // namespace gt
