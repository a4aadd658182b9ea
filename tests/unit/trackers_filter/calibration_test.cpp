// Tracker calibration: axis remaps (proper and mirrored) against long-double matrices, the pose chain, angular rates.
#include <gtest/gtest.h>

#include <cmath>

#include "cavern/math/Quaternion.h"
#include "cavern/trackers/Mmsys18Trace.h"
#include "cavern/trackers/calibration/TrackerCalibration.h"
#include "unit/trackers/LongQuat.h"

namespace cavern {
namespace {

using cavern_test::LD;
using cavern_test::LMat;

LMat remapMatrix(const AxisRemap& r) {  // written out from the definition: target i = sign_i * source from_i
  LMat m{};
  for (int i = 0; i < 3; ++i) m[i][r.from[i]] = r.sign[i];
  return m;
}
LMat transpose(const LMat& a) {
  LMat t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
cavern_test::LQuat lq(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }

TEST(AxisRemap, NamedRemapsMapTheirUpAxesAndHandedness) {
  EXPECT_FALSE(AxisRemap{}.mirrors());
  EXPECT_FALSE(AxisRemap::zUpToYUp().mirrors());
  EXPECT_TRUE(AxisRemap::leftHandedYUp().mirrors());
  EXPECT_TRUE(AxisRemap::leftHandedZUp().mirrors());
  EXPECT_EQ(AxisRemap::zUpToYUp().apply(Vec3d(0, 0, 1)), Vec3d(0, 1, 0));  // up stays up
  EXPECT_EQ(AxisRemap::zUpToYUp().apply(Vec3d(0, 1, 0)), Vec3d(0, 0, -1));  // forward is -z
  EXPECT_EQ(AxisRemap::leftHandedZUp().apply(Vec3d(1, 0, 0)), Vec3d(0, 0, -1));  // Unreal forward
  EXPECT_EQ(AxisRemap::leftHandedZUp().apply(Vec3d(0, 1, 0)), Vec3d(1, 0, 0));   // Unreal right
  EXPECT_EQ(AxisRemap::leftHandedZUp().apply(Vec3d(0, 0, 1)), Vec3d(0, 1, 0));   // Unreal up
}

TEST(AxisRemap, RotationsAreConjugatedByTheRemap) {
  // R' = M R M^T for every signed permutation (all 48), checked as matrices in long double.
  const Quatd q = glm::normalize(Quatd(0.7, -0.2, 0.5, 0.45));
  const LMat r = cavern_test::matrix(lq(q));
  int count = 0;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      AxisRemap a{{p[0], p[1], p[2]}, {s & 1 ? -1 : 1, s & 2 ? -1 : 1, s & 4 ? -1 : 1}};
      ASSERT_TRUE(a.valid());
      const LMat m = remapMatrix(a);
      const LMat want = cavern_test::mul(cavern_test::mul(m, r), transpose(m));
      const Quatd got = a.apply(q);
      EXPECT_NEAR(glm::length(got), 1.0, 1e-15);
      EXPECT_LT(double(cavern_test::maxAbsDiff(cavern_test::matrix(lq(got)), want)), 1e-15) << a.name();
      const auto back = AxisRemap::parse(a.name());
      ASSERT_TRUE(back.has_value());
      EXPECT_EQ(back->from, a.from);
      EXPECT_EQ(back->sign, a.sign);
      ++count;
    }
  EXPECT_EQ(count, 48);
}

TEST(AxisRemap, LeftHandedYUpAgreesWithTheUnityConversion) {
  // Mmsys18Trace.h converts Unity's left-handed orientations by mirroring z (its own derivation).
  for (const Quatd& q : {Quatd(0.9, 0.1, 0.3, -0.2), Quatd(0.2, -0.7, 0.1, 0.6), Quatd(-0.5, 0.5, 0.5, 0.5)}) {
    const Quatd u = glm::normalize(q);
    const Quatd a = AxisRemap::leftHandedYUp().apply(u), b = cavernFromUnityOrientation(u);
    EXPECT_NEAR(std::fabs(glm::dot(a, b)), 1.0, 1e-15);
  }
}

TEST(AxisRemap, ParseRejectsWhatIsNotASignedPermutation) {
  for (const char* bad : {"", "x,x,y", "x,y", "x,y,z,", "a,b,c", "x;y;z", "++x,y,z", "x,y,w"})
    EXPECT_FALSE(AxisRemap::parse(bad).has_value()) << bad;
  EXPECT_EQ(AxisRemap::parse("z-up")->name(), "x,z,-y");
  EXPECT_EQ(AxisRemap::parse(" X, Z, -Y ")->name(), "x,z,-y");
  EXPECT_EQ(AxisRemap::parse("left-y-up")->name(), "x,y,-z");
}

TEST(TrackerCalibration, ChainMatchesLongDoubleMatrices) {
  TrackerCalibration c;
  c.unitScale = 0.001;  // a source in millimetres
  c.axes = AxisRemap::zUpToYUp();
  c.roomFromTracker = Pose{Vec3d(0.2, -1.0, 0.5), quatFromAxisAngle(glm::normalize(Vec3d(0.1, 1, 0)), 0.3)};
  c.sensorFromHead = Pose{Vec3d(0.0, -0.08, 0.05), quatFromAxisAngle(Vec3d(1, 0, 0), -0.1)};
  const Pose trackerFromSensor{Vec3d(300.0, -1200.0, 1700.0), glm::normalize(Quatd(0.8, 0.1, -0.2, 0.5))};
  const Pose got = c.roomFromHead(trackerFromSensor);
  // Reference: 4x4 chain T_room_tracker * [M 0; 0 1] * [R_s s p_s] * [M^T 0; 0 1] * T_sensor_head, in long double.
  const LMat m = remapMatrix(c.axes);
  const LMat rt = cavern_test::matrix(lq(c.roomFromTracker.orientation));
  const LMat rs = cavern_test::mul(cavern_test::mul(m, cavern_test::matrix(lq(trackerFromSensor.orientation))), transpose(m));
  const LMat rh = cavern_test::matrix(lq(c.sensorFromHead.orientation));
  auto apply = [](const LMat& a, const LD v[3], LD out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  };
  LD ps[3] = {0.001L * 300, 0.001L * -1200, 0.001L * 1700}, psm[3], h[3] = {0.0L, -0.08L, 0.05L}, rsh[3];
  apply(m, ps, psm);
  apply(rs, h, rsh);
  LD inTracker[3] = {psm[0] + rsh[0], psm[1] + rsh[1], psm[2] + rsh[2]}, room[3];
  apply(rt, inTracker, room);
  EXPECT_NEAR(got.position.x, double(room[0] + 0.2L), 1e-15);
  EXPECT_NEAR(got.position.y, double(room[1] - 1.0L), 1e-15);
  EXPECT_NEAR(got.position.z, double(room[2] + 0.5L), 1e-15);
  const LMat want = cavern_test::mul(cavern_test::mul(rt, rs), rh);
  EXPECT_LT(double(cavern_test::maxAbsDiff(cavern_test::matrix(lq(got.orientation)), want)), 1e-15);
}

TEST(TrackerCalibration, HeadAngularVelocityIsTheHeadFramesRate) {
  // Numerical reference: the head's body rate from two calibrated poses a small step apart.
  for (const AxisRemap& axes : {AxisRemap{}, AxisRemap::zUpToYUp(), AxisRemap::leftHandedYUp(), AxisRemap::leftHandedZUp()}) {
    TrackerCalibration c;
    c.axes = axes;
    c.sensorFromHead.orientation = quatFromAxisAngle(glm::normalize(Vec3d(1, 2, 3)), 0.7);
    const Vec3d w(0.4, -1.1, 2.0);  // sensor-frame rate, rad/s, in the source's own (unremapped) axes
    const Quatd q0 = glm::normalize(Quatd(0.6, 0.3, -0.5, 0.2));
    const double dt = 1e-6;
    const Quatd q1 = q0 * quatFromAxisAngle(glm::normalize(w), glm::length(w) * dt);
    const Quatd h0 = c.roomFromHead(Pose{Vec3d(0.0), q0}).orientation;
    const Quatd h1 = c.roomFromHead(Pose{Vec3d(0.0), q1}).orientation;
    Quatd d = glm::conjugate(h0) * h1;
    if (d.w < 0) d = -d;
    const Vec3d numeric = 2.0 * Vec3d(d.x, d.y, d.z) / dt;
    const Vec3d got = c.headAngularVelocity(w);
    EXPECT_LT(glm::length(got - numeric), 1e-6) << axes.name();
  }
}

}  // namespace
}  // namespace cavern
