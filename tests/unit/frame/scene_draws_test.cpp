// Tests per-view draw construction: double-precision placement, the scene's lights in eye space,
// and culling: every triangle a view can see survives (long-double brute force), and images and
// id buffers are bit-identical to those of the whole scene drawn uncut.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>

#include "SphereMesh.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/math/Quaternion.h"
#include "cavern/raster/Rasterizer.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/GltfLoader.h"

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

// ---- Culling ------------------------------------------------------------------------------

using Real = long double;
using RealMat = std::array<std::array<Real, 4>, 4>;  // [column][row], like glm
using RealVec = std::array<Real, 4>;

RealMat real(const Mat4d& m) {
  RealMat r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r[c][k] = m[c][k];
  return r;
}
RealMat operator*(const RealMat& a, const RealMat& b) {
  RealMat r{};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 4; ++i) r[c][k] += a[i][k] * b[c][i];
  return r;
}
RealVec operator*(const RealMat& a, const RealVec& v) {
  RealVec r{};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i) r[k] += a[i][k] * v[i];
  return r;
}

// True when some part of the triangle (clip coordinates) is inside the near and side planes:
// Sutherland-Hodgman in homogeneous coordinates, long double.
bool partlyInsideFrustum(const std::array<RealVec, 3>& tri) {
  std::vector<RealVec> poly(tri.begin(), tri.end()), next;
  auto distance = [](int plane, const RealVec& v) {
    switch (plane) {
      case 0: return v[3] - v[2];  // near (reversed-Z: z/w <= 1)
      case 1: return v[3] + v[0];
      case 2: return v[3] - v[0];
      case 3: return v[3] + v[1];
      default: return v[3] - v[1];
    }
  };
  bool allInside = true;
  for (int plane = 0; plane < 5; ++plane) {
    int in = 0;
    for (const RealVec& v : tri) in += distance(plane, v) >= 0;
    if (in == 0) return false;
    allInside &= in == 3;
  }
  if (allInside) return true;
  for (int plane = 0; plane < 5 && !poly.empty(); ++plane) {
    next.clear();
    for (size_t i = 0; i < poly.size(); ++i) {
      const RealVec& a = poly[i];
      const RealVec& b = poly[(i + 1) % poly.size()];
      const Real da = distance(plane, a), db = distance(plane, b);
      if (da >= 0) next.push_back(a);
      if ((da >= 0) != (db >= 0)) {
        const Real t = da / (da - db);
        RealVec p;
        for (int k = 0; k < 4; ++k) p[k] = a[k] + t * (b[k] - a[k]);
        next.push_back(p);
      }
    }
    poly.swap(next);
  }
  return poly.size() >= 3;
}

const DisplayConfig& cave4() {
  static const DisplayConfig d = loadDisplayConfig(CAVERN_SOURCE_DIR "/display_configs/cave4.json");
  return d;
}

const char* const ENGINE_GLB = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

// 2CylinderEngine in the default placement (1 m box at the room origin), loaded once; null when
// the assimp test models are not installed.
const Scene* engineScene() {
  static const std::unique_ptr<Scene> scene = []() -> std::unique_ptr<Scene> {
    if (!std::filesystem::exists(ENGINE_GLB)) return nullptr;
    return std::make_unique<Scene>(loadGltf(ENGINE_GLB, Placement{}));
  }();
  return scene.get();
}

const Scene& defaultScene() {
  static const Scene scene = makeDefaultScene();
  return scene;
}

// Every visible (wall, eye) view of cave4 for the default head and `heads` more: random heads
// inside the CAVE, and `outside` (0 to 4) of these: an eye beyond the CAVE's open back, one
// beside it, one inside the model at the origin, one above the CAVE.
std::vector<ViewSpec> caveViews(int heads, uint64_t seed, int outside) {
  const DisplayConfig& d = cave4();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> poses = {d.viewer.defaultHead};
  for (int i = 0; i < heads; ++i)
    poses.push_back(Pose{Vec3d(1.3 * u(rng), 0.1 + 0.9 * u(rng), 1.3 * u(rng)), quatFromAxisAngle(Vec3d(0, 1, 0), 3.0 * u(rng))});
  const Vec3d away[4] = {Vec3d(0.4, 0.3, 4.0), Vec3d(3.5, -0.5, 2.5), Vec3d(-0.02, 0.03, 0.05), Vec3d(0.3, 6.0, 0.2)};
  for (int i = 0; i < std::min(outside, 4); ++i) poses.push_back(Pose{away[i], quatFromAxisAngle(Vec3d(0, 1, 0), u(rng))});
  std::vector<ViewSpec> views;
  for (const Pose& head : poses) {
    const Viewer viewer{head, d.viewer.eyes};
    for (const WallConfig& wall : d.walls)
      for (Eye e : viewer.eyes.eyes()) {
        const ViewSpec v = computeViewSpec(d.screenInRoom(wall, head), viewer.eyeInRoom(e), e, d.viewer.nearCap);
        if (v.visible) views.push_back(v);
      }
  }
  return views;
}

