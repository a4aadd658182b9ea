// Seam continuity (issue 4, check 7): a thin line crossing each pair of adjacent walls, rendered on
// both walls from one head sample, meets itself across the seam within 0.5 px on the images.
#include <gtest/gtest.h>

#include <cmath>

#include "E2eSupport.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"

namespace cavern::e2e {
namespace {

struct SharedEdge {
  Vec3d a, b;  // the seam, as a segment in the room
};

// Corners of a wall in order ll, lr, ur, ul.
std::array<Vec3d, 4> cornersOf(const Screen& s) { return {s.lowerLeft, s.lowerRight, s.upperRight(), s.upperLeft}; }

// Two walls are adjacent when two corners of one coincide (1 mm) with two corners of the other.
std::optional<SharedEdge> sharedEdge(const Screen& p, const Screen& q) {
  std::vector<Vec3d> shared;
  for (const Vec3d& c : cornersOf(p))
    for (const Vec3d& d : cornersOf(q))
      if (glm::length(c - d) < 1e-3) shared.push_back(c);
  if (shared.size() != 2) return std::nullopt;
  return SharedEdge{shared[0], shared[1]};
}

// A ribbon (two triangles) along segment p0-p1, `width` metres wide, facing the eye.
Mesh ribbon(const Vec3d& p0, const Vec3d& p1, const Vec3d& eye, double width, Vec3d& origin) {
  origin = 0.5 * (p0 + p1);
  const Vec3d dir = glm::normalize(p1 - p0);
  const Vec3d side = glm::normalize(glm::cross(dir, origin - eye)) * (0.5 * width);
  Mesh m;
  const Vec3d v[4] = {p0 - side - origin, p1 - side - origin, p1 + side - origin, p0 + side - origin};
  for (const Vec3d& x : v) {
    m.positions.insert(m.positions.end(), {float(x.x), float(x.y), float(x.z)});
    m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
    m.bounds.extend(x);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  m.material = 0;
  return m;
}

// Where the rendered line meets the wall edge from a to b (room points on that edge): fits the
// line's centre through the covered pixels within `band` px of the edge and intersects it with
// the edge; returns the room-space point on the edge.
std::optional<Vec3d> lineMeetsEdge(const raster::Target& t, const Screen& s, const Vec3d& a, const Vec3d& b, double band) {
  // Pixel coordinates (x right, y down) of a room point on the wall plane.
  auto toPx = [&](const Vec3d& p) {
    const Vec3d r = p - s.lowerLeft;
    return Vec2d(glm::dot(r, s.right) / s.width * t.width, (1.0 - glm::dot(r, s.up) / s.height) * t.height);
  };
  const Vec2d ea = toPx(a), eb = toPx(b);
  const Vec2d edgeDir = glm::normalize(eb - ea);
  const Vec2d edgeNormal(-edgeDir.y, edgeDir.x);
  // Collect covered pixel centres near the edge (distance along the edge normal < band).
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      if (t.id[static_cast<size_t>(y) * t.width + x] == raster::NO_PRIMITIVE) continue;
      const Vec2d p(x + 0.5, y + 0.5);
      if (std::abs(glm::dot(p - ea, edgeNormal)) > band) continue;
      sw += 1;
      sx += p.x;
      sy += p.y;
      sxx += p.x * p.x;
      sxy += p.x * p.y;
      syy += p.y * p.y;
    }
  if (sw < 10) return std::nullopt;
  // Principal axis of the pixel cloud = the line's direction.
  const Vec2d c(sx / sw, sy / sw);
  const double cxx = sxx / sw - c.x * c.x, cxy = sxy / sw - c.x * c.y, cyy = syy / sw - c.y * c.y;
  const double ang = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  const Vec2d dir(std::cos(ang), std::sin(ang));
  // Intersect c + s dir with the edge ea + u edgeDir.
  const double den = dir.x * edgeDir.y - dir.y * edgeDir.x;
  if (std::abs(den) < 1e-6) return std::nullopt;
  const Vec2d d = ea - c;
  const double u = (dir.x * d.y - dir.y * d.x) / den;
  const Vec2d hitPx = ea + u * edgeDir;
  // Back to the room: along the edge, fraction of the way from a to b.
  const double frac = glm::dot(hitPx - ea, eb - ea) / glm::dot(eb - ea, eb - ea);
  return a + frac * (b - a);
}

void checkSeams(const std::string& config, int expectedPairs) {
  const DisplayConfig display = loadDisplayConfig(sourcePath(config));
  const Pose head = display.viewer.defaultHead;
  const Viewer viewer{head, display.viewer.eyes};
  int pairs = 0;
  double worst = 0;
  for (size_t i = 0; i < display.walls.size(); ++i)
    for (size_t j = i + 1; j < display.walls.size(); ++j) {
      const Screen si = display.screenInRoom(display.walls[i], head), sj = display.screenInRoom(display.walls[j], head);
      const auto edge = sharedEdge(si, sj);
      if (!edge) continue;
      ++pairs;
      // A segment between the eye and the seam's midpoint, crossing from wall j's side to wall i's.
      const Vec3d eye = viewer.eyeInRoom(Eye::Left);
      const Vec3d mid = 0.5 * (edge->a + edge->b) + 0.15 * (edge->b - edge->a);
      const Vec3d q = eye + 0.6 * (mid - eye);
      const Vec3d across = glm::normalize(si.centre() - sj.centre());
      const Vec3d along = glm::normalize(edge->b - edge->a);
      const Vec3d dir = glm::normalize(across - glm::dot(across, along) * along + 0.3 * along);
      const double pitch = std::min(display.walls[i].pixelPitchX(), display.walls[j].pixelPitchX());
      // 2 px wide where it meets the walls: scale by the ratio of distances (0.6 of the way).
      const double width = 2.0 * pitch * 0.6;
      Scene scene;
      SceneMaterial mat;
      mat.unlit = true;
      mat.doubleSided = true;
      scene.materials.push_back(mat);
      Vec3d origin;
      scene.meshes.push_back(ribbon(q - 0.4 * dir, q + 0.4 * dir, eye, width, origin));
      Instance inst;
      inst.mesh = 0;
      inst.roomFromModel[3] = Vec4d(origin, 1.0);
      scene.instances.push_back(inst);
      FrameRenderer renderer(display, scene);
      Frame frame;
      renderer.render(head, frame);
      for (Eye e : viewer.eyes.eyes()) {
        const WallEyeView* vi = nullptr;
        const WallEyeView* vj = nullptr;
        for (const WallEyeView& v : frame.views) {
          if (v.eye != e) continue;
          if (v.wall == static_cast<int>(i)) vi = &v;
          if (v.wall == static_cast<int>(j)) vj = &v;
        }
        ASSERT_TRUE(vi && vj);
        const auto pi = lineMeetsEdge(vi->target, si, edge->a, edge->b, 40);
        const auto pj = lineMeetsEdge(vj->target, sj, edge->a, edge->b, 40);
        ASSERT_TRUE(pi && pj) << display.walls[i].name << "/" << display.walls[j].name << " " << eyeName(e)
                              << ": the line does not reach the seam on both walls";
        const double gapPx = glm::length(*pi - *pj) / pitch;
        worst = std::max(worst, gapPx);
        EXPECT_LE(gapPx, 0.5) << display.walls[i].name << "/" << display.walls[j].name << " " << eyeName(e);
      }
    }
  EXPECT_EQ(pairs, expectedPairs) << config;
  std::printf("%s: %d adjacent pairs, worst seam mismatch %.4f px\n", config.c_str(), pairs, worst);
}

TEST(Seams, LineMeetsItselfAcrossEveryCave4Seam) { checkSeams("display_configs/cave4.json", 5); }

}  // namespace
}  // namespace cavern::e2e
