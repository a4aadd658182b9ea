// End to end: 1 cm markers rendered over the default track land where the ray-plane ground truth says.
#include <gtest/gtest.h>

#include <cmath>

#include "E2eSupport.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/trackers/HeadTrack.h"

namespace cavern::e2e {
namespace {

// An octahedron 1 cm across (vertices at +-5 mm on each axis), 8 triangles, unlit.
Mesh markerMesh() {
  Mesh m;
  m.name = "marker";
  const float h = 0.005f;
  m.positions = {h, 0, 0, -h, 0, 0, 0, h, 0, 0, -h, 0, 0, 0, h, 0, 0, -h};
  for (size_t i = 0; i < m.positions.size(); i += 3) {
    m.normals.push_back(m.positions[i] / h);
    m.normals.push_back(m.positions[i + 1] / h);
    m.normals.push_back(m.positions[i + 2] / h);
  }
  // Faces (+x,+y,+z) etc., counter-clockwise seen from outside.
  m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  m.material = 0;
  m.bounds.extend(Vec3d(-h, -h, -h));
  m.bounds.extend(Vec3d(h, h, h));
  return m;
}

TEST(EndToEnd, MarkersLandOnTheRayPlanePredictionOnEveryWallAndEye) {
  const std::string cfgFile = sourcePath("display_configs/cave4.json");
  const DisplayConfig display = loadDisplayConfig(cfgFile);
  const std::vector<RawWall> raw = rawWallsOfMetreConfig(cfgFile);
  ASSERT_EQ(raw.size(), display.walls.size());
  const HeadTrack track = loadHeadTrack(sourcePath("trackers/data/default_track.csv"));
  ASSERT_GT(track.duration(), 5.0);

  Scene scene;
  scene.source = "markers";
  scene.meshes.push_back(markerMesh());
  SceneMaterial mat;
  mat.unlit = true;
  mat.doubleSided = true;
  mat.baseColour = Vec4f(1, 0.2f, 0.2f, 1);
  scene.materials.push_back(mat);
  // Spread over the CAVE so that every wall sees some marker from the track's head positions.
  const Vec3d markers[] = {{0.4, 0.3, -0.9}, {-0.9, 0.2, 0.1}, {0.9, 0.4, -0.2}, {0.1, -0.6, -0.2},
                           {-0.8, 0.5, -0.85}, {0.7, -0.4, 0.6}, {-0.3, 0.9, 0.5}};
  const int nMarkers = static_cast<int>(std::size(markers));
  for (int i = 0; i < nMarkers; ++i) {
    Instance inst;
    inst.mesh = 0;
    inst.roomFromModel = Mat4d(1.0);
    inst.roomFromModel[3] = Vec4d(markers[i], 1.0);
    inst.firstPrimitiveId = static_cast<uint32_t>(8 * i);
    scene.instances.push_back(inst);
  }
  FrameRenderer renderer(display, scene, FrameRendererOptions{2});
  Frame frame;
  int present = 0, absent = 0;
  std::vector<int> seenPerWall(display.walls.size(), 0);
  double worst = 0;
  const int frames = 24;
  for (int k = 0; k < frames; ++k) {
    const double t = track.startTime() + track.duration() * k / (frames - 1);
    const Pose head = track.poseAt(t);
    renderer.render(head, frame);
    for (const WallEyeView& v : frame.views) {
      const gt::Wall& wall = raw[v.wall].wall;
      const Vec3d eyeInHead = display.viewer.eyes.eyeInHead(v.eye);
      const gt::V3 eye = gt::eyeInRoom({head.position.x, head.position.y, head.position.z},
                                       {head.orientation.w, head.orientation.x, head.orientation.y, head.orientation.z},
                                       {eyeInHead.x, eyeInHead.y, eyeInHead.z});
      const bool wallVisible = gt::eyeDistance(wall, eye) > 0;
      ASSERT_EQ(wallVisible, v.view.visible);
      for (int m = 0; m < nMarkers; ++m) {
        double sx = 0, sy = 0;
        int n = 0;
        for (int y = 0; y < v.target.height; ++y)
          for (int x = 0; x < v.target.width; ++x) {
            const uint32_t id = v.target.id[static_cast<size_t>(y) * v.target.width + x];
            if (id >= static_cast<uint32_t>(8 * m) && id < static_cast<uint32_t>(8 * m + 8)) {
              sx += x + 0.5;
              sy += y + 0.5;
              ++n;
            }
          }
        const gt::Pixel p = gt::hitPixel(wall, eye, {markers[m].x, markers[m].y, markers[m].z});
        const double px = static_cast<double>(p.x), py = static_cast<double>(p.y);
        const double margin = 4.0;  // pixels: a marker this close to an edge is partly visible
        const bool inside = wallVisible && p.inFront && px > margin && px < wall.pixelsX - margin &&
                            py > margin && py < wall.pixelsY - margin;
        const bool outside = !wallVisible || !p.inFront || px < -margin || px > wall.pixelsX + margin ||
                             py < -margin || py > wall.pixelsY + margin;
        if (inside) {
          ASSERT_GT(n, 0) << "marker " << m << " missing on " << raw[v.wall].name << " frame " << k;
          const double err = std::hypot(sx / n - px, sy / n - py);
          worst = std::max(worst, err);
          EXPECT_LE(err, 0.5) << "marker " << m << " on " << raw[v.wall].name << "/" << eyeName(v.eye) << " frame " << k;
          ++present;
          ++seenPerWall[v.wall];
        } else if (outside) {
          EXPECT_EQ(n, 0) << "marker " << m << " drawn on " << raw[v.wall].name << " where it cannot be, frame " << k;
          ++absent;
        }
      }
    }
  }
  EXPECT_GT(present, 100);
  EXPECT_GT(absent, 100);
  for (size_t w = 0; w < seenPerWall.size(); ++w) EXPECT_GT(seenPerWall[w], 0) << "no marker seen on " << raw[w].name;
  std::printf("markers checked: %d present, %d absent; worst centroid error %.4f px\n", present, absent, worst);
}

}  // namespace
}  // namespace cavern::e2e