struct CullCounts {
  uint64_t total = 0, needed = 0, kept = 0;
};

// Checks one view's culled draw list against the scene, triangle by triangle, and counts.
// Every triangle that is partly inside the frustum and (single-sided materials) front-facing
// from the eye, in long double, must be in a draw; every draw must carry the mesh's own
// triangles with the instance's primitive ids, matrices and material, in scene order.
void checkAgainstBruteForce(const Scene& scene, const SceneDraws& draws, const ViewSpec& view, CullCounts& counts) {
  std::vector<raster::DrawItem> culled, whole;
  draws.build(view, culled);
  draws.build(view, whole, DrawCulling{false, false});
  // Which instance a primitive id belongs to (ids increase in instance order).
  std::vector<std::pair<uint32_t, uint32_t>> firstIds;  // (firstPrimitiveId, instance)
  std::vector<size_t> wholeDraw(scene.instances.size(), SIZE_MAX);
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (inst.mesh < 0 || scene.meshes[inst.mesh].indices.empty()) continue;
    wholeDraw[i] = firstIds.size();
    firstIds.emplace_back(inst.firstPrimitiveId, i);
  }
  ASSERT_EQ(whole.size(), firstIds.size());
  std::vector<std::vector<bool>> kept(scene.instances.size());
  for (uint32_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].mesh >= 0) kept[i].assign(scene.meshes[scene.instances[i].mesh].triangleCount(), false);
  uint64_t previous = 0;
  bool first = true;
  for (const raster::DrawItem& d : culled) {
    auto it = std::upper_bound(firstIds.begin(), firstIds.end(), std::make_pair(d.firstPrimitiveId, UINT32_MAX));
    ASSERT_NE(it, firstIds.begin());
    const uint32_t instance = std::prev(it)->second;
    const Instance& inst = scene.instances[instance];
    const Mesh& mesh = scene.meshes[inst.mesh];
    const uint32_t firstTriangle = d.firstPrimitiveId - inst.firstPrimitiveId;
    ASSERT_LE(firstTriangle + d.triangleCount, mesh.triangleCount());
    // Scene order: instance, then triangle.
    const uint64_t key = (uint64_t(instance) << 32) | firstTriangle;
    EXPECT_TRUE(first || key > previous);
    first = false;
    previous = key + d.triangleCount - 1;
    for (uint32_t t = 0; t < d.triangleCount; ++t) {
      kept[instance][firstTriangle + t] = true;
      for (int k = 0; k < 3; ++k) {
        const uint32_t local = d.indices[3 * t + k], original = mesh.indices[3 * (firstTriangle + t) + k];
        ASSERT_LT(local, d.vertexCount);
        for (int a = 0; a < 3; ++a) {
          ASSERT_EQ(d.positions[3 * local + a], mesh.positions[3 * original + a]);
          if (d.normals) {
            ASSERT_EQ(d.normals[3 * local + a], mesh.normals[3 * original + a]);
          }
        }
        ASSERT_EQ(d.normals == nullptr, mesh.normals.empty());
        ASSERT_EQ(d.uvs == nullptr, mesh.uvs.empty());
        for (int a = 0; d.uvs && a < 2; ++a) ASSERT_EQ(d.uvs[2 * local + a], mesh.uvs[2 * original + a]);
      }
    }
    const raster::DrawItem& w = whole[wholeDraw[instance]];
    EXPECT_EQ(d.eyeFromModel, w.eyeFromModel);
    ASSERT_TRUE(d.clipFromModel && w.clipFromModel);
    EXPECT_EQ(*d.clipFromModel, *w.clipFromModel);
    EXPECT_EQ(d.eyeNormalFromModel, w.eyeNormalFromModel);
    EXPECT_EQ(d.mirrored, w.mirrored);
    EXPECT_EQ(d.material.baseColour, w.material.baseColour);
    EXPECT_EQ(d.material.baseColourTexture, w.material.baseColourTexture);
    EXPECT_EQ(d.material.doubleSided, w.material.doubleSided);
    EXPECT_EQ(d.material.unlit, w.material.unlit);
    EXPECT_EQ(d.material.specular, w.material.specular);
    EXPECT_EQ(d.material.shininess, w.material.shininess);
  }

  const RealMat clipFromRoom = real(view.clipFromEye) * real(view.eyeFromRoom);
  const RealVec eye{view.eyeInRoom.x, view.eyeInRoom.y, view.eyeInRoom.z, 1};
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (wholeDraw[i] == SIZE_MAX) continue;
    const Mesh& mesh = scene.meshes[inst.mesh];
    const RealMat roomFromModel = real(inst.roomFromModel);
    const RealMat clipFromModel = clipFromRoom * roomFromModel;
    const Real det = roomFromModel[0][0] * (roomFromModel[1][1] * roomFromModel[2][2] - roomFromModel[2][1] * roomFromModel[1][2]) -
                     roomFromModel[1][0] * (roomFromModel[0][1] * roomFromModel[2][2] - roomFromModel[2][1] * roomFromModel[0][2]) +
                     roomFromModel[2][0] * (roomFromModel[0][1] * roomFromModel[1][2] - roomFromModel[1][1] * roomFromModel[0][2]);
    const bool singleSided = !whole[wholeDraw[i]].material.doubleSided;
    std::vector<RealVec> clipOf(mesh.vertexCount()), roomOf(mesh.vertexCount());
    for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
      const RealVec model{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2], 1};
      clipOf[v] = clipFromModel * model;
      roomOf[v] = roomFromModel * model;
    }
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
      ++counts.total;
      std::array<RealVec, 3> clip, room;
      for (int k = 0; k < 3; ++k) {
        clip[k] = clipOf[mesh.indices[3 * t + k]];
        room[k] = roomOf[mesh.indices[3 * t + k]];
      }
      if (!partlyInsideFrustum(clip)) continue;
      if (singleSided) {
        Real e1[3], e2[3], toEye[3];
        for (int a = 0; a < 3; ++a) {
          e1[a] = room[1][a] - room[0][a];
          e2[a] = room[2][a] - room[0][a];
          toEye[a] = eye[a] - room[0][a];
        }
        const Real n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const Real facing = (n[0] * toEye[0] + n[1] * toEye[1] + n[2] * toEye[2]) * (det < 0 ? -1 : 1);
        if (!(facing > 0)) continue;
      }
      ++counts.needed;
      EXPECT_TRUE(kept[i][t]) << "instance " << i << " (" << inst.node << ") triangle " << t << " culled, eye "
                              << view.eyeInRoom.x << " " << view.eyeInRoom.y << " " << view.eyeInRoom.z;
      if (!kept[i][t]) return;
    }
    counts.kept += std::count(kept[i].begin(), kept[i].end(), true);
  }
}

