// A closed UV sphere for the frame tests (culling and cluster tests share it).
#pragma once

#include <cmath>

#include "cavern/scene/Scene.h"

namespace cavern::frametest {

// Radius r around the origin, counter-clockwise seen from outside, unit normals, bounds set;
// poles are single rows of vertices (degenerate triangles there are left out).
inline Mesh uvSphere(int slices, int stacks, float r) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double theta = 3.14159265358979 * j / stacks, phi = 2 * 3.14159265358979 * i / slices;
      const Vec3f n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi)));
      const Vec3f p = r * n;
      m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
      m.bounds.extend(Vec3d(p));
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const uint32_t a = j * (slices + 1) + i, b = a + 1, c = a + slices + 1, d = c + 1;
      if (j > 0) m.indices.insert(m.indices.end(), {a, b, c});
      if (j + 1 < stacks) m.indices.insert(m.indices.end(), {b, d, c});
    }
  return m;
}

}  // namespace cavern::frametest
