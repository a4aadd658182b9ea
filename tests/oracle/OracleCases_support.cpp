// The oracle suite's scenes, views, rasterizer run and id comparison.
#include "OracleCases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "cavern/display/Projection.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/GltfLoader.h"

namespace cavern::oracle {

namespace {

const char* const ENGINE_GLB = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
const char* const BOX_GLB = "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";

constexpr double DEG = 3.14159265358979323846 / 180.0;

Mat4d translation(const Vec3d& t) {
  Mat4d m(1.0);
  m[3] = Vec4d(t, 1.0);
  return m;
}
Mat4d rotation(double degrees, const Vec3d& axis) {
  return Mat4d(glm::mat3_cast(glm::angleAxis(degrees * DEG, glm::normalize(axis))));
}
Mat4d scaling(const Vec3d& s) {
  Mat4d m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

// Adds one vertex (with a unit normal) to a mesh.
void addVertex(Mesh& m, const Vec3f& p, const Vec3f& n) {
  m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
  m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
  m.bounds.extend(Vec3d(p));
}

// The unit cube [-0.5, 0.5]^3: 24 vertices (flat normals), 12 triangles counter-clockwise seen
// from outside.
Mesh cubeMesh(int material) {
  Mesh m;
  m.name = "cube";
  m.material = material;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vec3f n(0.0f);
      n[axis] = float(sign);
      Vec3f u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // keep u x v = n
      const uint32_t base = m.vertexCount();
      const Vec3f c = 0.5f * n;
      addVertex(m, c - 0.5f * u - 0.5f * v, n);
      addVertex(m, c + 0.5f * u - 0.5f * v, n);
      addVertex(m, c + 0.5f * u + 0.5f * v, n);
      addVertex(m, c - 0.5f * u + 0.5f * v, n);
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return m;
}

// A quad a, b, c, d (counter-clockwise seen from its front) as two triangles.
Mesh quadMesh(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d, int material) {
  Mesh m;
  m.name = "quad";
  m.material = material;
  const Vec3f n = glm::normalize(glm::cross(b - a, c - a));
  for (const Vec3f& p : {a, b, c, d}) addVertex(m, p, n);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// `count` random triangles with edges up to `size` metres, centred in a cube of side `extent`.
Mesh soupMesh(int count, float extent, float size, uint64_t seed, int material) {
  Mesh m;
  m.name = "soup";
  m.material = material;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> centre(-0.5f * extent, 0.5f * extent), offset(-0.5f * size, 0.5f * size);
  for (int i = 0; i < count; ++i) {
    const Vec3f c(centre(rng), centre(rng), centre(rng));
    Vec3f p[3];
    for (Vec3f& q : p) q = c + Vec3f(offset(rng), offset(rng), offset(rng));
    Vec3f n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const float len = glm::length(n);
    n = len > 0 ? n / len : Vec3f(0, 0, 1);
    const uint32_t base = m.vertexCount();
    for (const Vec3f& q : p) addVertex(m, q, n);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  return m;
}

Scene interpenetratingScene() {
  Scene s;
  s.source = "<oracle: interpenetrating geometry>";
  SceneMaterial single;
  single.name = "single-sided";
  single.baseColour = Vec4f(0.8f, 0.7f, 0.6f, 1.0f);
  SceneMaterial twoSided = single;
  twoSided.name = "double-sided";
  twoSided.doubleSided = true;
  s.materials = {single, twoSided};
  s.meshes.push_back(cubeMesh(0));                                                                          // 0
  s.meshes.push_back(quadMesh({-0.4f, -0.3f, 0}, {0.4f, -0.3f, 0}, {0.4f, 0.3f, 0}, {-0.4f, 0.3f, 0}, 1));  // 1
  s.meshes.push_back(soupMesh(400, 0.9f, 0.35f, 5150, 1));                                                  // 2
  s.meshes.push_back(soupMesh(300, 0.7f, 0.3f, 5151, 0));                                                   // 3
  // A quad reaching from beside the near-view eye (z = -1.40) to far beyond the front wall, so
  // that it crosses the near plane of the eye 5 cm from the wall.
  s.meshes.push_back(
      quadMesh({-0.5f, 0.25f, -1.40f}, {1.0f, 0.25f, -1.40f}, {1.0f, 0.95f, -2.6f}, {-0.5f, 0.95f, -2.6f}, 1));  // 4
  struct Placed {
    int mesh;
    Mat4d roomFromModel;
    const char* node;
  };
  const std::vector<Placed> placed = {
      {0, translation({0.0, -0.2, -0.3}) * rotation(20, {0, 1, 0}) * scaling(Vec3d(0.6)), "boxA"},
      {0, translation({0.15, -0.1, -0.2}) * rotation(35, {1, 0, 0}) * scaling({0.3, 0.9, 0.3}), "boxB through boxA"},
      {0, translation({-0.6, 0.0, -0.5}) * rotation(-15, {0, 1, 1}) * scaling({-0.4, 0.4, 0.4}), "mirrored box"},
      {0, translation({-0.45, 0.05, -0.45}) * rotation(40, {1, 1, 0}) * scaling(Vec3d(0.3)),
       "box through the mirrored box"},
      {1, translation({0.6, 0.2, -0.8}) * rotation(30, {0, 1, 0}), "quad X1"},
      {1, translation({0.6, 0.2, -0.8}) * rotation(-40, {0, 1, 0}) * rotation(20, {1, 0, 0}), "quad X2"},
      {2, translation({0.0, 0.1, -2.2}), "double-sided soup beyond the front wall"},
      {3, translation({0.2, -0.4, 0.4}) * rotation(10, {1, 2, 3}), "single-sided soup near the floor"},
      {0, translation({0.8, -0.5, 0.5}) * rotation(25, {1, 0, 1}) * scaling({-0.5, 0.3, 0.4}),
       "mirrored box near the right wall"},
      {4, Mat4d(1.0), "quad through the near plane"},
  };
  uint32_t next = 0;
  for (const Placed& p : placed) {
    Instance inst;
    inst.mesh = p.mesh;
    inst.roomFromModel = p.roomFromModel;
    inst.mirrored = glm::determinant(Mat3d(p.roomFromModel)) < 0.0;
    inst.firstPrimitiveId = next;
    inst.node = p.node;
    next += s.meshes[p.mesh].triangleCount();
    s.instances.push_back(inst);
  }
  return s;
}

}  // namespace

std::string sceneName(OracleScene s) {
  switch (s) {
    case OracleScene::Default:
      return "default";
    case OracleScene::Engine:
      return "2CylinderEngine";
    case OracleScene::EngineFront:
      return "2CylinderEngine_front";
    case OracleScene::EngineMirroredFront:
      return "2CylinderEngine_mirrored_front";
    case OracleScene::EngineNear:
      return "2CylinderEngine_near";
    case OracleScene::BoxTextured:
      return "BoxTextured";
    case OracleScene::BoxTexturedNear:
      return "BoxTextured_near";
    case OracleScene::Interpenetrating:
      return "interpenetrating";
  }
  return "?";
}

Scene makeOracleScene(OracleScene s) {
  auto placed = [](double size, const Vec3d& centre) {
    Placement p;
    p.boxSize = size;
    p.boxCentre = centre;
    return p;
  };
  switch (s) {
    case OracleScene::Default:
      return makeDefaultScene();
    case OracleScene::Engine:
      return loadGltf(ENGINE_GLB, Placement{});
    case OracleScene::EngineFront:
      return loadGltf(ENGINE_GLB, placed(1.0, {0.0, 0.1, -1.0}));
    case OracleScene::EngineMirroredFront: {
      Scene scene = loadGltf(ENGINE_GLB, placed(1.0, {0.0, 0.1, -1.0}));
      const Mat4d mirrorX = scaling({-1.0, 1.0, 1.0});
      for (Instance& inst : scene.instances) {
        inst.roomFromModel = mirrorX * inst.roomFromModel;
        inst.mirrored = glm::determinant(Mat3d(inst.roomFromModel)) < 0.0;
      }
      return scene;
    }
    case OracleScene::EngineNear:
      return loadGltf(ENGINE_GLB, placed(2.0, {0.25, 0.40, -1.80}));
    case OracleScene::BoxTextured:
      return loadGltf(BOX_GLB, Placement{});
    case OracleScene::BoxTexturedNear:
      return loadGltf(BOX_GLB, placed(0.6, {0.25, 0.45, -1.78}));
    case OracleScene::Interpenetrating:
      return interpenetratingScene();
  }
  throw std::logic_error("makeOracleScene: unknown scene");
}

DisplayConfig loadCave4() {
  return loadDisplayConfig(std::filesystem::path(CAVERN_SOURCE_DIR) / "display_configs/cave4.json");
}

std::vector<OracleView> caveViews(const DisplayConfig& cave) {
  auto wallIndex = [&](const std::string& name) {
    for (size_t i = 0; i < cave.walls.size(); ++i)
      if (cave.walls[i].name == name) return static_cast<int>(i);
    throw std::runtime_error("cave4.json has no wall " + name);
  };
  const Viewer defaultViewer{cave.viewer.defaultHead, cave.viewer.eyes};
  // A head turned 25 degrees to the left and tilted 10 degrees down, off-centre.
  Pose turned;
  turned.position = Vec3d(0.15, 0.55, 0.1);
  turned.orientation = glm::angleAxis(25 * DEG, Vec3d(0, 1, 0)) * glm::angleAxis(-10 * DEG, Vec3d(1, 0, 0));
  const Viewer turnedViewer{turned, cave.viewer.eyes};
  const Vec3d corner(-1.35, 1.10, -1.35);  // 15 cm from the front and left walls, near the top
  return {
      {"centred_front", wallIndex("front"), defaultViewer.eyeInRoom(Eye::Mono), Eye::Mono},
      {"near_front_5cm", wallIndex("front"), Vec3d(0.25, 0.45, -1.45), Eye::Mono},
      {"corner_right", wallIndex("right"), corner, Eye::Mono},
      {"corner_floor", wallIndex("floor"), corner, Eye::Mono},
      {"floor_left_eye", wallIndex("floor"), defaultViewer.eyeInRoom(Eye::Left), Eye::Left},
      {"stereo_left_front", wallIndex("front"), turnedViewer.eyeInRoom(Eye::Left), Eye::Left},
      {"stereo_right_front", wallIndex("front"), turnedViewer.eyeInRoom(Eye::Right), Eye::Right},
  };
}

OracleView findView(const DisplayConfig& cave, const std::string& name) {
  for (const OracleView& v : caveViews(cave))
    if (v.name == name) return v;
  throw std::runtime_error("no oracle view " + name);
}

void scaledWallSize(const WallConfig& wall, int& width, int& height) {
  const double s = std::min({1.0, double(MAX_WIDTH_PX) / wall.pixelWidth, double(MAX_HEIGHT_PX) / wall.pixelHeight});
  width = std::max(1, static_cast<int>(std::floor(wall.pixelWidth * s + 1e-9)));
  height = std::max(1, static_cast<int>(std::floor(wall.pixelHeight * s + 1e-9)));
}

RasterResult rasterizeView(const Scene& scene, const DisplayConfig& cave, const OracleView& v,
                           const Vec2d& imageShiftPx) {
  RasterResult r;
  const WallConfig& wall = cave.walls[v.wall];
  int width = 0, height = 0;
  scaledWallSize(wall, width, height);
  const Screen screen = cave.screenInRoom(wall, cave.viewer.defaultHead);
  r.view = computeViewSpec(screen, v.eyeInRoom, v.eye, cave.viewer.nearCap);
  if (imageShiftPx != Vec2d(0.0)) {
    // x/w += 2 dx / width, y/w -= 2 dy / height (clip y runs up, pixel y down).
    Mat4d shift(1.0);
    shift[3][0] = 2.0 * imageShiftPx.x / width;
    shift[3][1] = -2.0 * imageShiftPx.y / height;
    r.view.clipFromEye = shift * r.view.clipFromEye;
  }
  r.wall = WallPixels::fromScreen(screen, width, height);
  const SceneDraws sceneDraws(scene);
  std::vector<raster::DrawItem> draws;
  sceneDraws.build(r.view, draws);
  raster::View rv = rasterView(r.view, width, height, sceneDraws.lights(r.view), scene.background);
  rv.samples = 1;
  rv.writeIds = true;
  rv.writeDepth = true;
  raster::Rasterizer rasterizer;
  rasterizer.render(rv, draws, r.target, &r.stats);
  return r;
}

Comparison compareIds(const OracleImage& oracle, const RasterResult& raster, const RayCaster& caster,
                      const Vec3d& eyeInRoom, double nearDistance, size_t keep) {
  Comparison c;
  const raster::Target& t = raster.target;
  const bool sizesMatch = t.width == oracle.width && t.height == oracle.height && t.id.size() == oracle.id.size() &&
                          t.depth.size() == oracle.id.size();
  EXPECT_TRUE(sizesMatch) << "rasterizer target " << t.width << "x" << t.height << " (" << t.id.size()
                          << " ids), oracle " << oracle.width << "x" << oracle.height;
  if (!sizesMatch) return c;
  const double eyeHeight = raster.wall.heightAbove(eyeInRoom);
  const double tMin = nearDistance / eyeHeight;
  // Where depths tie, the rasterizer may draw any surface the ray meets within the gap.
  auto tiedSurface = [&](size_t i) {
    const int x = static_cast<int>(i % oracle.width), y = static_cast<int>(i / oracle.width);
    const RayCaster::PrimitiveHit p =
        caster.hitPrimitive(t.id[i], eyeInRoom, raster.wall.pixelCentre(x, y) - eyeInRoom, tMin);
    return p.accepted && (p.t - oracle.nearestT[i]) <= DEPTH_GAP_REL * oracle.nearestT[i];
  };
  auto describe = [&](size_t i) {
    Mismatch m;
    m.x = static_cast<int>(i % oracle.width);
    m.y = static_cast<int>(i / oracle.width);
    m.oracleId = oracle.id[i];
    m.rasterId = t.id[i];
    m.oracleDepth = oracle.nearestT[i] * eyeHeight;
    m.oracleSecondDepth = oracle.secondT[i] * eyeHeight;
    m.rasterDepth = t.depth[i] > 0.0f ? raster.view.nearPlane / t.depth[i] : INFINITY;
    const RayCaster::PrimitiveHit p =
        caster.hitPrimitive(m.rasterId, eyeInRoom, raster.wall.pixelCentre(m.x, m.y) - eyeInRoom, tMin);
    m.rasterIdDepth = p.hit ? p.t * eyeHeight : NAN;
    m.rasterIdAccepted = p.accepted;
    m.nearEdge = oracle.nearEdge[i] != 0;
    m.relativeGap = oracle.relativeGap(i);
    return m;
  };
  c.pixels = oracle.id.size();
  for (size_t i = 0; i < c.pixels; ++i) {
    const bool same = oracle.id[i] == t.id[i];
    const bool edge = oracle.nearEdge[i] != 0;
    const bool ambiguousDepth = !(oracle.relativeGap(i) > DEPTH_GAP_REL);
    c.agreeRaw += same;
    c.agree += same || (ambiguousDepth && t.id[i] != raster::NO_PRIMITIVE && tiedSurface(i));
    c.oracleCovered += oracle.id[i] != NO_HIT;
    c.rasterCovered += t.id[i] != raster::NO_PRIMITIVE;
    if (edge)
      ++c.nearEdge;
    else if (ambiguousDepth)
      ++c.depthAmbiguous;
    const bool strict = !edge && !ambiguousDepth;
    if (strict) {
      ++c.strict;
      c.strictAgree += same;
      if (!same && c.strictMismatches.size() < keep) c.strictMismatches.push_back(describe(i));
    } else if (!same && c.otherMismatches.size() < keep) {
      c.otherMismatches.push_back(describe(i));
    }
  }
  return c;
}

namespace {
void printMismatch(const char* kind, const Mismatch& m) {
  char there[160];
  if (std::isnan(m.rasterIdDepth))
    std::snprintf(there, sizeof there, "the oracle's ray misses that triangle");
  else
    std::snprintf(there, sizeof there, "the oracle's ray meets that triangle at %.9g m%s", m.rasterIdDepth,
                  m.rasterIdAccepted ? "" : ", but as a back face or before the near plane");
  std::printf(
      "    %s pixel (%d, %d): oracle id %u at %.9g m (next %.9g m, gap %.3g), rasterizer id %u at %.9g m (%s), "
      "near edge %d\n",
      kind, m.x, m.y, m.oracleId, m.oracleDepth, m.oracleSecondDepth, m.relativeGap, m.rasterId, m.rasterDepth, there,
      int(m.nearEdge));
}
}  // namespace

void reportComparison(const std::string& what, const Comparison& c) {
  std::printf(
      "oracle %s: %zu px, agree %zu (%.5f %%; ids equal %zu), strict %zu (%.2f %% of px) of which agree %zu, "
      "mismatches %zu; "
      "excluded: near edge %zu, depth gap <= 1e-5 %zu; covered: oracle %zu, rasterizer %zu\n",
      what.c_str(), c.pixels, c.agree, 100.0 * c.agreement(), c.agreeRaw, c.strict,
      c.pixels ? 100.0 * c.strict / c.pixels : 0.0, c.strictAgree, c.strict - c.strictAgree, c.nearEdge,
      c.depthAmbiguous, c.oracleCovered, c.rasterCovered);
  for (const Mismatch& m : c.strictMismatches) printMismatch("STRICT", m);
  for (const Mismatch& m : c.otherMismatches) printMismatch("excluded", m);
  std::fflush(stdout);
  ::testing::Test::RecordProperty("pixels", std::to_string(c.pixels));
  ::testing::Test::RecordProperty("agree", std::to_string(c.agree));
  ::testing::Test::RecordProperty("agree_ids_equal", std::to_string(c.agreeRaw));
  ::testing::Test::RecordProperty("strict", std::to_string(c.strict));
  ::testing::Test::RecordProperty("strict_agree", std::to_string(c.strictAgree));
  ::testing::Test::RecordProperty("near_edge", std::to_string(c.nearEdge));
  ::testing::Test::RecordProperty("depth_ambiguous", std::to_string(c.depthAmbiguous));
}

}  // namespace cavern::oracle