// A closed UV sphere of radius r, counter-clockwise seen from outside, with normals.
Mesh sphereMesh(int slices, int stacks, float r, int material) {
  Mesh m = frametest::uvSphere(slices, stacks, r);
  m.name = "sphere";
  m.material = material;
  return m;
}

Mat4d placed(const Vec3d& at, double degrees, const Vec3d& axis, const Vec3d& scale) {
  Mat4d s(1.0);
  for (int k = 0; k < 3; ++k) s[k][k] = scale[k];
  Mat4d m = Pose{at, quatFromAxisAngle(glm::normalize(axis), degrees * 3.14159265358979 / 180.0)}.matrix() * s;
  return m;
}

// Spheres (many clusters each) placed plain, mirrored (one axis and three), stretched, double-
// sided, behind the walls and around the head.
Scene mirroredScene() {
  Scene s;
  s.source = "<mirrored spheres>";
  SceneMaterial single;
  single.baseColour = Vec4f(0.8f, 0.6f, 0.4f, 1.0f);
  SceneMaterial twoSided = single;
  twoSided.doubleSided = true;
  s.materials = {single, twoSided};
  s.meshes = {sphereMesh(64, 32, 0.3f, 0), sphereMesh(48, 24, 0.25f, 1)};
  struct P {
    int mesh;
    Mat4d roomFromModel;
    const char* node;
  };
  const std::vector<P> placedList = {
      {0, placed({0.0, 0.2, -0.6}, 0, {0, 1, 0}, {1, 1, 1}), "plain"},
      {0, placed({-0.7, 0.3, -0.9}, 30, {1, 2, 0}, {-1, 1, 1}), "mirrored x"},
      {0, placed({0.7, -0.2, -0.8}, -50, {0, 1, 1}, {-1, -0.5, -2}), "mirrored xyz, stretched"},
      {0, placed({0.1, 0.7, 0.9}, 80, {1, 0, 1}, {1.5, -0.4, 1}), "mirrored y beside the head"},
      {1, placed({0.5, 0.5, -1.0}, 10, {0, 0, 1}, {-1, 1, 1}), "double-sided, mirrored"},
      {0, placed({0.2, 0.0, -3.0}, 0, {0, 1, 0}, {2, 2, 2}), "behind the front wall"},
      {0, placed({-2.6, -0.4, 0.2}, 0, {0, 1, 0}, {-1, 1, 1}), "behind the left wall, mirrored"},
  };
  uint32_t id = 0;
  for (const P& p : placedList) {
    Instance inst;
    inst.mesh = p.mesh;
    inst.roomFromModel = p.roomFromModel;
    inst.mirrored = glm::determinant(Mat3d(p.roomFromModel)) < 0;
    inst.firstPrimitiveId = id;
    inst.node = p.node;
    id += s.meshes[p.mesh].triangleCount();
    s.instances.push_back(inst);
  }
  return s;
}

