// Tests ray picking: watertight on shared edges and vertices, instance transforms, and agreement with the rasterizer's id buffer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/frame/ScenePicker.h"
#include "cavern/scene/DefaultScene.h"

namespace cavern {
namespace {

// A regular octahedron of "radius" 1, counter-clockwise seen from outside, vertices shared.
Mesh octahedron() {
  Mesh m;
  m.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  m.normals = m.positions;
  // +x=0 -x=1 +y=2 -y=3 +z=4 -z=5; each face (a, b, c) counter-clockwise seen from outside.
  m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  for (int i = 0; i < 6; ++i) m.bounds.extend(Vec3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]));
  return m;
}

Scene sceneOf(Mesh mesh, const std::vector<Mat4d>& placements) {
  Scene s;
  s.meshes.push_back(std::move(mesh));
  uint32_t id = 0;
  for (const Mat4d& m : placements) {
    Instance in;
    in.mesh = 0;
    in.roomFromModel = m;
    in.mirrored = glm::determinant(m) < 0;
    in.firstPrimitiveId = id;
    id += s.meshes[0].triangleCount();
    s.instances.push_back(in);
  }
  return s;
}

TEST(ScenePicker, WatertightThroughEdgesAndVertices) {
  const Scene s = sceneOf(octahedron(), {Mat4d(1.0)});
  const ScenePicker picker(s);
  // From the centre through every vertex and every edge midpoint: each must hit (a ray through a
  // shared edge or vertex must not slip between the triangles), at the exact distance.
  const std::vector<Vec3d> verts = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  int rays = 0;
  for (std::size_t a = 0; a < verts.size(); ++a) {
    auto h = picker.pick(Vec3d(0.0), verts[a]);
    ASSERT_TRUE(h) << "vertex " << a;
    EXPECT_NEAR(h->distance, 1.0, 1e-15);
    EXPECT_TRUE(h->backFace);  // from inside, the outward faces are seen from behind
    for (std::size_t b = a + 1; b < verts.size(); ++b) {
      if (glm::dot(verts[a], verts[b]) != 0.0) continue;  // opposite vertices share no edge
      const Vec3d mid = 0.5 * (verts[a] + verts[b]);
      auto e = picker.pick(Vec3d(0.0), mid);
      ASSERT_TRUE(e) << "edge " << a << "-" << b;
      EXPECT_NEAR(e->distance, 1.0, 1e-15);
      ++rays;
    }
  }
  EXPECT_EQ(rays, 12);
  // Random directions from an off-centre interior point: every one hits exactly one surface
  // point on the octahedron |x| + |y| + |z| = 1.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const Vec3d o(0.1, -0.2, 0.05);
  for (int i = 0; i < 20000; ++i) {
    const Vec3d d(n(rng), n(rng), n(rng));
    auto h = picker.pick(o, d);
    ASSERT_TRUE(h) << "ray " << i;
    EXPECT_NEAR(std::abs(h->point.x) + std::abs(h->point.y) + std::abs(h->point.z), 1.0, 1e-12);
  }
}

TEST(ScenePicker, NearestInstanceThroughTransformsAndMirrors) {
  Mat4d near(1.0), far(1.0), mirrored(1.0);
  near[3] = Vec4d(0, 0, -3, 1);
  far = glm::scale(Mat4d(1.0), Vec3d(2.0));
  far[3] = Vec4d(0, 0, -10, 1);
  mirrored[0][0] = -1;  // x mirrored
  mirrored[3] = Vec4d(5, 0, -3, 1);
  const Scene s = sceneOf(octahedron(), {far, near, mirrored});
  const ScenePicker picker(s);
  auto h = picker.pick(Vec3d(0.0), Vec3d(0, 0, -1));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->instance, 1u);  // the nearer one, though listed second
  EXPECT_NEAR(h->distance, 2.0, 1e-12);
  EXPECT_FALSE(h->backFace);
  EXPECT_EQ(h->primitiveId, s.instances[1].firstPrimitiveId + h->triangle);
  // Past the near one (max distance short of it): nothing; long enough: the scaled far one at 8.
  EXPECT_FALSE(picker.pick(Vec3d(0.0), Vec3d(0, 0, -1), 1.9));
  auto f = picker.pick(Vec3d(0, 0, -5.5), Vec3d(0, 0, -1));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->instance, 0u);
  EXPECT_NEAR(f->distance, 2.5, 1e-12);
  // A mirrored instance keeps its model's front faces as front (as the rasterizer does).
  auto m = picker.pick(Vec3d(5, 0, 0), Vec3d(0, 0, -1));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->instance, 2u);
  EXPECT_FALSE(m->backFace);
  EXPECT_NEAR(m->normal.z, 1.0 / std::sqrt(3.0), 1e-12);  // faces the ray's origin
  // Misses and bad rays.
  EXPECT_FALSE(picker.pick(Vec3d(0.0), Vec3d(0, 1, 0)));
  EXPECT_FALSE(picker.pick(Vec3d(0.0), Vec3d(0.0)));
  EXPECT_FALSE(picker.pick(Vec3d(std::nan(""), 0, 0), Vec3d(0, 0, -1)));
}

