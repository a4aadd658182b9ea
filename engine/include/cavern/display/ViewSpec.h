// A per-eye, per-screen view: Kooima's generalized perspective, set up in double.
#pragma once

#include <array>

#include "cavern/display/Eye.h"
#include "cavern/math/Plane.h"
#include "cavern/math/Types.h"

namespace cavern {

// Eye frame: the screen's basis (x = vr, y = vu, z = vn) with its origin at the eye; the eye
// looks along -z. Clip space: x/w = -1..+1 from the screen's left to right edge, y/w = -1..+1
// bottom to top; z/w is reversed-Z depth in [0,1] with an infinite far plane (1 at the near plane).
struct ViewSpec {
  Eye eye = Eye::Mono;
  Vec3d eyeInRoom{0.0};        // metres, room frame
  Mat4d eyeFromRoom{1.0};      // rotate rows (vr, vu, vn) after translating by -eye
  Mat4d clipFromEye{1.0};      // pure off-axis frustum, reversed-Z, infinite far
  double left = 0, right = 0, bottom = 0, top = 0;  // frustum extents at the near plane, metres
  double nearPlane = 0;        // metres: min(n0, distance/2)
  double distance = 0;         // eye-to-screen-plane distance, metres; <= 0: on or behind the plane
  // Culling planes in the room frame, normals pointing into the frustum: left, right, bottom,
  // top, near. With the infinite far plane there is no fifth... sixth plane.
  std::array<Plane, 5> roomPlanes{};
  bool visible = false;        // false when the eye is on or behind the screen plane

  Mat4d clipFromRoom() const noexcept { return clipFromEye * eyeFromRoom; }
};

}  // namespace cavern