CullCounts bruteForce(const Scene& scene, const std::vector<ViewSpec>& views) {
  const SceneDraws draws(scene);
  CullCounts counts;
  for (const ViewSpec& v : views) checkAgainstBruteForce(scene, draws, v, counts);
  std::printf("[ culling  ] %s: %zu views, triangles per view: %.0f in the scene, %.0f visible and front-facing, %.0f drawn\n",
              scene.source.c_str(), views.size(), double(counts.total) / views.size(), double(counts.needed) / views.size(),
              double(counts.kept) / views.size());
  return counts;
}

TEST(SceneDrawsCulling, KeepsEveryVisibleFrontFacingTriangleOfTheDefaultScene) {
  const CullCounts c = bruteForce(defaultScene(), caveViews(2, 11, 4));
  EXPECT_LT(c.kept, c.total);
}

TEST(SceneDrawsCulling, KeepsEveryVisibleFrontFacingTriangleOfMirroredInstances) {
  const CullCounts c = bruteForce(mirroredScene(), caveViews(2, 12, 4));
  // Culling works on the mirrored spheres too: well under 3/4 of the triangles survive.
  EXPECT_LT(c.kept, c.total * 3 / 4);
}

TEST(SceneDrawsCulling, KeepsEveryVisibleFrontFacingTriangleOf2CylinderEngine) {
  const Scene* engine = engineScene();
  ASSERT_NE(engine, nullptr) << ENGINE_GLB << " is missing (scripts/install-deps.sh installs assimp-testmodels)";
  const CullCounts c = bruteForce(*engine, caveViews(0, 13, 3));
  EXPECT_LT(c.kept, c.total / 2);
}

// Renders each view with the culled, clustered draws and with the whole scene (one uncut draw
// per instance) and requires bit-identical colour, depth and ids, and the same triangles drawn.
void expectIdenticalImages(const Scene& scene, const std::vector<ViewSpec>& views, int width, int height) {
  const SceneDraws draws(scene);
  raster::Rasterizer rasterizer;
  std::vector<raster::DrawItem> culled, whole;
  raster::Target a, b;
  uint64_t inCulled = 0, inWhole = 0, fragments = 0;
  for (const ViewSpec& v : views) {
    draws.build(v, culled);
    draws.build(v, whole, DrawCulling{false, false});
    const raster::View rv = rasterView(v, width, height, draws.lights(v), scene.background);
    raster::Stats sa, sb;
    rasterizer.render(rv, culled, a, &sa);
    rasterizer.render(rv, whole, b, &sb);
    ASSERT_EQ(a.colour.size(), b.colour.size());
    size_t colour = 0, depth = 0, id = 0;
    for (size_t i = 0; i < a.colour.size(); ++i) {
      colour += a.colour[i] != b.colour[i];
      depth += std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
      id += a.id[i] != b.id[i];
    }
    EXPECT_EQ(colour, 0u) << scene.source << ", eye " << v.eyeInRoom.x << " " << v.eyeInRoom.y << " " << v.eyeInRoom.z;
    EXPECT_EQ(depth, 0u);
    EXPECT_EQ(id, 0u);
    EXPECT_EQ(sa.trianglesRasterized, sb.trianglesRasterized);
    EXPECT_EQ(sa.fragmentsShaded, sb.fragmentsShaded);
    fragments += sb.fragmentsShaded;
    inCulled += sa.trianglesIn;
    inWhole += sb.trianglesIn;
  }
  EXPECT_GT(fragments, 0u);  // the views see something
  std::printf("[ culling  ] %s at %dx%d: %zu views, triangles into the rasterizer per view %.0f (whole scene %.0f)\n",
              scene.source.c_str(), width, height, views.size(), double(inCulled) / views.size(),
              double(inWhole) / views.size());
}

