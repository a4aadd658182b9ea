// The oracle's own parts against first principles: BVH against brute force, watertightness at
// shared vertices and edges, facing and mirroring, the near plane, pixel centres, edge proximity.
#include <gtest/gtest.h>

#include <random>

#include "EdgeProximity.h"
#include "RayCaster.h"
#include "WatertightTriangle.h"

namespace cavern::oracle {
namespace {

SceneMaterial material(bool doubleSided) {
  SceneMaterial m;
  m.doubleSided = doubleSided;
  return m;
}

// A scene of one mesh (float positions as given) placed once.
Scene oneMeshScene(const std::vector<float>& positions, const std::vector<uint32_t>& indices, bool doubleSided,
                   const Mat4d& roomFromModel = Mat4d(1.0)) {
  Scene s;
  s.materials = {material(doubleSided)};
  Mesh m;
  m.positions = positions;
  m.normals.assign(positions.size(), 0.0f);
  m.indices = indices;
  m.material = 0;
  for (size_t i = 0; i + 2 < positions.size(); i += 3)
    m.bounds.extend(Vec3d(positions[i], positions[i + 1], positions[i + 2]));
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = 0;
  inst.roomFromModel = roomFromModel;
  inst.mirrored = glm::determinant(Mat3d(roomFromModel)) < 0.0;
  inst.firstPrimitiveId = 100;
  s.instances.push_back(inst);
  return s;
}

TEST(OracleRayCaster, BvhFindsTheSameTwoNearestHitsAsBruteForce) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  for (uint32_t i = 0; i < 3000; ++i) {
    const Vec3f c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      const Vec3f p = c + 0.15f * Vec3f(u(rng), u(rng), u(rng));
      pos.insert(pos.end(), {p.x, p.y, p.z});
      idx.push_back(3 * i + k);
    }
  }
  for (bool doubleSided : {false, true}) {
    const Scene scene = oneMeshScene(pos, idx, doubleSided);
    const RayCaster caster(scene);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    int hits = 0;
    for (int r = 0; r < 2000; ++r) {
      const Vec3d o = 2.5 * glm::normalize(Vec3d(d(rng), d(rng), d(rng)));
      const Vec3d dir = Vec3d(0.6 * d(rng), 0.6 * d(rng), 0.6 * d(rng)) - o;
      const double tMin = 0.1;
      const RayHits fast = caster.cast(o, dir, tMin);
      RayHits slow;
      const WatertightRay ray(o, dir);
      for (const OracleTriangle& t : caster.triangles()) {
        if (!t.doubleSided && !(glm::dot(t.frontNormal, o - t.v0) > 0.0)) continue;
        const TriangleHit h = intersectWatertight(ray, t.v0, t.v1, t.v2);
        if (!h.hit || h.t < tMin) continue;
        if (h.t < slow.nearestT) {
          slow.secondT = slow.nearestT;
          slow.secondId = slow.nearestId;
          slow.nearestT = h.t;
          slow.nearestId = t.primitiveId;
        } else if (h.t < slow.secondT) {
          slow.secondT = h.t;
          slow.secondId = t.primitiveId;
        }
      }
      ASSERT_EQ(fast.nearestId, slow.nearestId) << "ray " << r;
      ASSERT_EQ(fast.nearestT, slow.nearestT) << "ray " << r;
      ASSERT_EQ(fast.secondT, slow.secondT) << "ray " << r;
      hits += fast.nearestId != NO_HIT;
    }
    EXPECT_GT(hits, 1000);
  }
}

TEST(OracleRayCaster, RaysThroughSharedVerticesAndEdgesNeverSlipThrough) {
  // A jittered 40 x 40 grid of quads (two triangles each) in z ~ 0, single-sided facing +z.
  const int n = 40;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = (i + (i % n ? jitter(rng) : 0.0f)) / n - 0.5f, y = (j + (j % n ? jitter(rng) : 0.0f)) / n - 0.5f;
      pos.insert(pos.end(), {x, y, 0.01f * jitter(rng)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2)
        idx.insert(idx.end(), {a, b, d, a, d, c});
      else
        idx.insert(idx.end(), {a, b, c, b, d, c});
    }
  const Scene scene = oneMeshScene(pos, idx, false);
  const RayCaster caster(scene);
  std::uniform_real_distribution<double> o(-1.0, 1.0);
  int rays = 0, misses = 0;
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i;
      const Vec3d v(pos[3 * a], pos[3 * a + 1], pos[3 * a + 2]);
      const uint32_t b = a + 1;
      const Vec3d w(pos[3 * b], pos[3 * b + 1], pos[3 * b + 2]);
      for (const Vec3d& target : {v, 0.5 * (v + w)}) {
        const Vec3d origin(o(rng), o(rng), 0.5 + 0.5 * o(rng) + 0.6);
        ++rays;
        misses += caster.cast(origin, target - origin, 0.0).nearestId == NO_HIT;
      }
    }
  EXPECT_EQ(misses, 0) << "of " << rays << " rays aimed at interior vertices and edge midpoints";
}

