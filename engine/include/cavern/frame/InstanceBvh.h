// A bounding-volume hierarchy over room-space boxes (one per mesh instance): a view's frustum
// finds the instances it may see without testing each one.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "cavern/math/Bounds.h"
#include "cavern/math/Types.h"

namespace cavern {

// Items per leaf, at most: a leaf's items are tested one by one against the planes the leaf
// straddles, which costs about what one more level of nodes would.
inline constexpr uint32_t INSTANCE_BVH_LEAF_ITEMS = 4;

class InstanceBvh {
public:
  // An item whose box is not outside any plane; bit i of straddled is set when the box crosses
  // plane i (bit clear: inside it entirely, its contents need no test against it).
  struct Hit {
    uint32_t item = 0;
    uint32_t straddled = 0;
  };

  InstanceBvh() = default;
  // Item i is boxes[i]; empty boxes are never hit.
  explicit InstanceBvh(std::span<const Aabb> boxes);

  // Appends to `out`, in increasing item order, every item whose box is not entirely outside
  // one of `planes` (x in the boxes' frame is inside plane p when dot(p.xyz, x) + p.w >= 0; at
  // most 32 planes; they need not be unit).
  void query(std::span<const Vec4d> planes, std::vector<Hit>& out) const;

  size_t nodeCount() const noexcept { return mNodes.size(); }

private:
  struct Node {
    Vec3d centre{0.0};
    Vec3d halfExtent{0.0};
    uint32_t first = 0;  // leaf: first of mItems; inner node: index of its second child
    uint32_t count = 0;  // leaf: items in it; inner node: 0 (its first child follows it)
  };
  uint32_t build(std::vector<uint32_t>& items, uint32_t begin, uint32_t end, std::span<const Aabb> boxes);
  void visit(uint32_t node, uint32_t mask, std::span<const Vec4d> planes, std::vector<Hit>& out) const;

  std::vector<Node> mNodes;
  std::vector<uint32_t> mItems;     // leaves' items, leaf by leaf
  std::vector<Aabb> mItemBoxes;     // per item (indexed by item)
};

}  // namespace cavern
