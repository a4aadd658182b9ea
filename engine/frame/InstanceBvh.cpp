// Building and querying the instance hierarchy: median splits on the widest axis, plane masks.
#include "cavern/frame/InstanceBvh.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace cavern {

namespace {

// Where a box lies against a plane: -1 outside, +1 inside, 0 across (or NaN: across).
int side(const Vec3d& centre, const Vec3d& halfExtent, const Vec4d& p) noexcept {
  const double s = p.x * centre.x + p.y * centre.y + p.z * centre.z + p.w;
  const double r = std::fabs(p.x) * halfExtent.x + std::fabs(p.y) * halfExtent.y + std::fabs(p.z) * halfExtent.z;
  if (s + r < 0.0) return -1;
  if (s - r >= 0.0) return 1;
  return 0;
}

}  // namespace

InstanceBvh::InstanceBvh(std::span<const Aabb> boxes) : mItemBoxes(boxes.begin(), boxes.end()) {
  std::vector<uint32_t> items;
  for (uint32_t i = 0; i < boxes.size(); ++i)
    if (!boxes[i].empty()) items.push_back(i);
  if (items.empty()) return;
  mNodes.reserve(2 * items.size() / INSTANCE_BVH_LEAF_ITEMS + 2);
  mItems.reserve(items.size());
  build(items, 0, static_cast<uint32_t>(items.size()), boxes);
}

uint32_t InstanceBvh::build(std::vector<uint32_t>& items, uint32_t begin, uint32_t end, std::span<const Aabb> boxes) {
  const uint32_t index = static_cast<uint32_t>(mNodes.size());
  mNodes.emplace_back();
  Aabb box, centres;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(boxes[items[i]]);
    centres.extend(boxes[items[i]].centre());
  }
  mNodes[index].centre = box.centre();
  mNodes[index].halfExtent = 0.5 * box.extent();
  const Vec3d spread = centres.extent();
  if (end - begin <= INSTANCE_BVH_LEAF_ITEMS || !(std::max({spread.x, spread.y, spread.z}) > 0.0)) {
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
  const uint32_t second = build(items, middle, end, boxes);
  mNodes[index].first = second;
  mNodes[index].count = 0;
  return index;
}

void InstanceBvh::query(std::span<const Vec4d> planes, std::vector<Hit>& out) const {
  if (mNodes.empty()) return;
  if (planes.size() > 32) {  // more than a mask holds: every item, every plane to be tested
    for (uint32_t i = 0; i < mItemBoxes.size(); ++i)
      if (!mItemBoxes[i].empty()) out.push_back(Hit{i, ~0u});
    return;
  }
  const size_t from = out.size();
  const uint32_t all = planes.size() == 32 ? ~0u : (1u << planes.size()) - 1u;
  visit(0, all, planes, out);
  std::sort(out.begin() + from, out.end(), [](const Hit& a, const Hit& b) { return a.item < b.item; });
}

void InstanceBvh::visit(uint32_t node, uint32_t mask, std::span<const Vec4d> planes, std::vector<Hit>& out) const {
  for (;;) {
    const Node& n = mNodes[node];
    for (uint32_t m = mask; m; m &= m - 1) {
      const int p = std::countr_zero(m);
      const int s = side(n.centre, n.halfExtent, planes[p]);
      if (s < 0) return;
      if (s > 0) mask &= ~(1u << p);
    }
    if (n.count > 0) {
      for (uint32_t k = n.first; k < n.first + n.count; ++k) {
        const uint32_t item = mItems[k];
        const Aabb& b = mItemBoxes[item];
        const Vec3d centre = b.centre(), half = 0.5 * b.extent();
        uint32_t straddled = 0;
        bool outside = false;
        for (uint32_t m = mask; m && !outside; m &= m - 1) {
          const int p = std::countr_zero(m);
          const int s = side(centre, half, planes[p]);
          outside = s < 0;
          if (s == 0) straddled |= 1u << p;
        }
        if (!outside) out.push_back(Hit{item, straddled});
      }
      return;
    }
    visit(node + 1, mask, planes, out);
    node = n.first;
  }
}

}  // namespace cavern
