// Stress test, walking into and through a wall: the eye goes from 3 m to 1e-6 m and on to -0.1 m
// in 1e6 steps over the suite walls. No NaN or Inf in any view; corner identity (check 1) down to
// 1e-5 m; the near plane never clips the screen; not visible at and behind the plane, never mirrored.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "accuracy_support.h"

namespace cavern::accuracy {
namespace {

constexpr int STEPS_PER_WALL = 250000;  // x 4 walls = 1e6 steps

// Signed eye-to-wall distances: 3 m down to 1e-6 m (log-spaced), a few steps through the
// visibility threshold (1e-9 m) to exactly 0, then -1e-9 m on to -0.1 m (log-spaced).
std::vector<double> walkDistances(int steps) {
  const std::vector<double> threshold = {5e-7, 1e-7, 1e-8, 2e-9, 1.1e-9, 1e-9, 9e-10, 5e-10, 1e-12, 0.0};
  const int behind = steps / 5, approach = steps - behind - static_cast<int>(threshold.size());
  std::vector<double> d;
  d.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < approach; ++i) d.push_back(3.0 * std::pow(1e-6 / 3.0, static_cast<double>(i) / (approach - 1)));
  for (double t : threshold) d.push_back(t);
  for (int i = 0; i < behind; ++i) d.push_back(-1e-9 * std::pow(0.1 / 1e-9, static_cast<double>(i) / (behind - 1)));
  return d;
}

bool isIdentity(const Mat4d& m) { return m == Mat4d(1.0); }

TEST(AccuracyWalkThroughWall, NoNaNCornersHoldNearPlaneSafeNeverMirrored) {
  std::mt19937_64 rng(7001);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const RoomFrame frame;
  const EyeModel eyes = defaultEyes(frame);
  const std::vector<double> distances = walkDistances(STEPS_PER_WALL);
  FloatPath path(1);
  ErrorStats cornersFar, cornersNear, cornersTiny;  // d >= 1e-5 m; 1e-6 <= d < 1e-5; 1e-9 < d < 1e-6
  std::size_t steps = 0, visible = 0, hidden = 0, nonFinite = 0, wrongVisibility = 0, clipsScreen = 0, mirrored = 0;
  double worstDepthOnScreen = 0, worstNearOverD = 0;
  for (const TestWall& w : suiteWalls(frame)) {
    path.setRoomFromModel(0, w.roomFromWall);
    // One walk per wall: a fixed, slightly turned head approaching a random spot on the wall.
    const Quatd turn = glm::normalize(Quatd(1.0, 0.2 * (u01(rng) - 0.5), 0.2 * (u01(rng) - 0.5), 0.2 * (u01(rng) - 0.5)));
    const Quatd head = w.facing * turn;
    const double u = 0.1 + 0.8 * u01(rng), v = 0.1 + 0.8 * u01(rng);
    for (std::size_t i = 0; i < distances.size(); ++i) {
      const double d = frame.len(distances[i]);
      const Eye e = i % 2 ? Eye::Right : Eye::Left;
      const PlacedEye pe = placeEye(w, e, head, eyes, u, v, d);
      const ViewSpec view = computeViewSpec(w.screen, pe.eyeInRoom, e, frame.len(DEFAULT_NEAR_CAP));
      ++steps;
      if (!allFinite(view)) {
        ++nonFinite;
        continue;
      }
      // Visibility against the truth's distance (a 1e-12 m band around the 1e-9 m threshold is
      // left to rounding: the engine's eye and the truth's differ by ~1e-16 m).
      const double dGt = pe.distanceGt;
      if ((dGt > MIN_VISIBLE_DISTANCE + 1e-12 && !view.visible) || (dGt < MIN_VISIBLE_DISTANCE - 1e-12 && view.visible))
        ++wrongVisibility;
      if (!view.visible) {
        ++hidden;
        // Nothing that could draw: identity matrices, zero extents (never a mirrored frustum).
        if (!isIdentity(view.clipFromEye) || !isIdentity(view.eyeFromRoom) || view.left != 0 || view.right != 0 ||
            view.bottom != 0 || view.top != 0 || view.nearPlane != 0)
          ++mirrored;
        continue;
      }
      ++visible;
      // Near plane: n <= d/2 so the screen surface is never clipped.
      worstNearOverD = std::max(worstNearOverD, view.nearPlane / view.distance);
      if (!(view.nearPlane > 0) || view.nearPlane > 0.5 * view.distance) ++clipsScreen;
      // Not mirrored: a proper rotation, positive x/y scales, w = -z.
      const double det = glm::determinant(Mat3d(view.eyeFromRoom));
      if (!(std::abs(det - 1.0) < 1e-12) || !(view.clipFromEye[0][0] > 0) || !(view.clipFromEye[1][1] > 0) ||
          view.clipFromEye[2][3] != -1.0)
        ++mirrored;
      path.build(view);
      Vec2d px[4];
      for (int c = 0; c < 4; ++c) {
        const Vec4f clip = path.clip(0, w.cornersInWall[c]);
        px[c] = pixelFromClip(clip, w);
        // A point on the screen has depth n/d <= 1/2 (<= 1: not clipped), and w > 0.
        const double depth = static_cast<double>(clip.z) / static_cast<double>(clip.w);
        worstDepthOnScreen = std::max(worstDepthOnScreen, std::isfinite(depth) ? depth : 1e9);
        if (!(clip.w > 0) || !(depth <= 1.0) || !(depth > 0.0)) ++clipsScreen;
        const double err = std::max(pixelError(px[c], gtPixel(w, pe.eyeGt, w.cornersGt[c])),
                                    std::hypot(px[c].x - w.expectedCornerPx[c][0], px[c].y - w.expectedCornerPx[c][1]));
        (dGt >= frame.len(1e-5) ? cornersFar : dGt >= frame.len(1e-6) ? cornersNear : cornersTiny).add(err);
      }
      // The image keeps its handedness: lower-left -> lower-right -> upper-left turns clockwise
      // in pixels (y down), as on the wall.
      const double cross = (px[1].x - px[0].x) * (px[2].y - px[0].y) - (px[1].y - px[0].y) * (px[2].x - px[0].x);
      if (!(cross < 0)) ++mirrored;
    }
  }
  const Figures far = cornersFar.figures(), nearF = cornersNear.figures(), tiny = cornersTiny.figures();
  report("walk: steps", static_cast<double>(steps));
  report("walk: visible steps", static_cast<double>(visible));
  report("walk: not-visible steps (at or behind the plane)", static_cast<double>(hidden));
  report("walk: corner identity, d 1e-5..3 m (px)", far, "px");
  report("walk: corner error, d 1e-6..1e-5 m (px, not required)", nearF, "px");
  report("walk: corner error, d 1e-9..1e-6 m (px, not required)", tiny, "px");
  report("walk: worst depth of a screen corner (float path)", worstDepthOnScreen);
  report("walk: worst n / d", worstNearOverD);
  EXPECT_EQ(steps, 4u * STEPS_PER_WALL);
  EXPECT_EQ(nonFinite, 0u);
  EXPECT_EQ(wrongVisibility, 0u);
  EXPECT_EQ(clipsScreen, 0u);
  EXPECT_EQ(mirrored, 0u);
  EXPECT_GT(hidden, 4u * STEPS_PER_WALL / 5);
  EXPECT_LE(far.worst, 1e-3);
  EXPECT_LE(worstNearOverD, 0.5);
}

}  // namespace
}  // namespace cavern::accuracy
