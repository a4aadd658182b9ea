// Procedural meshes built vertex by vertex in double, stored as the float arrays Mesh holds.
#include "cavern/scene/Shapes.h"

#include <cmath>
#include <numbers>

#include "MeshTools.h"

namespace cavern {

namespace {

struct MeshBuilder {
  Mesh mesh;

  uint32_t vertex(const Vec3d& p, const Vec3d& n, double u, double v) {
    const Vec3d un = glm::normalize(n);
    for (int k = 0; k < 3; ++k) mesh.positions.push_back(static_cast<float>(p[k]));
    for (int k = 0; k < 3; ++k) mesh.normals.push_back(static_cast<float>(un[k]));
    mesh.uvs.push_back(static_cast<float>(u));
    mesh.uvs.push_back(static_cast<float>(v));
    return mesh.vertexCount() - 1;
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(b);
    mesh.indices.push_back(c);
  }
  // Quad a b c d counter-clockwise seen from the front.
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // A flat rectangle: corner, then the two edge vectors (right, up), facing right x up.
  void rectangle(const Vec3d& corner, const Vec3d& right, const Vec3d& up) {
    const Vec3d n = glm::cross(right, up);
    const uint32_t a = vertex(corner, n, 0, 1);
    const uint32_t b = vertex(corner + right, n, 1, 1);
    const uint32_t c = vertex(corner + right + up, n, 1, 0);
    const uint32_t d = vertex(corner + up, n, 0, 0);
    quad(a, b, c, d);
  }
  Mesh finish(const char* name) {
    mesh.name = name;
    mesh.bounds = positionBounds(mesh.positions);
    return std::move(mesh);
  }
};

constexpr double TAU = 2.0 * std::numbers::pi;

}  // namespace

Mesh makeBox(const Vec3d& h) {
  MeshBuilder b;
  const Vec3d x(2 * h.x, 0, 0), y(0, 2 * h.y, 0), z(0, 0, 2 * h.z);
  // Each face: corner at its lower-left seen from outside, right and up edges.
  b.rectangle(Vec3d(-h.x, -h.y, h.z), x, y);    // +z
  b.rectangle(Vec3d(h.x, -h.y, -h.z), -x, y);   // -z
  b.rectangle(Vec3d(h.x, -h.y, h.z), -z, y);    // +x
  b.rectangle(Vec3d(-h.x, -h.y, -h.z), z, y);   // -x
  b.rectangle(Vec3d(-h.x, h.y, h.z), x, -z);    // +y
  b.rectangle(Vec3d(-h.x, -h.y, -h.z), x, z);   // -y
  return b.finish("box");
}

Mesh makeSphere(double radius, int slices, int stacks) {
  MeshBuilder b;
  for (int i = 0; i <= stacks; ++i) {
    const double v = double(i) / stacks;
    const double theta = v * std::numbers::pi;  // from +y
    for (int j = 0; j <= slices; ++j) {
      const double u = double(j) / slices;
      const double phi = u * TAU;
      const Vec3d n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      b.vertex(radius * n, i == 0 ? Vec3d(0, 1, 0) : i == stacks ? Vec3d(0, -1, 0) : n, u, v);
    }
  }
  const uint32_t row = uint32_t(slices) + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = uint32_t(i) * row + uint32_t(j), c = a + row;
      // a (top-left), c (below a), c+1, a+1: counter-clockwise seen from outside.
      if (i > 0) b.triangle(a, c, a + 1);
      if (i < stacks - 1) b.triangle(a + 1, c, c + 1);
    }
  return b.finish("sphere");
}

Mesh makeCylinder(double radius, double height, int sides) {
  MeshBuilder b;
  const double y0 = -0.5 * height, y1 = 0.5 * height;
  for (int j = 0; j <= sides; ++j) {
    const double u = double(j) / sides, phi = u * TAU;
    const Vec3d n(std::sin(phi), 0, std::cos(phi));
    b.vertex(Vec3d(radius * n.x, y0, radius * n.z), n, u, 1);
    b.vertex(Vec3d(radius * n.x, y1, radius * n.z), n, u, 0);
  }
  for (int j = 0; j < sides; ++j) {
    const uint32_t a = uint32_t(j) * 2;
    b.quad(a, a + 2, a + 3, a + 1);
  }
  for (int cap = 0; cap < 2; ++cap) {
    const double y = cap ? y1 : y0;
    const Vec3d n(0, cap ? 1 : -1, 0);
    const uint32_t centre = b.vertex(Vec3d(0, y, 0), n, 0.5, 0.5);
    for (int j = 0; j <= sides; ++j) {
      const double phi = double(j) / sides * TAU;
      b.vertex(Vec3d(radius * std::sin(phi), y, radius * std::cos(phi)), n, 0.5 + 0.5 * std::sin(phi),
               0.5 - 0.5 * std::cos(phi));
    }
    for (int j = 0; j < sides; ++j) {
      const uint32_t a = centre + 1 + uint32_t(j);
      if (cap) b.triangle(centre, a, a + 1);
      else b.triangle(centre, a + 1, a);
    }
  }
  return b.finish("cylinder");
}

Mesh makeTorus(double ringRadius, double tubeRadius, int ringSegments, int tubeSegments) {
  MeshBuilder b;
  for (int i = 0; i <= ringSegments; ++i) {
    const double u = double(i) / ringSegments, phi = u * TAU;
    const Vec3d out(std::sin(phi), 0, std::cos(phi));  // from the axis to the tube's centre
    for (int j = 0; j <= tubeSegments; ++j) {
      const double v = double(j) / tubeSegments, psi = v * TAU;
      const Vec3d n = std::cos(psi) * out + std::sin(psi) * Vec3d(0, 1, 0);
      b.vertex(ringRadius * out + tubeRadius * n, n, u, v);
    }
  }
  const uint32_t row = uint32_t(tubeSegments) + 1;
  for (int i = 0; i < ringSegments; ++i)
    for (int j = 0; j < tubeSegments; ++j) {
      const uint32_t a = uint32_t(i) * row + uint32_t(j);
      b.quad(a, a + row, a + row + 1, a + 1);
    }
  return b.finish("torus");
}

Mesh makeQuad(double width, double height) {
  MeshBuilder b;
  b.rectangle(Vec3d(-0.5 * width, -0.5 * height, 0), Vec3d(width, 0, 0), Vec3d(0, height, 0));
  return b.finish("quad");
}

Mesh makeFloorGrid(double xMin, double xMax, double zMin, double zMax, double spacing, double lineWidth) {
  MeshBuilder b;
  const double h = 0.5 * lineWidth;
  const int nx = static_cast<int>(std::floor((xMax - xMin) / spacing + 1e-9));
  const int nz = static_cast<int>(std::floor((zMax - zMin) / spacing + 1e-9));
  // Seen from +y, right = +x and up = -z keep the normal at +y.
  for (int i = 0; i <= nx; ++i) {
    const double x = xMin + i * spacing;
    b.rectangle(Vec3d(x - h, 0, zMax), Vec3d(lineWidth, 0, 0), Vec3d(0, 0, zMin - zMax));
  }
  for (int k = 0; k <= nz; ++k) {
    const double z = zMin + k * spacing;
    b.rectangle(Vec3d(xMin, 0, z + h), Vec3d(xMax - xMin, 0, 0), Vec3d(0, 0, -lineWidth));
  }
  return b.finish("floor grid");
}

}  // namespace cavern
