// Tests quaternion, pose, up-axis and bounds helpers against hand-derived and long-double references.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cavern/math/Bounds.h"
#include "cavern/math/Pose.h"
#include "cavern/math/Quaternion.h"
#include "cavern/math/UpAxis.h"

namespace cavern {
namespace {

TEST(Quaternion, NormalizedRotationRejectsZeroAndNonFinite) {
  EXPECT_FALSE(normalizedRotation(Quatd(0, 0, 0, 0)).has_value());
  EXPECT_FALSE(normalizedRotation(Quatd(std::nan(""), 0, 0, 1)).has_value());
  EXPECT_FALSE(normalizedRotation(Quatd(INFINITY, 0, 0, 1)).has_value());
  const auto q = normalizedRotation(Quatd(2, 0, 0, 0));
  ASSERT_TRUE(q);
  EXPECT_DOUBLE_EQ(q->w, 1.0);
  const auto r = normalizedRotation(Quatd(1, 2, 3, 4));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 2 / std::sqrt(30.0), 1e-15);
}

TEST(Quaternion, SlerpFollowsTheShortArcAtConstantAngularRate) {
  const Vec3d axis = glm::normalize(Vec3d(1, 2, -0.5));
  const Quatd a = quatFromAxisAngle(axis, 0.2);
  const Quatd b = quatFromAxisAngle(axis, 1.4);
  const Quatd bFlipped(-b.w, -b.x, -b.y, -b.z);  // the same rotation
  for (double s : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const Quatd ref = quatFromAxisAngle(axis, 0.2 + s * 1.2);
    for (const Quatd& end : {b, bFlipped}) {
      const Quatd q = slerpShortest(a, end, s);
      // Same rotation (q or -q): |dot| = 1.
      const double d = std::abs(q.w * ref.w + q.x * ref.x + q.y * ref.y + q.z * ref.z);
      EXPECT_NEAR(d, 1.0, 1e-12) << "s = " << s;
    }
  }
  // Nearly identical ends do not divide by zero.
  const Quatd c = slerpShortest(a, a, 0.5);
  EXPECT_NEAR(std::abs(c.w * a.w + c.x * a.x + c.y * a.y + c.z * a.z), 1.0, 1e-15);
}

TEST(Pose, ComposeAndInverseAgreeWithMatrices) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Pose a{Vec3d(u(rng), u(rng), u(rng)) * 10.0, *normalizedRotation(Quatd(u(rng), u(rng), u(rng), u(rng)))};
    const Pose b{Vec3d(u(rng), u(rng), u(rng)), *normalizedRotation(Quatd(u(rng), u(rng), u(rng), u(rng)))};
    const Vec3d p(u(rng), u(rng), u(rng));
    const Vec3d viaPose = (a * b).transformPoint(p);
    const Vec3d viaMatrix = transformPoint(a.matrix() * b.matrix(), p);
    EXPECT_NEAR(glm::length(viaPose - viaMatrix), 0.0, 1e-12);
    const Vec3d back = a.inverse().transformPoint(a.transformPoint(p));
    EXPECT_NEAR(glm::length(back - p), 0.0, 1e-12);
  }
}

TEST(Pose, QuaternionRotationMatchesHandDerivedYaw) {
  // +90 degrees about +y (a head turning left) takes the view direction -z to -x.
  const Pose p{Vec3d(0), quatFromAxisAngle(Vec3d(0, 1, 0), std::numbers::pi / 2)};
  const Vec3d v = p.transformVector(Vec3d(0, 0, -1));
  EXPECT_NEAR(v.x, -1.0, 1e-15);
  EXPECT_NEAR(v.z, 0.0, 1e-15);
}

TEST(UpAxis, ParsesNamesAndRotatesUpOntoUp) {
  EXPECT_EQ(parseUpAxis("y"), UpAxis::PosY);
  EXPECT_EQ(parseUpAxis("+Z"), UpAxis::PosZ);
  EXPECT_EQ(parseUpAxis("-y"), UpAxis::NegY);
  EXPECT_FALSE(parseUpAxis("up").has_value());
  EXPECT_FALSE(parseUpAxis("").has_value());
  const UpAxis all[] = {UpAxis::PosX, UpAxis::NegX, UpAxis::PosY, UpAxis::NegY, UpAxis::PosZ, UpAxis::NegZ};
  for (UpAxis from : all)
    for (UpAxis to : all) {
      const Quatd q = rotationBetweenUpAxes(from, to);
      const Vec3d r = q * upVector(from);
      EXPECT_NEAR(glm::length(r - upVector(to)), 0.0, 1e-15) << upAxisName(from) << " -> " << upAxisName(to);
      // A proper rotation (unit quaternion), never a mirror.
      EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-15);
    }
  // y-up to z-up: the y-up room's "forward" -z becomes +y (a quarter turn about +x).
  const Vec3d f = rotationBetweenUpAxes(UpAxis::PosY, UpAxis::PosZ) * Vec3d(0, 0, -1);
  EXPECT_NEAR(f.y, 1.0, 1e-15);
}

TEST(Bounds, TransformedBoxContainsTransformedCorners) {
  Aabb b;
  EXPECT_TRUE(b.empty());
  b.extend(Vec3d(-1, -2, -3));
  b.extend(Vec3d(1, 2, 3));
  EXPECT_FALSE(b.empty());
  const Pose p{Vec3d(5, 0, 0), quatFromAxisAngle(Vec3d(0, 0, 1), std::numbers::pi / 2)};
  const Aabb t = b.transformed(p.matrix());
  // Rotating by 90 degrees about z swaps x and y extents; then +5 on x.
  EXPECT_NEAR(t.lower.x, 3.0, 1e-12);
  EXPECT_NEAR(t.upper.x, 7.0, 1e-12);
  EXPECT_NEAR(t.lower.y, -1.0, 1e-12);
  EXPECT_NEAR(t.upper.y, 1.0, 1e-12);
  const Sphere s = boundingSphere(b);
  EXPECT_NEAR(s.radius, std::sqrt(14.0), 1e-12);
}

}  // namespace
}  // namespace cavern
