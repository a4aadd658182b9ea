// Bounds, flat and repaired normals, and strip/fan conversion for scene meshes.
#include "MeshTools.h"

#include <cmath>

namespace cavern {

namespace {

Vec3d position(const Mesh& m, uint32_t v) {
  const size_t i = size_t{v} * 3;
  return Vec3d(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
}

// Twice the triangle's area times its unit normal (counter-clockwise front), in double.
Vec3d areaNormal(const Mesh& m, size_t triangle) {
  const Vec3d p0 = position(m, m.indices[triangle * 3]);
  const Vec3d p1 = position(m, m.indices[triangle * 3 + 1]);
  const Vec3d p2 = position(m, m.indices[triangle * 3 + 2]);
  return glm::cross(p1 - p0, p2 - p0);
}

void setNormal(std::vector<float>& normals, uint32_t v, const Vec3d& n) {
  const size_t i = size_t{v} * 3;
  normals[i] = static_cast<float>(n.x);
  normals[i + 1] = static_cast<float>(n.y);
  normals[i + 2] = static_cast<float>(n.z);
}

const Vec3d FALLBACK_NORMAL{0.0, 0.0, 1.0};

}  // namespace

Aabb positionBounds(const std::vector<float>& positions) noexcept {
  Aabb box;
  for (size_t i = 0; i + 2 < positions.size(); i += 3)
    box.extend(Vec3d(positions[i], positions[i + 1], positions[i + 2]));
  return box;
}

size_t computeFlatNormals(Mesh& mesh) {
  const uint32_t originalCount = mesh.vertexCount();
  const bool hasUvs = mesh.uvs.size() == size_t{originalCount} * 2;
  // copies[v]: the vertices (v itself first, then duplicates) that carry v's position.
  std::vector<std::vector<uint32_t>> copies(originalCount);
  std::vector<Vec3d> normal(originalCount, Vec3d(0.0));  // per output vertex
  const size_t triangles = mesh.indices.size() / 3;

  auto duplicate = [&](uint32_t v) -> uint32_t {
    const uint32_t nv = mesh.vertexCount();
    for (int k = 0; k < 3; ++k) mesh.positions.push_back(mesh.positions[size_t{v} * 3 + k]);
    if (hasUvs)
      for (int k = 0; k < 2; ++k) mesh.uvs.push_back(mesh.uvs[size_t{v} * 2 + k]);
    normal.push_back(Vec3d(0.0));
    return nv;
  };

  std::vector<size_t> degenerate;
  for (size_t t = 0; t < triangles; ++t) {
    const Vec3d a = areaNormal(mesh, t);
    const double len = glm::length(a);
    if (!(len > 0.0)) {
      degenerate.push_back(t);
      continue;
    }
    const Vec3d n = a / len;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh.indices[t * 3 + c];
      std::vector<uint32_t>& list = copies[v];
      uint32_t use = UINT32_MAX;
      for (uint32_t cand : list)
        if (glm::dot(normal[cand], n) >= 1.0 - 1e-9) { use = cand; break; }
      if (use == UINT32_MAX) {
        use = list.empty() ? v : duplicate(v);
        normal[use] = n;
        list.push_back(use);
      }
      mesh.indices[t * 3 + c] = use;
    }
  }
  for (size_t t : degenerate) {
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh.indices[t * 3 + c];
      if (copies[v].empty()) {
        normal[v] = FALLBACK_NORMAL;
        copies[v].push_back(v);
      }
      mesh.indices[t * 3 + c] = copies[v].front();
    }
  }
  mesh.normals.assign(size_t{mesh.vertexCount()} * 3, 0.0f);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v)
    setNormal(mesh.normals, v, glm::length(normal[v]) > 0.0 ? normal[v] : FALLBACK_NORMAL);
  return mesh.vertexCount() - originalCount;
}

NormalRepair repairNormals(Mesh& mesh) {
  NormalRepair result;
  const uint32_t count = mesh.vertexCount();
  std::vector<char> bad(count, 0);
  for (uint32_t v = 0; v < count; ++v) {
    const size_t i = size_t{v} * 3;
    const Vec3d n(mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]);
    const double len = glm::length(n);
    if (!std::isfinite(len) || !(len >= 1e-6)) {
      bad[v] = 1;
      ++result.replaced;
      continue;
    }
    if (std::abs(len - 1.0) > 1e-3) ++result.renormalized;
    setNormal(mesh.normals, v, n / len);
  }
  if (result.replaced == 0) return result;
  std::vector<Vec3d> sum(count, Vec3d(0.0));
  const size_t triangles = mesh.indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t* tri = &mesh.indices[t * 3];
    if (!bad[tri[0]] && !bad[tri[1]] && !bad[tri[2]]) continue;
    const Vec3d a = areaNormal(mesh, t);
    for (int c = 0; c < 3; ++c)
      if (bad[tri[c]]) sum[tri[c]] += a;
  }
  for (uint32_t v = 0; v < count; ++v) {
    if (!bad[v]) continue;
    const double len = glm::length(sum[v]);
    setNormal(mesh.normals, v, len > 0.0 ? sum[v] / len : FALLBACK_NORMAL);
  }
  return result;
}

std::vector<uint32_t> stripToTriangles(const std::vector<uint32_t>& strip) {
  std::vector<uint32_t> out;
  if (strip.size() < 3) return out;
  out.reserve((strip.size() - 2) * 3);
  for (size_t i = 0; i + 2 < strip.size(); ++i) {
    const size_t odd = i % 2;
    out.push_back(strip[i]);
    out.push_back(strip[i + 1 + odd]);
    out.push_back(strip[i + 2 - odd]);
  }
  return out;
}

std::vector<uint32_t> fanToTriangles(const std::vector<uint32_t>& fan) {
  std::vector<uint32_t> out;
  if (fan.size() < 3) return out;
  out.reserve((fan.size() - 2) * 3);
  for (size_t i = 0; i + 2 < fan.size(); ++i) {
    out.push_back(fan[i + 1]);
    out.push_back(fan[i + 2]);
    out.push_back(fan[0]);
  }
  return out;
}

}  // namespace cavern
