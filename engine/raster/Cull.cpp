// Culling stage: whole draws by bounding sphere against the frustum, triangles by facing.
#include "Cull.h"

#include <cmath>

namespace cavern::raster {

std::array<Vec4d, 5> frustumPlanesInEye(const Mat4d& m) noexcept {
  // Row i of clipFromEye as a plane (glm is column-major: m[column][row]).
  auto row = [&](int i) { return Vec4d(m[0][i], m[1][i], m[2][i], m[3][i]); };
  std::array<Vec4d, 5> planes = {row(3) - row(2), row(3) + row(0), row(3) - row(0),
                                 row(3) + row(1), row(3) - row(1)};
  for (Vec4d& p : planes) {
    const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (len > 0.0 && std::isfinite(len)) p /= len;
  }
  return planes;
}

bool sphereOutsideFrustum(const DrawItem& draw, const std::array<Vec4d, 5>& eyePlanes) noexcept {
  const double radius = draw.boundsRadius;
  if (!(radius >= 0.0) || !std::isfinite(radius)) return false;
  const Mat4d eyeFromModel(draw.eyeFromModel);
  const Vec3d centre = transformPoint(eyeFromModel, Vec3d(draw.boundsCentre));
  if (!isFinite(centre)) return false;
  double scale = 0.0;
  for (int c = 0; c < 3; ++c) scale = std::fmax(scale, glm::length(Vec3d(eyeFromModel[c])));
  const double eyeRadius = radius * scale;
  for (const Vec4d& p : eyePlanes)
    if (p.x * centre.x + p.y * centre.y + p.z * centre.z + p.w < -eyeRadius) return true;
  return false;
}

double homogeneousOrientation(const Vec4f& a, const Vec4f& b, const Vec4f& c) noexcept {
  const double ax = a.x, ay = a.y, aw = a.w;
  const double bx = b.x, by = b.y, bw = b.w;
  const double cx = c.x, cy = c.y, cw = c.w;
  return ax * (by * cw - bw * cy) - ay * (bx * cw - bw * cx) + aw * (bx * cy - by * cx);
}

}  // namespace cavern::raster
