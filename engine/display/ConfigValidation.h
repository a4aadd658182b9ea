// Private: checks a wall's corners (degenerate, swapped, not a rectangle) and repairs small errors.
#pragma once

#include <optional>
#include <string>

#include "ConfigText.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Screen.h"
#include "cavern/math/UpAxis.h"

namespace cavern::config {

// Smallest edge, in metres, that is not two coincident corners.
inline constexpr double MIN_EDGE_M = 1e-9;
// Corners whose angle at lower-left has a sine below this are collinear.
inline constexpr double MIN_CORNER_SINE = 1e-6;
// Corners with |cos(angle at lower-left)| above this are orthonormalized (below it they are
// a right angle to rounding and kept bit for bit, so a written config reads back identically).
inline constexpr double REPAIR_MIN_COSINE = 1e-12;
// The reference pixel pitch at which cavern states pixel thresholds: 1920 px across 3 m.
inline constexpr double REFERENCE_PITCH_MM = 3000.0 / 1920.0;

// Where one value came from: 1-based line and JSON pointer.
struct ValueRef {
  int line = 0;
  std::string path;
};

// A wall's corners as read (metres, in the frame the wall is fixed to), and where each came from.
struct WallCorners {
  Vec3d lowerLeft{0.0}, lowerRight{0.0}, upperLeft{0.0};
  std::optional<Vec3d> upperRight;
  ValueRef lowerLeftRef, lowerRightRef, upperLeftRef, upperRightRef;
  ValueRef wallRef;  // the "corners" object, or the wall itself for the centre form
  // Centre form only: what to say when the wall faces away from the viewer (e.g. a heading to
  // use instead); empty for the corner form, where corner exchanges are tried instead.
  bool fromCentre = false;
  std::string facingAdvice;
};

struct WallCheckContext {
  std::string file;                  // for messages
  std::string wallName;
  LengthUnit unit;                   // the file's unit, for printing lengths and corners
  Vec3d viewerPoint{0.0};            // metres, wall's frame: default head (room) or head origin
  std::string viewerDescription;     // "the default head (viewer.default_head) at [...] m"
  std::string behindAdvice;          // what to do if the corners are right but the viewer is behind
  int pixelWidth = 1, pixelHeight = 1;
  std::optional<double> toleranceMm; // accepted residual; empty: 1 pixel at the smaller of the wall's pitch and REFERENCE_PITCH_MM
};

struct CheckedWall {
  Screen screen;  // built by Screen::fromCorners on the (repaired) corners
  WallResiduals residuals;
  std::string note;  // for DisplayConfig::notes; empty when nothing was repaired or noteworthy
};

// Validates and, within the tolerance, repairs one wall. Throws InputError naming the file, the
// line and path of the offending corner, what is wrong, the residual and the right corners.
CheckedWall checkWallCorners(const WallCorners& corners, const WallCheckContext& ctx);

// The centre form's wall basis for heading, pitch and roll in degrees about the reference basis
// of the up axis U (vu0 = U; vr0 = +x for y/z up, +y for x up; vn0 = vr0 x vu0):
// R = R(vu0, heading) R(vr0, pitch) R(vn0, roll); the basis is (R vr0, R vu0, R vn0).
// Multiples of 90 degrees are exact.
struct WallBasis {
  Vec3d right, up, normal;
};
WallBasis basisFromAngles(UpAxis up, double headingDeg, double pitchDeg, double rollDeg) noexcept;

}  // namespace cavern::config