TEST(OracleRayCaster, BackFacesAreCulledAndMirroringFlipsTheFront) {
  // Counter-clockwise seen from +z, at z = -1.
  const std::vector<float> tri = {-1, -1, -1, 1, -1, -1, 0, 1, -1};
  const std::vector<uint32_t> idx = {0, 1, 2};
  const Vec3d front(0.0, 0.0, 0.0), back(0.0, 0.0, -2.0);
  const Vec3d towardsBack(0.0, 0.0, -1.0), towardsFront(0.0, 0.0, 1.0);
  auto hits = [&](const Scene& s, RayCasterOptions opts, const Vec3d& o, const Vec3d& d) {
    return RayCaster(s, opts).cast(o, d, 0.0).nearestId != NO_HIT;
  };
  const Scene single = oneMeshScene(tri, idx, false);
  EXPECT_TRUE(hits(single, {}, front, towardsBack));
  EXPECT_FALSE(hits(single, {}, back, towardsFront));
  const Scene twoSided = oneMeshScene(tri, idx, true);
  EXPECT_TRUE(hits(twoSided, {}, front, towardsBack));
  EXPECT_TRUE(hits(twoSided, {}, back, towardsFront));
  // Mirrored in x: clockwise seen from +z, yet still front-facing there (Instance::mirrored).
  Mat4d mirrorX(1.0);
  mirrorX[0][0] = -1.0;
  const Scene mirrored = oneMeshScene(tri, idx, false, mirrorX);
  ASSERT_TRUE(mirrored.instances[0].mirrored);
  EXPECT_TRUE(hits(mirrored, {}, front, towardsBack));
  EXPECT_FALSE(hits(mirrored, {}, back, towardsFront));
  RayCasterOptions ignoreMirror;
  ignoreMirror.honourMirrored = false;
  EXPECT_FALSE(hits(mirrored, ignoreMirror, front, towardsBack));
  EXPECT_TRUE(hits(mirrored, ignoreMirror, back, towardsFront));
}

// A 2 m x 1 m wall in z = 0 at 40 x 20 pixels, the eye 1 m in front of its centre.
WallPixels testWall() {
  const auto screen = Screen::fromCorners(Vec3d(-1, -0.5, 0), Vec3d(1, -0.5, 0), Vec3d(-1, 0.5, 0));
  return WallPixels::fromScreen(*screen, 40, 20);
}

TEST(OracleRayCaster, PixelCentresStartAtTheTopLeftAndProjectBack) {
  const WallPixels w = testWall();
  const Vec3d c00 = w.pixelCentre(0, 0);
  EXPECT_DOUBLE_EQ(c00.x, -1.0 + 0.5 * 2.0 / 40);
  EXPECT_DOUBLE_EQ(c00.y, 0.5 - 0.5 * 1.0 / 20);
  const Vec3d eye(0.3, -0.2, 1.0);
  for (int y = 0; y < 20; y += 7)
    for (int x = 0; x < 40; x += 9) {
      const Vec3d p = eye + 1.7 * (w.pixelCentre(x, y) - eye);  // beyond the wall on the same ray
      const Vec2d px = w.project(eye, p);
      EXPECT_NEAR(px.x, x + 0.5, 1e-12);
      EXPECT_NEAR(px.y, y + 0.5, 1e-12);
    }
}