TEST(SceneDrawsCulling, ImagesAndIdsAreBitIdenticalToTheWholeSceneDefaultScene) {
  expectIdenticalImages(defaultScene(), caveViews(2, 21, 4), 256, 192);
}

TEST(SceneDrawsCulling, ImagesAndIdsAreBitIdenticalToTheWholeSceneMirroredInstances) {
  expectIdenticalImages(mirroredScene(), caveViews(3, 22, 4), 256, 192);
}

TEST(SceneDrawsCulling, ImagesAndIdsAreBitIdenticalToTheWholeScene2CylinderEngine) {
  const Scene* engine = engineScene();
  ASSERT_NE(engine, nullptr) << ENGINE_GLB << " is missing (scripts/install-deps.sh installs assimp-testmodels)";
  // The default head (four walls, two eyes) and an eye inside the model.
  std::vector<ViewSpec> views = caveViews(0, 23, 0);
  const std::vector<ViewSpec> inside = caveViews(0, 24, 3);
  views.push_back(inside.back());
  expectIdenticalImages(*engine, views, 256, 192);
}

TEST(SceneDrawsCulling, TheWholeSceneOptionGivesOneUncutDrawPerInstance) {
  const Scene& scene = defaultScene();
  const SceneDraws draws(scene);
  std::vector<raster::DrawItem> whole;
  const ViewSpec v = caveViews(0, 1, 0).front();
  draws.build(v, whole, DrawCulling{false, false});
  ASSERT_EQ(whole.size(), scene.instances.size());
  for (size_t i = 0; i < whole.size(); ++i) {
    const Mesh& m = scene.meshes[scene.instances[i].mesh];
    EXPECT_EQ(whole[i].positions, m.positions.data());
    EXPECT_EQ(whole[i].indices, m.indices.data());
    EXPECT_EQ(whole[i].triangleCount, m.triangleCount());
    EXPECT_EQ(whole[i].firstPrimitiveId, scene.instances[i].firstPrimitiveId);
  }
}

TEST(SceneDrawsCulling, SendsClustersOnlyWhenTheyCostLessThanTheWholeMesh) {
  // A thin slab (a 40 x 40 grid facing +z over one facing -z, 6400 triangles) in front of the
  // front wall, seen from the default head: the back grid faces away.
  Scene scene;
  SceneMaterial m;
  scene.materials = {m};
  Mesh slab;
  slab.material = 0;
  for (int side = 0; side < 2; ++side) {
    const uint32_t base = slab.vertexCount();
    const float z = side == 0 ? 0.01f : -0.01f, nz = side == 0 ? 1.0f : -1.0f;
    for (int j = 0; j <= 40; ++j)
      for (int i = 0; i <= 40; ++i) {
        slab.positions.insert(slab.positions.end(), {i / 40.0f - 0.5f, j / 40.0f - 0.5f, z});
        slab.normals.insert(slab.normals.end(), {0.0f, 0.0f, nz});
        slab.bounds.extend(Vec3d(i / 40.0 - 0.5, j / 40.0 - 0.5, z));
      }
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const uint32_t a = base + j * 41 + i, b = a + 1, c = a + 41, d = c + 1;
        if (side == 0)
          slab.indices.insert(slab.indices.end(), {a, b, d, a, d, c});
        else
          slab.indices.insert(slab.indices.end(), {a, d, b, a, c, d});
      }
  }
  scene.meshes = {slab};
  Instance inst;
  inst.mesh = 0;
  inst.roomFromModel = placed({0.0, 0.2, -1.0}, 10, {1, 1, 0}, {1, 1, 1});
  scene.instances = {inst};
  const ViewSpec front = caveViews(0, 1, 0).front();
  ASSERT_EQ(front.eye, Eye::Left);
  {
    // Single-sided: the back grid faces away, so its clusters are dropped and the rest is sent
    // as clusters (their own arrays).
    const SceneDraws draws(scene);
    std::vector<raster::DrawItem> out;
    draws.build(front, out);
    ASSERT_GT(out.size(), 1u);
    uint32_t triangles = 0;
    for (const raster::DrawItem& d : out) {
      EXPECT_NE(d.positions, scene.meshes[0].positions.data());
      triangles += d.triangleCount;
    }
    EXPECT_EQ(triangles, scene.meshes[0].triangleCount() / 2);
  }
  {
    // Double-sided and entirely in the frustum: nothing to drop, one whole draw.
    scene.materials[0].doubleSided = true;
    const SceneDraws draws(scene);
    std::vector<raster::DrawItem> out;
    draws.build(front, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].positions, scene.meshes[0].positions.data());
    EXPECT_EQ(out[0].triangleCount, scene.meshes[0].triangleCount());
  }
}

