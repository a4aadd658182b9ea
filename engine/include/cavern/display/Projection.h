// Computes the off-axis (generalized perspective) view of one screen from one eye.
#pragma once

#include "cavern/display/Screen.h"
#include "cavern/display/ViewSpec.h"

namespace cavern {

// Default near-plane cap n0 in metres.
inline constexpr double DEFAULT_NEAR_CAP = 0.05;
// An eye closer to the plane than this (metres, or behind it) sees the screen as not visible.
inline constexpr double MIN_VISIBLE_DISTANCE = 1e-9;

// screenInRoom: the screen in the room frame (head-attached screens transformed first).
// nearCap: n0; the near plane is min(n0, d/2) so the screen surface is never clipped.
// A screen the eye is on or behind gives visible = false, identity matrices and zero extents:
// it is never rendered and never mirrored.
ViewSpec computeViewSpec(const Screen& screenInRoom, const Vec3d& eyeInRoom, Eye eye,
                         double nearCap = DEFAULT_NEAR_CAP) noexcept;

// The reversed-Z, infinite-far off-axis frustum with extents l r b t at near plane n.
Mat4d offAxisReversedInfinite(double l, double r, double b, double t, double n) noexcept;

}  // namespace cavern