// Whether the scene point p lies in the plane of primitive `id` (relative 1e-9).
bool onTrianglePlane(const Scene& scene, uint32_t id, const Vec3d& p) {
  for (const Instance& in : scene.instances) {
    const Mesh& m = scene.meshes[in.mesh];
    if (id < in.firstPrimitiveId || id >= in.firstPrimitiveId + m.triangleCount()) continue;
    const uint32_t* t = &m.indices[3 * (id - in.firstPrimitiveId)];
    Vec3d v[3];
    for (int j = 0; j < 3; ++j)
      v[j] = Vec3d(in.roomFromModel * Vec4d(m.positions[3 * t[j]], m.positions[3 * t[j] + 1], m.positions[3 * t[j] + 2], 1.0));
    const Vec3d n = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    return std::abs(glm::dot(n, p - v[0])) <= 1e-9 * (1.0 + glm::length(p));
  }
  return false;
}

// The rasterizer's id buffer is the reference: a pick through a pixel centre away from triangle
// edges (its 3x3 neighbourhood shows one id) hits that pixel's triangle, at the depth it wrote.
TEST(ScenePicker, AgreesWithTheRasterizersIdsThroughPixelCentres) {
  const DisplayConfig display = loadDisplayConfig(CAVERN_SOURCE_DIR "/display_configs/cave4.json");
  const Scene scene = makeDefaultScene(display.up);
  const ScenePicker picker(scene);
  FrameRenderer renderer(display, scene);
  Frame frame;
  const Pose head{Vec3d(0.3, 0.1, 0.4), Quatd(1, 0, 0, 0)};
  renderer.render(head, frame);
  int compared = 0, agreed = 0, background = 0, ties = 0;
  for (const WallEyeView& v : frame.views) {
    const Screen& screen = display.walls[v.wall].screen;
    const int w = v.target.width, h = v.target.height;
    for (int y = 1; y < h - 1; y += 7)
      for (int x = 1; x < w - 1; x += 7) {
        const uint32_t id = v.target.id[y * w + x];
        bool interior = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) interior &= v.target.id[(y + dy) * w + x + dx] == id;
        if (!interior) continue;
        const Vec3d pixel = screen.lowerLeft + ((x + 0.5) / w) * (screen.lowerRight - screen.lowerLeft) +
                            ((h - y - 0.5) / h) * (screen.upperLeft - screen.lowerLeft);
        const Vec3d dir = pixel - v.view.eyeInRoom;
        auto hit = picker.pick(v.view.eyeInRoom, dir);
        if (id == raster::NO_PRIMITIVE) {
          background += !hit.has_value();
          ++compared;
          agreed += !hit.has_value();
          continue;
        }
        ++compared;
        if (!hit) continue;
        if (hit->primitiveId != id) {
          // Only a coplanar tie may differ (the floor grid's crossing strips overlap): the
          // rasterizer's triangle must then contain the picked point in its plane.
          ties += onTrianglePlane(scene, id, hit->point);
          continue;
        }
        // Reversed-Z depth is n / w_eye: the hit's distance along the view axis must match.
        const double eyeDepth = -Vec3d(v.view.eyeFromRoom * Vec4d(hit->point, 1.0)).z;
        const double rasterDepth = v.view.nearPlane / v.target.depth[y * w + x];
        agreed += std::abs(eyeDepth - rasterDepth) <= 1e-4 * rasterDepth;
      }
  }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(background, 0);
  EXPECT_EQ(agreed + ties, compared);
  EXPECT_LE(ties, 4);
}

}  // namespace
}  // namespace cavern
