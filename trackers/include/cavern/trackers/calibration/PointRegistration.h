// Derives the tracker-to-room transform from three or more measured point pairs (least squares, Horn/Kabsch).
#pragma once

#include <span>
#include <string>

#include "cavern/math/Pose.h"

namespace cavern {

struct PointPair {
  Vec3d tracker;  // the point as the tracker measured it (tracker frame, metres, after any remap)
  Vec3d room;     // the same point's known room position (metres)
};

struct PointRegistration {
  bool ok = false;
  std::string problem;    // when !ok: fewer than 3 pairs, non-finite values, collinear points
  Pose roomFromTracker;   // the rigid transform minimising sum |room - T tracker|^2
  double scale = 1.0;     // with estimateScale: room = scale * R tracker + t (1 otherwise)
  double rmsError = 0.0;  // metres, residual over all pairs
  double maxError = 0.0;  // metres, largest single residual
};

// Kabsch/Horn in double: centroids, cross-covariance, SVD-free rotation by Horn's quaternion
// method (largest eigenvector of the 4x4 symmetric matrix, Jacobi). Needs >= 3 non-collinear pairs.
// With estimateScale, also fits a uniform scale (Umeyama), e.g. to detect a unit mistake.
PointRegistration registerPoints(std::span<const PointPair> pairs, bool estimateScale = false);

}  // namespace cavern
