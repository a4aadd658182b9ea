// Which pixel centres lie within a small distance of a projected triangle edge (screen space, double).
#pragma once

#include <cstdint>
#include <vector>

#include "WallPixels.h"

namespace cavern::oracle {

// A per-pixel flag: the pixel centre is within radiusPx of some edge added. Triangles are
// clipped to the near plane first (the part nearer the eye than nearDistance, measured along
// the wall's normal, is cut off, and the cut is an edge too), then projected onto the wall.
class EdgeProximity {
public:
  EdgeProximity(const WallPixels& wall, const Vec3d& eyeInRoom, double nearDistance, double radiusPx);

  // A triangle in the room frame (metres); nothing happens if it lies wholly before the near plane.
  void addTriangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);
  // A segment in pixel coordinates (x right, y down, pixel centres at +0.5).
  void addSegment(Vec2d a, Vec2d b);

  bool near(int x, int y) const { return mFlags[static_cast<size_t>(y) * mWall.width + x] != 0; }
  const std::vector<uint8_t>& flags() const noexcept { return mFlags; }

private:
  void mark(int x, int y, const Vec2d& a, const Vec2d& b);

  WallPixels mWall;
  Vec3d mEye;
  double mEyeHeight;  // eye distance in front of the wall plane, metres
  double mNear;       // metres along the wall's normal
  double mRadius;     // pixels
  std::vector<uint8_t> mFlags;
};

}  // namespace cavern::oracle