TEST(SceneDrawsCulling, BackFacesAreKeptWhenOnlyTheFrustumCulls) {
  // CoverageCount views draw back faces: with backFaces off, every triangle in the frustum stays.
  const Scene scene = mirroredScene();
  const SceneDraws draws(scene);
  for (const ViewSpec& v : caveViews(2, 31, 0)) {
    std::vector<raster::DrawItem> frustumOnly, whole;
    draws.build(v, frustumOnly, DrawCulling{true, false});
    draws.build(v, whole, DrawCulling{false, false});
    const raster::View rv = [&] {
      raster::View r = rasterView(v, 128, 96, draws.lights(v), scene.background);
      r.mode = raster::ShadingMode::CoverageCount;
      return r;
    }();
    raster::Rasterizer rasterizer;
    raster::Target a, b;
    rasterizer.render(rv, frustumOnly, a);
    rasterizer.render(rv, whole, b);
    EXPECT_EQ(a.count, b.count);
  }
}

// The instance hierarchy against a brute-force test of each box's eight corners.
TEST(InstanceBvh, FindsExactlyTheBoxesNotOutsideAPlaneWithTheRightStraddleMasks) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Aabb> boxes(700);
  for (Aabb& b : boxes) {
    const Vec3d c(5 * u(rng), 5 * u(rng), 5 * u(rng)), h(0.3 * std::fabs(u(rng)), 0.3 * std::fabs(u(rng)), std::fabs(u(rng)));
    b.extend(c - h);
    b.extend(c + h);
  }
  boxes[10] = Aabb{};  // empty: never hit
  const InstanceBvh bvh(boxes);
  EXPECT_GT(bvh.nodeCount(), 100u);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Vec4d, 5> planes;
    for (Vec4d& p : planes) {
      const Vec3d n = glm::normalize(Vec3d(u(rng), u(rng), u(rng)));
      p = Vec4d(n, 3.0 * u(rng) + 2.0);
    }
    std::vector<InstanceBvh::Hit> hits;
    bvh.query(planes, hits);
    size_t next = 0;
    for (uint32_t i = 0; i < boxes.size(); ++i) {
      if (boxes[i].empty()) continue;
      bool outside = false;
      uint32_t straddled = 0;
      for (int p = 0; p < 5; ++p) {
        int in = 0;
        for (int k = 0; k < 8; ++k) {
          const Vec3d c((k & 1) ? boxes[i].upper.x : boxes[i].lower.x, (k & 2) ? boxes[i].upper.y : boxes[i].lower.y,
                        (k & 4) ? boxes[i].upper.z : boxes[i].lower.z);
          in += glm::dot(Vec3d(planes[p]), c) + planes[p].w >= 0;
        }
        outside |= in == 0;
        if (in > 0 && in < 8) straddled |= 1u << p;
      }
      if (outside) continue;
      ASSERT_LT(next, hits.size());
      EXPECT_EQ(hits[next].item, i);
      EXPECT_EQ(hits[next].straddled, straddled) << "box " << i;
      ++next;
    }
    EXPECT_EQ(next, hits.size());
  }
}

}  // namespace
}  // namespace cavern
