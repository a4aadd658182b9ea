// Generated bench scenes (torus field, overdraw quads) and the single off-axis view.
#include "BenchScenes.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "cavern/display/Projection.h"

namespace cavern::bench {

namespace {

// Columns: the eye-facing screen basis scaled, and the origin (an affine roomFromModel).
Mat4d frame(const Vec3d& x, const Vec3d& y, const Vec3d& z, const Vec3d& origin) {
  Mat4d m(1.0);
  m[0] = Vec4d(x, 0.0);
  m[1] = Vec4d(y, 0.0);
  m[2] = Vec4d(z, 0.0);
  m[3] = Vec4d(origin, 1.0);
  return m;
}

Mesh torus(int majorSegments, int minorSegments, double majorRadius, double minorRadius) {
  Mesh m;
  m.name = "torus";
  const int nu = majorSegments, nv = minorSegments;
  m.positions.reserve(size_t(nu) * nv * 3);
  m.normals.reserve(size_t(nu) * nv * 3);
  for (int i = 0; i < nu; ++i) {
    const double u = 2.0 * std::numbers::pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2.0 * std::numbers::pi * j / nv;
      const double ring = majorRadius + minorRadius * std::cos(v);
      const Vec3d p(ring * std::cos(u), ring * std::sin(u), minorRadius * std::sin(v));
      const Vec3d n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      for (int k = 0; k < 3; ++k) {
        m.positions.push_back(float(p[k]));
        m.normals.push_back(float(n[k]));
      }
      m.bounds.extend(p);
    }
  }
  auto at = [&](int i, int j) { return uint32_t(((i % nu) * nv) + (j % nv)); };
  m.indices.reserve(size_t(nu) * nv * 6);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      // dP/du x dP/dv points outwards: (i,j) -> (i+1,j) -> (i+1,j+1) is counter-clockwise outside.
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

Mat4d rotation(const Vec3d& axis, double radians) {
  return Mat4d(glm::rotate(glm::dmat4(1.0), radians, axis));
}

}  // namespace

ViewSpec singleView(const DisplayConfig& display) {
  const Screen& wall = display.walls.at(0).screen;
  const double height = wall.height;
  const double width = height * SINGLE_VIEW_WIDTH / SINGLE_VIEW_HEIGHT;
  const Vec3d centre = wall.centre();
  const Vec3d lowerLeft = centre - 0.5 * width * wall.right - 0.5 * height * wall.up;
  const Screen screen = *Screen::fromCorners(lowerLeft, lowerLeft + width * wall.right, lowerLeft + height * wall.up);
  const Vec3d eye = centre + 2.4 * wall.normal + 0.15 * wall.right - 0.025 * wall.up;
  return computeViewSpec(screen, eye, Eye::Mono, display.viewer.nearCap);
}

Scene torusField(const ViewSpec& view, int majorSegments, int minorSegments) {
  // The eye frame's axes in the room (rows of eyeFromRoom's rotation): x right, y up, z towards the eye.
  const Vec3d right(view.eyeFromRoom[0][0], view.eyeFromRoom[1][0], view.eyeFromRoom[2][0]);
  const Vec3d up(view.eyeFromRoom[0][1], view.eyeFromRoom[1][1], view.eyeFromRoom[2][1]);
  const Vec3d back(view.eyeFromRoom[0][2], view.eyeFromRoom[1][2], view.eyeFromRoom[2][2]);
  // The frustum's cross-section 1 m in front of the eye (extents scale from the near plane).
  constexpr double LAYER = 1.0;
  const double s = LAYER / view.nearPlane;
  const double x0 = view.left * s, x1 = view.right * s, y0 = view.bottom * s, y1 = view.top * s;
  constexpr int N = 5;
  const double cellW = 0.9 * (x1 - x0) / N, cellH = 0.9 * (y1 - y0) / N;
  const double outer = 0.6 * std::max(cellW, cellH);  // overlaps neighbours on screen
  const double minor = 0.3 * outer, major = outer - minor;

  Scene scene;
  scene.source = "<torus field>";
  scene.meshes.push_back(torus(majorSegments, minorSegments, major, minor));
  SceneMaterial mat;
  mat.name = "torus";
  mat.baseColour = Vec4f(0.8f, 0.45f, 0.2f, 1.0f);
  scene.materials.push_back(mat);
  scene.meshes[0].material = 0;
  const uint32_t triangles = scene.meshes[0].triangleCount();
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      const double x = 0.5 * (x0 + x1) + (c - 0.5 * (N - 1)) * cellW;
      const double y = 0.5 * (y0 + y1) + (r - 0.5 * (N - 1)) * cellH;
      const double depth = LAYER + (((r + c) % 2) ? 0.12 : -0.12);
      const Vec3d centre = view.eyeInRoom + right * x + up * y - back * depth;
      // Tilted (in the model frame, whose axes are the screen's) 30 degrees about the horizontal (alternating sign) and a little about
      // its vertical, so each torus shows its side, some back faces and varied depth.
      const Mat4d tilt = rotation(Vec3d(1, 0, 0), ((r + c) % 2 ? 1.0 : -1.0) * std::numbers::pi / 6.0) *
                         rotation(Vec3d(0, 1, 0), 0.15 * (c - 2) + 0.1 * (r - 2));
      Instance inst;
      inst.mesh = 0;
      inst.roomFromModel = frame(right, up, back, centre) * tilt;
      inst.mirrored = false;
      inst.firstPrimitiveId = uint32_t(scene.instances.size()) * triangles;
      inst.node = "torus " + std::to_string(r) + "," + std::to_string(c);
      scene.instances.push_back(inst);
    }
  return scene;
}

