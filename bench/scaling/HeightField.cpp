// A bumpy grid sheet of a requested triangle count.
#include "HeightField.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cavern::bench {

Scene makeHeightField(uint32_t triangles) {
  constexpr double X0 = -2.0, X1 = 2.0, Y0 = -1.5, Y1 = 1.5, Z = -2.0;
  constexpr double AMPLITUDE = 0.04, WAVELENGTH = 0.6;
  const double quads = std::max(1.0, triangles / 2.0);
  const int nx = std::max(1, static_cast<int>(std::lround(std::sqrt(quads * (X1 - X0) / (Y1 - Y0)))));
  const int ny = std::max(1, static_cast<int>(std::lround(quads / nx)));
  Mesh m;
  m.name = "heightField";
  m.positions.reserve(size_t(nx + 1) * (ny + 1) * 3);
  m.normals.reserve(size_t(nx + 1) * (ny + 1) * 3);
  const double k = 2.0 * std::numbers::pi / WAVELENGTH;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = X0 + (X1 - X0) * i / nx, y = Y0 + (Y1 - Y0) * j / ny;
      const double z = Z + AMPLITUDE * std::sin(k * x) * std::sin(k * y);
      const double dzdx = AMPLITUDE * k * std::cos(k * x) * std::sin(k * y);
      const double dzdy = AMPLITUDE * k * std::sin(k * x) * std::cos(k * y);
      const Vec3d p(x, y, z), n = glm::normalize(Vec3d(-dzdx, -dzdy, 1.0));
      for (int c = 0; c < 3; ++c) {
        m.positions.push_back(static_cast<float>(p[c]));
        m.normals.push_back(static_cast<float>(n[c]));
      }
      m.bounds.extend(p);
    }
  m.indices.reserve(size_t(nx) * ny * 6);
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // x right, y up: (p00, p10, p11) and (p00, p11, p01) are counter-clockwise seen from +z.
      const uint32_t p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1), p11 = at(i + 1, j + 1);
      m.indices.insert(m.indices.end(), {p00, p10, p11, p00, p11, p01});
    }
  Scene s;
  s.source = "height field " + std::to_string(nx) + "x" + std::to_string(ny) + " quads";
  s.meshes.push_back(std::move(m));
  Instance inst;
  inst.mesh = 0;
  inst.node = "heightField";
  s.instances.push_back(inst);
  return s;
}

}  // namespace cavern::bench
