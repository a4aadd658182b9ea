// Tests per-view draw construction: double-precision placement and the scene's lights in eye space.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cavern/display/Projection.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

Scene oneTriangleScene(const Mat4d& roomFromModel) {
  Scene s;
  Mesh m;
  m.positions = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  m.indices = {0, 1, 2};
  m.bounds.extend(Vec3d(0));
  m.bounds.extend(Vec3d(0.1, 0.1, 0));
  s.meshes.push_back(m);
  Instance i;
  i.mesh = 0;
  i.roomFromModel = roomFromModel;
  i.firstPrimitiveId = 42;
  s.instances.push_back(i);
  return s;
}

TEST(SceneDraws, PlacementFarFromTheOriginStaysAccurateBecauseTheEyeIsSubtractedInDouble) {
  // A room frame 1e4 m from the origin: a model there seen from an eye 0.7 m away.
  const Vec3d offset(1e4, -2e4, 3e4);
  Mat4d roomFromModel = Pose{offset + Vec3d(0.1, 0.2, -0.5), quatFromAxisAngle(glm::normalize(Vec3d(1, 2, 3)), 0.7)}.matrix();
  const Scene scene = oneTriangleScene(roomFromModel);
  const SceneDraws draws(scene);
  const Screen s = *Screen::fromCorners(offset + Vec3d(-1.5, -1, -1.5), offset + Vec3d(1.5, -1, -1.5),
                                        offset + Vec3d(-1.5, 1.25, -1.5));
  const Vec3d eye = offset + Vec3d(0.0, 0.1, 0.2);
  const ViewSpec v = computeViewSpec(s, eye, Eye::Left);
  std::vector<raster::DrawItem> items;
  draws.build(v, items);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].firstPrimitiveId, 42u);
  EXPECT_EQ(items[0].triangleCount, 1u);
  EXPECT_FALSE(items[0].mirrored);
  // Reference in long double: the model vertex (0.1, 0, 0) relative to the eye, in the wall basis
  // (axis-aligned here: vr = +x, vu = +y, vn = +z).
  const Vec3d local(0.1, 0, 0);
  const Vec3d roomD = transformPoint(roomFromModel, local);
  const long double rx = static_cast<long double>(roomD.x) - static_cast<long double>(eye.x);
  const long double ry = static_cast<long double>(roomD.y) - static_cast<long double>(eye.y);
  const long double rz = static_cast<long double>(roomD.z) - static_cast<long double>(eye.z);
  const Vec3f got = Vec3f(items[0].eyeFromModel * Vec4f(0.1f, 0, 0, 1));
  // Float rounding of a ~0.7 m vector: well under a micrometre (a composed float32 world-space
  // path would be off by ~1 mm at 3e4 m).
  EXPECT_NEAR(got.x, static_cast<double>(rx), 1e-6);
  EXPECT_NEAR(got.y, static_cast<double>(ry), 1e-6);
  EXPECT_NEAR(got.z, static_cast<double>(rz), 1e-6);
}

TEST(SceneDraws, MirroringPlacementIsFlaggedAndNormalsUseTheInverseTranspose) {
  Mat4d m(1.0);
  m[0][0] = -2.0;  // mirror and stretch x
  m[3] = Vec4d(0, 0, -1, 1);
  const Scene scene = oneTriangleScene(m);
  const SceneDraws draws(scene);
  const Screen s = *Screen::fromCorners({-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5});
  const ViewSpec v = computeViewSpec(s, Vec3d(0), Eye::Mono);
  std::vector<raster::DrawItem> items;
  draws.build(v, items);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_TRUE(items[0].mirrored);
  // A normal n must stay perpendicular to every transformed tangent t: (N n) . (M t) = 0.
  const Vec3f n = items[0].eyeNormalFromModel * Vec3f(1, 1, 0);
  const Vec3f t = Mat3f(items[0].eyeFromModel) * Vec3f(1, -1, 0);
  EXPECT_NEAR(glm::dot(n, t), 0.0f, 1e-6f);
}

TEST(SceneDraws, LightsAreExpressedInTheEyeFrame) {
  Scene scene = oneTriangleScene(Mat4d(1.0));
  scene.lights.pointPosition = Vec3d(0.5, 1.0, -0.5);
  scene.lights.directionalTowardsLight = Vec3d(0, 2, 0);
  const SceneDraws draws(scene);
  // A left wall: its basis is vr = -z, vu = +y, vn = +x.
  const Screen s = *Screen::fromCorners({-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5});
  const Vec3d eye(0.2, 0.3, 0.1);
  const ViewSpec v = computeViewSpec(s, eye, Eye::Mono);
  const raster::Lights l = draws.lights(v);
  const Vec3d rel = scene.lights.pointPosition - eye;
  EXPECT_NEAR(l.point.position.x, -rel.z, 1e-6);
  EXPECT_NEAR(l.point.position.y, rel.y, 1e-6);
  EXPECT_NEAR(l.point.position.z, rel.x, 1e-6);
  EXPECT_NEAR(l.directional.towardsLight.y, 1.0f, 1e-7f);  // normalized
}

}  // namespace
}  // namespace cavern
