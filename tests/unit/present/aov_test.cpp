// Tests the eye-distance AOV against long-double ray casting through each pixel centre.
#include <gtest/gtest.h>

#include <cmath>

#include "GroundTruth.h"
#include "cavern/display/Projection.h"
#include "cavern/present/Aov.h"

namespace cavern {
namespace {

TEST(Aov, EyeDistanceFromReversedDepthMatchesRayCastDistance) {
  // A slanted wall (a left wall) and an off-centre eye; synthesize the depth a plane z_eye = const
  // would produce (depth = n / w) and check the Euclidean distance recovered at every pixel.
  const Vec3d ll(-1.5, -1, 1.5), lr(-1.5, -1, -1.5), ul(-1.5, 1.25, 1.5);
  const Screen s = *Screen::fromCorners(ll, lr, ul);
  const Vec3d eye(0.4, 0.3, -0.2);
  const ViewSpec v = computeViewSpec(s, eye, Eye::Mono);
  ASSERT_TRUE(v.visible);
  raster::Target t;
  t.width = 64;
  t.height = 48;
  t.depth.assign(64 * 48, 0.0f);
  // A plane parallel to the wall, 0.5 m in front of it: every pixel's surface is at eye-space
  // depth w = d - 0.5.
  const double w = v.distance - 0.5;
  for (float& d : t.depth) d = static_cast<float>(v.nearPlane / w);
  t.depth[5] = 0.0f;  // background pixel
  const std::vector<float> dist = eyeDistanceAov(v, t);
  const gt::Wall raw{{ll.x, ll.y, ll.z}, {lr.x, lr.y, lr.z}, {ul.x, ul.y, ul.z}, 64, 48};
  const gt::V3 e{eye.x, eye.y, eye.z};
  double worst = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      if (y == 0 && x == 5) continue;
      // Ray through the pixel centre on the physical wall, cut at the plane 0.5 m in front.
      const gt::V3 p = gt::add(raw.lowerLeft, gt::add(gt::scale(gt::sub(raw.lowerRight, raw.lowerLeft), (x + 0.5L) / 64),
                                                    gt::scale(gt::sub(raw.upperLeft, raw.lowerLeft), 1 - (y + 0.5L) / 48)));
      const gt::Real d = gt::eyeDistance(raw, e);
      const gt::Real frac = (d - 0.5L) / d;  // the plane is this fraction of the way to the wall
      const gt::Real truth = frac * gt::length(gt::sub(p, e));
      worst = std::max(worst, std::abs(dist[y * 64 + x] - static_cast<double>(truth)) / static_cast<double>(truth));
    }
  EXPECT_LT(worst, 1e-6);
  EXPECT_TRUE(std::isinf(dist[5]));
}

}  // namespace
}  // namespace cavern
