// A bounding-volume hierarchy over boxes for ray queries: visits the boxes a ray enters, nearest first.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "cavern/math/Bounds.h"

namespace cavern {

class RayBvh {
public:
  static constexpr uint32_t LEAF_ITEMS = 4;  // items per leaf, at most

  RayBvh() = default;
  // Item i is boxes[i]; empty boxes are never visited. Median split on the widest centroid axis.
  explicit RayBvh(std::span<const Aabb> boxes);

  // Calls test(item, tMax) for every item whose box the ray origin + t dir meets for t in
  // [tMin, tMax], nearer subtrees first; test returns the new tMax (the nearest hit so far, or
  // tMax unchanged), which prunes what lies behind it. dir need not be unit; NaN rays visit nothing.
  template <class Test>
  void traverse(const Vec3d& origin, const Vec3d& dir, double tMin, double tMax, Test&& test) const;

  std::size_t nodeCount() const noexcept { return mNodes.size(); }

private:
  struct Node {
    Aabb box;
    uint32_t first = 0;  // leaf: first of mItems; inner: index of the second child (the first follows)
    uint32_t count = 0;  // leaf: items; inner: 0
  };
  uint32_t build(std::vector<uint32_t>& items, uint32_t begin, uint32_t end, std::span<const Aabb> boxes);
  // Entry distance of the ray into `box` within [tMin, tMax], or +inf when it misses.
  static double enter(const Aabb& box, const Vec3d& origin, const Vec3d& invDir, double tMin, double tMax) noexcept;

  std::vector<Node> mNodes;
  std::vector<uint32_t> mItems;
};

template <class Test>
void RayBvh::traverse(const Vec3d& origin, const Vec3d& dir, double tMin, double tMax, Test&& test) const {
  if (mNodes.empty() || !(tMin <= tMax)) return;
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(origin[a]) || !std::isfinite(dir[a])) return;
  const Vec3d invDir(1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z);  // +-inf for axis-parallel rays
  std::pair<uint32_t, double> stack[64];
  int top = 0;
  const double t0 = enter(mNodes[0].box, origin, invDir, tMin, tMax);
  if (!(t0 <= tMax)) return;
  stack[top++] = {0u, t0};
  while (top > 0) {
    const auto [index, tEnter] = stack[--top];
    if (tEnter > tMax) continue;  // a nearer hit was found since it was pushed
    const Node& n = mNodes[index];
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) tMax = std::min(tMax, test(mItems[i], tMax));
      continue;
    }
    const uint32_t a = index + 1, b = n.first;
    const double ta = enter(mNodes[a].box, origin, invDir, tMin, tMax);
    const double tb = enter(mNodes[b].box, origin, invDir, tMin, tMax);
    // Push the farther child first so the nearer one is visited next.
    if (ta <= tb) {
      if (tb <= tMax && top < 64) stack[top++] = {b, tb};
      if (ta <= tMax && top < 64) stack[top++] = {a, ta};
    } else {
      if (ta <= tMax && top < 64) stack[top++] = {a, ta};
      if (tb <= tMax && top < 64) stack[top++] = {b, tb};
    }
  }
}

}  // namespace cavern
