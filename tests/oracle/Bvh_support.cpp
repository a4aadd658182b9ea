// Binned-SAH construction of the oracle's bounding-volume hierarchy.
#include "Bvh.h"

#include <array>

namespace cavern::oracle {

namespace {

constexpr int BINS = 16;
// Past this depth every split is a median split, which keeps the depth below Bvh::MAX_DEPTH
// for any input (2^32 items need 32 more levels).
constexpr int SAH_DEPTH_LIMIT = 60;

double halfArea(const Aabb& b) {
  if (b.empty()) return 0.0;
  const Vec3d e = b.extent();
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

}  // namespace

void Bvh::build(std::span<const Aabb> boxes) {
  mNodes.clear();
  mOrder.resize(boxes.size());
  for (uint32_t i = 0; i < mOrder.size(); ++i) mOrder[i] = i;
  if (boxes.empty()) return;
  std::vector<Vec3d> centroids(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) centroids[i] = boxes[i].centre();
  mNodes.reserve(2 * boxes.size() / MAX_LEAF + 1);
  buildRange(boxes, centroids, 0, static_cast<uint32_t>(boxes.size()), 0);
}

uint32_t Bvh::buildRange(std::span<const Aabb> boxes, const std::vector<Vec3d>& centroids, uint32_t begin, uint32_t end,
                         int depth) {
  const uint32_t self = static_cast<uint32_t>(mNodes.size());
  mNodes.emplace_back();
  Aabb bounds, centreBounds;
  for (uint32_t i = begin; i < end; ++i) {
    bounds.extend(boxes[mOrder[i]]);
    centreBounds.extend(centroids[mOrder[i]]);
  }
  mNodes[self].lower = bounds.lower;
  mNodes[self].upper = bounds.upper;
  const uint32_t count = end - begin;
  auto makeLeaf = [&] {
    mNodes[self].first = begin;
    mNodes[self].count = count;
    return self;
  };
  if (count <= MAX_LEAF) return makeLeaf();

  const Vec3d extent = centreBounds.extent();
  const int axis = extent.x >= extent.y ? (extent.x >= extent.z ? 0 : 2) : (extent.y >= extent.z ? 1 : 2);
  uint32_t mid = begin;
  if (depth < SAH_DEPTH_LIMIT && extent[axis] > 0.0) {
    const double lo = centreBounds.lower[axis];
    const double scale = BINS / extent[axis];
    auto binOf = [&](uint32_t item) {
      const int b = static_cast<int>((centroids[item][axis] - lo) * scale);
      return std::clamp(b, 0, BINS - 1);
    };
    std::array<Aabb, BINS> binBounds{};
    std::array<uint32_t, BINS> binCount{};
    for (uint32_t i = begin; i < end; ++i) {
      const int b = binOf(mOrder[i]);
      binBounds[b].extend(boxes[mOrder[i]]);
      ++binCount[b];
    }
    // Sweep: cost of splitting after bin s = area(left) * nLeft + area(right) * nRight.
    std::array<double, BINS - 1> leftCost{};
    Aabb acc;
    uint32_t n = 0;
    for (int s = 0; s < BINS - 1; ++s) {
      acc.extend(binBounds[s]);
      n += binCount[s];
      leftCost[s] = halfArea(acc) * n;
    }
    acc = Aabb{};
    n = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    int bestSplit = -1;
    for (int s = BINS - 1; s > 0; --s) {
      acc.extend(binBounds[s]);
      n += binCount[s];
      const double cost = leftCost[s - 1] + halfArea(acc) * n;
      if (n < count && n > 0 && cost < bestCost) {
        bestCost = cost;
        bestSplit = s;
      }
    }
    // Traversal costs about one triangle test per child box; small nodes stay leaves when
    // splitting does not pay.
    const double leafCost = halfArea(bounds) * count;
    const double splitCost = 2.0 * halfArea(bounds) + bestCost;
    if (bestSplit >= 0) {
      if (splitCost >= leafCost && count <= 4 * MAX_LEAF) return makeLeaf();
      const auto left = [&](uint32_t item) { return binOf(item) < bestSplit; };
      mid = static_cast<uint32_t>(std::partition(mOrder.begin() + begin, mOrder.begin() + end, left) - mOrder.begin());
    }
  }
  if (mid == begin || mid == end) {
    // Median split by centroid (identical centroids, or past the SAH depth limit).
    mid = begin + count / 2;
    std::nth_element(mOrder.begin() + begin, mOrder.begin() + mid, mOrder.begin() + end,
                     [&](uint32_t p, uint32_t q) { return centroids[p][axis] < centroids[q][axis]; });
  }
  buildRange(boxes, centroids, begin, mid, depth + 1);
  const uint32_t second = buildRange(boxes, centroids, mid, end, depth + 1);
  mNodes[self].first = second;
  mNodes[self].count = 0;
  return self;
}

}  // namespace cavern::oracle