TEST(OracleRayCaster, HitsBeforeTheNearPlaneAreIgnored) {
  // Two double-sided quads covering the view: 0.02 m and 0.5 m from the eye along -z.
  const std::vector<float> quads = {-5, -5, 0.98f, 5, -5, 0.98f, 5, 5, 0.98f, -5, 5, 0.98f,
                                    -5, -5, 0.5f,  5, -5, 0.5f,  5, 5, 0.5f,  -5, 5, 0.5f};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  const Scene scene = oneMeshScene(quads, idx, true);
  const RayCaster caster(scene);
  const WallPixels w = testWall();
  const Vec3d eye(0.0, 0.0, 1.0);
  const OracleImage withNear = caster.castWall(w, eye, 0.03);
  const OracleImage withoutNear = caster.castWall(w, eye, 0.01);
  for (size_t i = 0; i < withNear.id.size(); ++i) {
    ASSERT_TRUE(withNear.id[i] == 102 || withNear.id[i] == 103) << i;
    ASSERT_TRUE(withoutNear.id[i] == 100 || withoutNear.id[i] == 101) << i;
    ASSERT_NEAR(withoutNear.nearestT[i], 1.0 - double(0.98f), 1e-12);
  }
}

TEST(OracleEdgeProximity, MarksCentresWithinTheRadiusOnly) {
  const WallPixels w = testWall();
  const double r = EDGE_RADIUS_PX;
  auto marked = [&](Vec2d a, Vec2d b) {
    EdgeProximity e(w, Vec3d(0, 0, 1), 0.01, r);
    e.addSegment(a, b);
    std::vector<std::pair<int, int>> out;
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x)
        if (e.near(x, y)) out.emplace_back(x, y);
    return out;
  };
  // Through the centres of column 10, rows 2..12 (the segment ends on the centres of rows 2 and 12).
  auto m = marked({10.5, 2.5}, {10.5, 12.5});
  ASSERT_EQ(m.size(), 11u);
  EXPECT_EQ(m.front(), std::make_pair(10, 2));
  EXPECT_EQ(m.back(), std::make_pair(10, 12));
  EXPECT_EQ(marked({10.5 + 0.999 * r, 2.5}, {10.5 + 0.999 * r, 12.5}).size(), 11u);
  EXPECT_TRUE(marked({10.5 + 1.001 * r, 2.5}, {10.5 + 1.001 * r, 12.5}).empty());
  // A diagonal through the centres (k + 0.5, k + 0.5), k = 0..19, shallow ones between them.
  EXPECT_EQ(marked({0.5, 0.5}, {19.5, 19.5}).size(), 20u);
  EXPECT_EQ(marked({-3.0, 0.5}, {50.0, 0.5}).size(), 40u);  // clipped to the image
  EXPECT_TRUE(marked({0.0, 0.0}, {40.0, 1.0 - 1e-3}).size() <= 2u);
}

TEST(OracleEdgeProximity, ClipsTrianglesAtTheNearPlaneAndKeepsTheCutAsAnEdge) {
  const WallPixels w = testWall();
  const Vec3d eye(0.0, 0.0, 1.0);
  // A triangle reaching from behind the eye (z = 1.5) to beyond the wall; near distance 0.5:
  // what is left lies at z <= 0.5, and the cut at z = 0.5 is an edge of what is drawn.
  EdgeProximity e(w, eye, 0.5, EDGE_RADIUS_PX);
  e.addTriangle(Vec3d(-0.25, 0.0, 1.5), Vec3d(0.25, 0.0, 1.5), Vec3d(0.0, 0.0, -1.0));
  // The triangle lies in the plane y = 0, through the eye: it projects onto the wall's row
  // y = 0 (pixel y 10.0), which no pixel centre is within 1/256 px of.
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) EXPECT_FALSE(e.near(x, y));
  // One in the plane y = yCut whose near-plane cut (z = 0.5, half way to the wall) runs along
  // the rays through the centres of row 4, across the whole wall.
  const double rowWallY = 0.5 - (4.5 / 20.0);  // wall y of row 4's centres
  const double yCut = rowWallY * 0.5;          // the same rays, half way from the eye
  EdgeProximity f(w, eye, 0.5, EDGE_RADIUS_PX);
  f.addTriangle(Vec3d(-3.0, yCut, 0.5 + 1.0), Vec3d(3.0, yCut, 0.5 + 1.0), Vec3d(0.0, yCut, 0.5 - 1.0));
  int row4 = 0;
  for (int x = 0; x < w.width; ++x) row4 += f.near(x, 4);
  EXPECT_EQ(row4, w.width);
}

}  // namespace
}  // namespace cavern::oracle
