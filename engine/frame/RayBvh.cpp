// Building the ray hierarchy (median splits on the widest centroid axis) and the slab test.
#include "cavern/frame/RayBvh.h"

#include <limits>

namespace cavern {

RayBvh::RayBvh(std::span<const Aabb> boxes) {
  std::vector<uint32_t> items;
  for (uint32_t i = 0; i < boxes.size(); ++i)
    if (!boxes[i].empty()) items.push_back(i);
  if (items.empty()) return;
  mNodes.reserve(2 * items.size() / LEAF_ITEMS + 2);
  mItems.reserve(items.size());
  build(items, 0, static_cast<uint32_t>(items.size()), boxes);
}

uint32_t RayBvh::build(std::vector<uint32_t>& items, uint32_t begin, uint32_t end, std::span<const Aabb> boxes) {
  const uint32_t index = static_cast<uint32_t>(mNodes.size());
  mNodes.emplace_back();
  Aabb box, centres;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(boxes[items[i]]);
    centres.extend(boxes[items[i]].centre());
  }
  mNodes[index].box = box;
  const Vec3d spread = centres.extent();
  // Depth stays below the traversal stack's 64 entries: median splits halve the items each level.
  if (end - begin <= LEAF_ITEMS || !(std::max({spread.x, spread.y, spread.z}) > 0.0)) {
    mNodes[index].first = static_cast<uint32_t>(mItems.size());
    mNodes[index].count = end - begin;
    mItems.insert(mItems.end(), items.begin() + begin, items.begin() + end);
    return index;
  }
  const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
  const uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + middle, items.begin() + end, [&](uint32_t a, uint32_t b) {
    const double ca = boxes[a].centre()[axis], cb = boxes[b].centre()[axis];
    return ca < cb || (ca == cb && a < b);
  });
  build(items, begin, middle, boxes);
  mNodes[index].first = build(items, middle, end, boxes);
  mNodes[index].count = 0;
  return index;
}

double RayBvh::enter(const Aabb& box, const Vec3d& o, const Vec3d& inv, double tMin, double tMax) noexcept {
  double lo = tMin, hi = tMax;
  for (int a = 0; a < 3; ++a) {
    double t1 = (box.lower[a] - o[a]) * inv[a];
    double t2 = (box.upper[a] - o[a]) * inv[a];
    if (std::isnan(t1) || std::isnan(t2)) {  // ray in the slab's plane (0 * inf): inside iff within it
      if (o[a] < box.lower[a] || o[a] > box.upper[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    if (t1 > t2) std::swap(t1, t2);
    // Widen the far side by a few ulps so rays grazing a face are not lost to rounding.
    t2 += std::fabs(t2) * (4.0 * std::numeric_limits<double>::epsilon());
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
    if (lo > hi) return std::numeric_limits<double>::infinity();
  }
  return lo;
}

}  // namespace cavern
