// A Screen: one physical planar rectangle (a wall, a tile, a monitor), knowing no pixels or viewers.
#pragma once

#include <optional>
#include <string>

#include "cavern/math/Pose.h"
#include "cavern/math/Types.h"

namespace cavern {

// Corners are the structural lower-left, lower-right and upper-left of the image as projected
// (so floors, ceilings and rotated walls all work), in metres, in the frame the screen is fixed
// to: the room frame, or the head frame for head-attached (HMD-style) screens.
struct Screen {
  Vec3d lowerLeft{0.0};   // metres
  Vec3d lowerRight{0.0};  // metres
  Vec3d upperLeft{0.0};   // metres
  Vec3d right{1, 0, 0};   // vr: unit, lower-left -> lower-right
  Vec3d up{0, 1, 0};      // vu: unit, lower-left -> upper-left, exactly orthogonal to right
  Vec3d normal{0, 0, 1};  // vn = vr x vu: unit, out of the image towards the viewer
  double width = 0.0;     // metres along right
  double height = 0.0;    // metres along up

  Vec3d upperRight() const noexcept { return lowerRight + (upperLeft - lowerLeft); }
  Vec3d centre() const noexcept { return lowerLeft + 0.5 * (lowerRight - lowerLeft) + 0.5 * (upperLeft - lowerLeft); }

  // Builds a screen from three corners that are already a right angle (to 1e-9 relative);
  // the caller (config validation) repairs or rejects anything else. Empty if degenerate.
  static std::optional<Screen> fromCorners(const Vec3d& lowerLeft, const Vec3d& lowerRight,
                                           const Vec3d& upperLeft) noexcept;

  // The same rectangle in another frame: corners mapped by aFromThis (e.g. roomFromHead).
  Screen transformed(const Pose& aFromThis) const noexcept;
};

}  // namespace cavern