Scene overdrawQuads(const ViewSpec& view, int layers) {
  const Vec3d right(view.eyeFromRoom[0][0], view.eyeFromRoom[1][0], view.eyeFromRoom[2][0]);
  const Vec3d up(view.eyeFromRoom[0][1], view.eyeFromRoom[1][1], view.eyeFromRoom[2][1]);
  const Vec3d back(view.eyeFromRoom[0][2], view.eyeFromRoom[1][2], view.eyeFromRoom[2][2]);
  Scene scene;
  scene.source = "<overdraw quads>";
  Mesh quad;
  quad.name = "quad";
  quad.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  quad.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  quad.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from +z (the eye)
  quad.bounds.extend(Vec3d(-1, -1, 0));
  quad.bounds.extend(Vec3d(1, 1, 0));
  quad.material = 0;
  scene.meshes.push_back(quad);
  Mesh quadB = quad;
  quadB.material = 1;
  scene.meshes.push_back(quadB);
  SceneMaterial a, b;
  a.name = "quad a";
  a.baseColour = Vec4f(0.3f, 0.6f, 0.9f, 1.0f);
  b.name = "quad b";
  b.baseColour = Vec4f(0.9f, 0.8f, 0.3f, 1.0f);
  b.specular = 0.5f;
  b.shininess = 64.0f;
  scene.materials = {a, b};
  constexpr double FAR = 2.4, NEAR = 0.3;
  for (int k = 0; k < layers; ++k) {
    // Geometric spacing, far to near (back to front).
    const double d = layers > 1 ? FAR * std::pow(NEAR / FAR, double(k) / (layers - 1)) : FAR;
    const double s = d / view.nearPlane;
    const double cx = 0.5 * (view.left + view.right) * s, cy = 0.5 * (view.bottom + view.top) * s;
    const double hw = 0.5 * 1.25 * (view.right - view.left) * s, hh = 0.5 * 1.25 * (view.top - view.bottom) * s;
    Instance inst;
    inst.mesh = k % 2;
    inst.roomFromModel = frame(right * hw, up * hh, back, view.eyeInRoom + right * cx + up * cy - back * d);
    inst.firstPrimitiveId = uint32_t(2 * k);
    inst.node = "layer " + std::to_string(k);
    scene.instances.push_back(inst);
  }
  return scene;
}

}  // namespace cavern::bench
