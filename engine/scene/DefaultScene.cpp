// The embedded default scene, built in code for cavern's shipped cave4 display: objects in front
// of, on and behind the wall planes, and objects that cross the seams between walls.
#include "cavern/scene/DefaultScene.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "ScenePlacement.h"
#include "cavern/scene/Shapes.h"

namespace cavern {

namespace {

// cave4's layout in its +y-up room frame (metres): origin at the CAVE's centre 1 m above the
// floor; front wall z = -1.5, left x = -1.5, right x = +1.5 (3 m wide, y from -1 to 1.25);
// floor y = -1; the viewer's head near (0, 0.65, 0.3).
constexpr double FRONT_Z = -1.5;
constexpr double LEFT_X = -1.5;
constexpr double RIGHT_X = 1.5;
constexpr double FLOOR_Y = -1.0;

constexpr double DEG = std::numbers::pi / 180.0;

// 64 x 64 texels, 8 x 8 cells, light and dark grey; the top-left cell is red so the texture's
// orientation shows (row 0 = the image's top = v 0).
Texture makeChecker() {
  Texture t;
  t.name = "checker (procedural)";
  t.width = 64;
  t.height = 64;
  t.texels.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int cx = x / 8, cy = y / 8;
      Vec3f c = ((cx + cy) % 2 == 0) ? Vec3f(0.85f) : Vec3f(0.08f);
      if (cx == 0 && cy == 0) c = Vec3f(0.8f, 0.05f, 0.05f);
      float* p = &t.texels[(size_t(y) * 64 + size_t(x)) * 4];
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 1.0f;
    }
  return t;
}

SceneMaterial material(const char* name, Vec3f colour, int texture = -1, bool doubleSided = false, bool unlit = false,
                       float specular = 0.25f, float shininess = 32.0f) {
  SceneMaterial m;
  m.name = name;
  m.baseColour = Vec4f(colour, 1.0f);
  m.baseColourTexture = texture;
  m.doubleSided = doubleSided;
  m.unlit = unlit;
  m.specular = specular;
  m.shininess = shininess;
  return m;
}

Mat4d translate(const Vec3d& t) { return glm::translate(Mat4d(1.0), t); }
Mat4d rotate(double degrees, const Vec3d& axis) { return glm::rotate(Mat4d(1.0), degrees * DEG, axis); }

// A unit box (edge 1) stretched into a bar from a to b with a square cross-section `width`.
Mat4d barBetween(const Vec3d& a, const Vec3d& b, double width) {
  const Vec3d d = b - a;
  const double length = glm::length(d);
  const Vec3d x = d / length;
  const Vec3d helper = std::abs(x.y) < 0.9 ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0);
  const Vec3d z = glm::normalize(glm::cross(x, helper));
  const Vec3d y = glm::cross(z, x);
  Mat4d m(1.0);
  m[0] = Vec4d(x * length, 0.0);
  m[1] = Vec4d(y * width, 0.0);
  m[2] = Vec4d(z * width, 0.0);
  m[3] = Vec4d(0.5 * (a + b), 1.0);
  return m;
}

}  // namespace

