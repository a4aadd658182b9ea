// Test fixture for the frame-loop tests: a small four-wall CAVE (cave4's geometry at few pixels) and small scenes.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "cavern/display/DisplayConfig.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/Scene.h"

namespace cavern::loopfixture {

inline WallConfig wall(const std::string& name, Vec3d ll, Vec3d lr, Vec3d ul, int px, int py) {
  WallConfig w;
  w.name = name;
  w.output = name;
  auto s = Screen::fromCorners(ll, lr, ul);
  EXPECT_TRUE(s.has_value()) << name;
  if (s) w.screen = *s;
  w.pixelWidth = px;
  w.pixelHeight = py;
  return w;
}

// cave4's walls (front, left, right, floor) at px x py pixels each, stereo, IPD 63 mm, 90 Hz.
inline DisplayConfig smallCave(int px = 64, int py = 48) {
  DisplayConfig d;
  d.name = "small cave";
  d.file = "<test>";
  d.viewer.eyes = EyeModel{}.withIpd(0.063);
  d.viewer.defaultHead.position = Vec3d(0.0, 0.65, 0.3);
  d.walls.push_back(wall("front", {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5}, px, py));
  d.walls.push_back(wall("left", {-1.5, -1, 1.5}, {-1.5, -1, -1.5}, {-1.5, 1.25, 1.5}, px, py));
  d.walls.push_back(wall("right", {1.5, -1, -1.5}, {1.5, -1, 1.5}, {1.5, 1.25, -1.5}, px, py));
  d.walls.push_back(wall("floor", {-1.5, -1, 1.5}, {1.5, -1, 1.5}, {-1.5, -1, -1.5}, px, px));
  return d;
}

// One front-facing quad (two triangles, facing +z) of side `size` centred at `centre`.
inline Scene quadScene(Vec3d centre, double size = 0.5) {
  Scene s;
  s.source = "<quad>";
  Mesh m;
  const float h = static_cast<float>(size / 2);
  m.positions = {-h, -h, 0, h, -h, 0, h, h, 0, -h, h, 0};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.bounds.extend(Vec3d(-h, -h, 0));
  m.bounds.extend(Vec3d(h, h, 0));
  s.meshes.push_back(m);
  Instance i;
  i.mesh = 0;
  i.roomFromModel = Mat4d(1.0);
  i.roomFromModel[3] = Vec4d(centre, 1.0);
  s.instances.push_back(i);
  return s;
}

// Four quads (side `size`), one 1.2 m in front of the head (0, 0.65, 0.3) towards each wall of
// smallCave (front, left, right, floor), each facing the head: every view draws something, and
// cheaply (8 triangles), for tests that run many frames.
inline Scene fourQuadScene(double size = 0.6) {
  Scene s = quadScene(Vec3d(0.0, 0.65, -0.9), size);
  const auto place = [&](Vec3d centre, Vec3d xAxis, Vec3d yAxis, Vec3d zAxis) {
    Instance i = s.instances[0];
    i.roomFromModel = Mat4d(Vec4d(xAxis, 0.0), Vec4d(yAxis, 0.0), Vec4d(zAxis, 0.0), Vec4d(centre, 1.0));
    i.firstPrimitiveId = static_cast<uint32_t>(2 * s.instances.size());
    s.instances.push_back(i);
  };
  place(Vec3d(-0.9, 0.65, 0.3), Vec3d(0, 0, -1), Vec3d(0, 1, 0), Vec3d(1, 0, 0));   // left, facing +x
  place(Vec3d(0.9, 0.65, 0.3), Vec3d(0, 0, 1), Vec3d(0, 1, 0), Vec3d(-1, 0, 0));    // right, facing -x
  place(Vec3d(0.0, -0.55, 0.3), Vec3d(1, 0, 0), Vec3d(0, 0, -1), Vec3d(0, 1, 0));   // floor, facing +y
  return s;
}

}  // namespace cavern::loopfixture
