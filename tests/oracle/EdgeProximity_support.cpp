// Edge proximity: near-plane clipping in the room frame, projection to pixels, and a walk along each segment.
#include "EdgeProximity.h"

#include <algorithm>
#include <cmath>

namespace cavern::oracle {

EdgeProximity::EdgeProximity(const WallPixels& wall, const Vec3d& eyeInRoom, double nearDistance, double radiusPx)
    : mWall(wall),
      mEye(eyeInRoom),
      mEyeHeight(wall.heightAbove(eyeInRoom)),
      mNear(nearDistance),
      mRadius(radiusPx),
      mFlags(static_cast<size_t>(wall.width) * wall.height, 0) {}

void EdgeProximity::addTriangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  // Sutherland-Hodgman against "depth along the normal >= near"; 3 vertices become at most 4.
  const Vec3d in[3] = {v0, v1, v2};
  double f[3];
  for (int i = 0; i < 3; ++i) f[i] = (mEyeHeight - mWall.heightAbove(in[i])) - mNear;
  if (f[0] < 0 && f[1] < 0 && f[2] < 0) return;
  Vec3d poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (f[i] >= 0) poly[n++] = in[i];
    if ((f[i] >= 0) != (f[j] >= 0)) {
      const double s = f[i] / (f[i] - f[j]);
      poly[n++] = in[i] + s * (in[j] - in[i]);
    }
  }
  Vec2d px[4];
  for (int i = 0; i < n; ++i) px[i] = mWall.project(mEye, poly[i]);
  for (int i = 0; i < n; ++i) addSegment(px[i], px[(i + 1) % n]);
}

void EdgeProximity::addSegment(Vec2d a, Vec2d b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
  // Liang-Barsky against the image grown by 2 px (pixels near the image border still see the
  // true segment within the radius).
  const double margin = 2.0;
  const double lo[2] = {-margin, -margin};
  const double hi[2] = {mWall.width + margin, mWall.height + margin};
  double t0 = 0.0, t1 = 1.0;
  const Vec2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return;
  }
  const Vec2d p = a + t0 * d, q = a + t1 * d;
  // Walk the major axis one pixel column (or row) at a time; at each, the centres within the
  // radius lie within 2 radius of the segment's point there (slope <= 1), so 4 pixels suffice.
  const bool xMajor = std::abs(q.x - p.x) >= std::abs(q.y - p.y);
  const int major = xMajor ? 0 : 1, minor = 1 - major;
  const double mLo = std::min(p[major], q[major]), mHi = std::max(p[major], q[major]);
  const int cBegin = static_cast<int>(std::floor(mLo)) - 1, cEnd = static_cast<int>(std::floor(mHi)) + 1;
  const double dm = q[major] - p[major];
  for (int c = cBegin; c <= cEnd; ++c) {
    const double centre = std::clamp(c + 0.5, mLo, mHi);
    const double s = dm == 0.0 ? 0.0 : (centre - p[major]) / dm;
    const double atMinor = p[minor] + s * (q[minor] - p[minor]);
    const int r0 = static_cast<int>(std::floor(atMinor - 0.5)) - 1;
    for (int r = r0; r <= r0 + 3; ++r) {
      if (xMajor)
        mark(c, r, p, q);
      else
        mark(r, c, p, q);
    }
  }
}

void EdgeProximity::mark(int x, int y, const Vec2d& a, const Vec2d& b) {
  if (x < 0 || y < 0 || x >= mWall.width || y >= mWall.height) return;
  const Vec2d c(x + 0.5, y + 0.5);
  const Vec2d ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double s = len2 > 0.0 ? std::clamp(glm::dot(c - a, ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2d closest = a + s * ab;
  if (glm::length(c - closest) <= mRadius) mFlags[static_cast<size_t>(y) * mWall.width + x] = 1;
}

}  // namespace cavern::oracle