Scene makeDefaultScene(UpAxis up) {
  Scene s;
  s.source = "<default scene>";
  s.textures.push_back(makeChecker());

  enum : int { CHECKER, RED, BLUE_CHECKER, GREEN, YELLOW, ORANGE, GRID, PURPLE, GREY };
  s.materials = {
      material("checker", Vec3f(1.0f), 0, true),
      material("red", Vec3f(0.8f, 0.08f, 0.06f), -1, false, false, 0.5f, 64.0f),
      material("blue checker", Vec3f(0.45f, 0.65f, 1.0f), 0),
      material("green", Vec3f(0.15f, 0.6f, 0.2f)),
      material("yellow", Vec3f(0.9f, 0.72f, 0.08f), -1, false, false, 0.6f, 96.0f),
      material("orange", Vec3f(0.95f, 0.4f, 0.08f)),
      material("grid", Vec3f(0.55f, 0.6f, 0.7f), -1, true, true),
      material("purple", Vec3f(0.55f, 0.25f, 0.7f), -1, true),
      material("grey", Vec3f(0.6f)),
  };

  auto addMesh = [&](Mesh m, int mat) {
    m.material = mat;
    s.meshes.push_back(std::move(m));
    return static_cast<int>(s.meshes.size()) - 1;
  };
  const int grid = addMesh(makeFloorGrid(-3.0, 3.0, -4.5, 1.5, 0.5, 0.012), GRID);
  const int panel = addMesh(makeQuad(1.2, 0.9), CHECKER);
  const int sidePanel = addMesh(makeQuad(0.9, 0.6), PURPLE);
  const int sphere = addMesh(makeSphere(0.15, 48, 24), RED);
  const int cube = addMesh(makeBox(Vec3d(0.1)), BLUE_CHECKER);
  const int column = addMesh(makeCylinder(0.15, 2.5, 48), GREEN);
  const int block = addMesh(makeBox(Vec3d(0.5)), GREY);       // unit box, scaled per instance
  const int ring = addMesh(makeTorus(1.5, 0.025, 160, 16), YELLOW);
  const int bar = addMesh(makeBox(Vec3d(0.5)), ORANGE);       // unit box, stretched into bars

  auto place = [&](int mesh, const char* name, const Mat4d& roomFromModel) {
    Instance inst;
    inst.mesh = mesh;
    inst.roomFromModel = roomFromModel;
    inst.node = name;
    s.instances.push_back(std::move(inst));
  };

  // On the wall planes (zero parallax): the floor grid on the floor plane, running on beyond the
  // front and side walls; a checkerboard lying exactly in the front wall; panels on the side walls.
  place(grid, "floorGrid", translate(Vec3d(0, FLOOR_Y, 0)));
  place(panel, "frontWallPanel", translate(Vec3d(0, 0.25, FRONT_Z)));
  place(sidePanel, "leftWallPanel", translate(Vec3d(LEFT_X, 0.3, -0.6)) * rotate(90, Vec3d(0, 1, 0)));
  place(sidePanel, "rightWallPanel", translate(Vec3d(RIGHT_X, 0.3, -0.6)) * rotate(-90, Vec3d(0, 1, 0)));

  // In front of the walls (negative parallax), 0.5-1 m from the viewer's head.
  place(sphere, "floatingSphere", translate(Vec3d(-0.35, 0.45, -0.4)));
  place(cube, "floatingCube",
        translate(Vec3d(0.35, 0.35, -0.3)) * rotate(30, Vec3d(0, 1, 0)) * rotate(20, Vec3d(1, 0, 0)));

  // Behind the walls (positive parallax): columns and boxes beyond the front wall, a column
  // beyond the left wall and a box beyond the right one.
  place(column, "columnBehindFrontLeft", translate(Vec3d(-1.0, FLOOR_Y + 1.25, -3.0)));
  place(column, "columnBehindFrontRight", translate(Vec3d(1.0, FLOOR_Y + 1.25, -3.0)));
  place(block, "boxBehindFront", translate(Vec3d(0.0, FLOOR_Y + 0.25, -3.0)) * glm::scale(Mat4d(1.0), Vec3d(0.5)));
  place(block, "boxBehindFrontTop",
        translate(Vec3d(0.05, FLOOR_Y + 0.65, -3.0)) * rotate(20, Vec3d(0, 1, 0)) * glm::scale(Mat4d(1.0), Vec3d(0.3)));
  place(column, "columnBeyondLeft", translate(Vec3d(-2.6, FLOOR_Y + 1.25, -0.6)));
  place(block, "boxBeyondRight", translate(Vec3d(2.6, FLOOR_Y + 0.25, -0.8)) * glm::scale(Mat4d(1.0), Vec3d(0.5)));

  // Across the seams: a horizontal ring through the front-left and front-right corners (half
  // inside the CAVE, half beyond the front wall); a bar through the floor/front-wall seam line
  // (below the floor beyond the front wall, rising into the CAVE); a bar through both side walls.
  place(ring, "cornerRing", translate(Vec3d(0.0, 0.9, FRONT_Z)));
  place(bar, "floorSeamBar", barBetween(Vec3d(0.6, -1.5, -2.0), Vec3d(0.6, 0.0, -0.5), 0.04));
  place(bar, "sideWallsBar", barBetween(Vec3d(-2.2, -0.2, -1.0), Vec3d(2.2, -0.2, -1.0), 0.04));

  uint32_t nextId = 0;
  for (Instance& inst : s.instances) {
    inst.firstPrimitiveId = nextId;
    nextId += s.meshes[static_cast<size_t>(inst.mesh)].triangleCount();
  }

  s.lights.directionalTowardsLight = Vec3d(0.3, 0.8, 0.5);
  s.lights.directionalColour = Vec3d(0.75);
  s.lights.pointPosition = Vec3d(0.0, 1.1, 0.0);
  s.lights.pointColour = Vec3d(0.5);
  s.lights.ambient = Vec3d(0.1);

  // The layout is written for a +y-up room; turn all of it (lights too) to the room's up.
  const Mat4d roomFromLayout = glm::mat4_cast(rotationBetweenUpAxes(UpAxis::PosY, up));
  for (Instance& inst : s.instances) inst.roomFromModel = roomFromLayout * inst.roomFromModel;
  s.lights.directionalTowardsLight = transformVector(roomFromLayout, s.lights.directionalTowardsLight);
  s.lights.pointPosition = transformPoint(roomFromLayout, s.lights.pointPosition);
  markMirrored(s);
  return s;
}

}  // namespace cavern
