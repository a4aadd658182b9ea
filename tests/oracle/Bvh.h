// A bounding-volume hierarchy (binned SAH) over boxes, in double, with a conservative ray traversal.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "cavern/math/Bounds.h"
#include "cavern/math/Types.h"

namespace cavern::oracle {

struct BvhNode {
  Vec3d lower{0.0};  // box of its items (exact min/max of their boxes), metres
  Vec3d upper{0.0};
  uint32_t first = 0;  // leaf: first index into Bvh::order(); inner: index of the second child
  uint32_t count = 0;  // leaf: number of items; 0: inner node (first child at this index + 1)
};

class Bvh {
public:
  // Builds over items with these boxes (binned surface-area heuristic, 16 bins, leaves of at
  // most MAX_LEAF items, a leaf as soon as splitting does not pay).
  void build(std::span<const Aabb> boxes);

  // Calls visit(item) for every item whose leaf box the ray o + t d may cross with
  // tMin <= t <= tLimit (tLimit is re-read after every visit, so visit may shrink it).
  // Conservative: the slab interval is widened for rounding (Ize 2013), so an item the
  // ray hits in that range is always visited.
  template <class Visit>
  void traverse(const Vec3d& o, const Vec3d& d, double tMin, const double& tLimit, Visit&& visit) const;

  const std::vector<uint32_t>& order() const noexcept { return mOrder; }
  const std::vector<BvhNode>& nodes() const noexcept { return mNodes; }

  static constexpr uint32_t MAX_LEAF = 4;
  // The build keeps the depth below MAX_DEPTH (median splits past it), so the traversal stack
  // (one entry per level plus one) never overflows.
  static constexpr int MAX_DEPTH = 100;
  static constexpr int STACK_SIZE = MAX_DEPTH + 2;

private:
  uint32_t buildRange(std::span<const Aabb> boxes, const std::vector<Vec3d>& centroids, uint32_t begin, uint32_t end,
                      int depth);

  std::vector<BvhNode> mNodes;
  std::vector<uint32_t> mOrder;
};

// The ray interval [tNear, tFar] inside a box, widened by a few ulps; empty when tNear > tFar.
struct SlabRay {
  Vec3d origin{0.0};
  Vec3d inverse{0.0};  // 1 / direction (infinite where a component is 0)
  bool zero[3] = {false, false, false};

  SlabRay(const Vec3d& o, const Vec3d& d) : origin(o) {
    for (int k = 0; k < 3; ++k) {
      zero[k] = d[k] == 0.0;
      inverse[k] = zero[k] ? 0.0 : 1.0 / d[k];
    }
  }

  bool interval(const Vec3d& lower, const Vec3d& upper, double& tNear, double& tFar) const {
    tNear = -std::numeric_limits<double>::infinity();
    tFar = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (zero[k]) {
        if (origin[k] < lower[k] || origin[k] > upper[k]) return false;
        continue;
      }
      double t0 = (lower[k] - origin[k]) * inverse[k];
      double t1 = (upper[k] - origin[k]) * inverse[k];
      if (t0 > t1) std::swap(t0, t1);
      tNear = std::max(tNear, t0);
      tFar = std::min(tFar, t1);
    }
    // Rounding of the subtraction and product: widen by 1 + 2 gamma(3) (Ize, JCGT 2013).
    constexpr double WIDEN = 1.0 + 2.0 * (3.0 * 0x1p-53) / (1.0 - 3.0 * 0x1p-53);
    tFar *= tFar > 0 ? WIDEN : 1.0 / WIDEN;
    tNear *= tNear > 0 ? 1.0 / WIDEN : WIDEN;
    return tNear <= tFar;
  }
};

template <class Visit>
void Bvh::traverse(const Vec3d& o, const Vec3d& d, double tMin, const double& tLimit, Visit&& visit) const {
  if (mNodes.empty()) return;
  const SlabRay ray(o, d);
  struct Entry {
    uint32_t node;
    double tNear;
  };
  Entry stack[STACK_SIZE];
  int top = 0;
  double tn = 0, tf = 0;
  if (!ray.interval(mNodes[0].lower, mNodes[0].upper, tn, tf) || tf < tMin || tn > tLimit) return;
  stack[top++] = {0, tn};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.tNear > tLimit) continue;  // the limit shrank since it was pushed
    const BvhNode& n = mNodes[e.node];
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) visit(mOrder[i]);
      continue;
    }
    const uint32_t a = e.node + 1, b = n.first;
    double an = 0, af = 0, bn = 0, bf = 0;
    const bool hitA = ray.interval(mNodes[a].lower, mNodes[a].upper, an, af) && af >= tMin && an <= tLimit;
    const bool hitB = ray.interval(mNodes[b].lower, mNodes[b].upper, bn, bf) && bf >= tMin && bn <= tLimit;
    // Push the farther child first so the nearer is visited first (tLimit shrinks sooner).
    if (hitA && hitB) {
      if (an <= bn) {
        stack[top++] = {b, bn};
        stack[top++] = {a, an};
      } else {
        stack[top++] = {a, an};
        stack[top++] = {b, bn};
      }
    } else if (hitA) {
      stack[top++] = {a, an};
    } else if (hitB) {
      stack[top++] = {b, bn};
    }
  }
}

}  // namespace cavern::oracle
