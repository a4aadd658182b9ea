// Fill rule: D3D's shared-diagonal example and the top-left rule for edges through pixel centres.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

// Renders triangles given in pixel coordinates (exactly representable, w per vertex) and returns
// the covered pixels; fails on any pixel counted twice.
PixelSet coverage(const std::vector<std::array<double, 2>>& points, const std::vector<uint32_t>& indices,
                  int width = 16, int height = 16, double w = 1.0) {
  Mesh m;
  for (const auto& p : points) addPixelVertex(m, p[0], p[1], w, width, height);
  m.indices = indices;
  const View view = makeView(width, height, ShadingMode::CoverageCount, identityLikeClipFromEye(0.05f));
  const DrawItem draw = m.draw();
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&draw, 1), t);
  PixelSet s;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const uint32_t c = t.count[size_t(j) * width + i];
      EXPECT_LE(c, 1u) << i << "," << j;
      if (c) s.insert({i, j});
    }
  return s;
}

// A 5 x 5 pixel square from pixel corner (2, 3) to (7, 8), split along the diagonal from its
// top-left to its bottom-right corner, which runs through 5 pixel centres. The upper-right
// triangle has the diagonal as a left edge and takes those 5: 15 pixels; the lower-left one 10.
TEST(FillRule, D3DSharedDiagonalSquare) {
  const std::vector<std::array<double, 2>> square{{2, 3}, {7, 3}, {7, 8}, {2, 8}};
  for (double w : {1.0, 0.25, 3.5}) {
    const PixelSet upperRight = coverage(square, {0, 1, 2}, 16, 16, w);
    const PixelSet lowerLeft = coverage(square, {0, 2, 3}, 16, 16, w);
    EXPECT_EQ(upperRight.size(), 15u);
    EXPECT_EQ(lowerLeft.size(), 10u);
    for (int j = 3; j < 8; ++j)
      for (int i = 2; i < 7; ++i) {
        const bool onOrAbove = (i - 2) >= (j - 3);  // centre on or above the diagonal (y down)
        EXPECT_EQ(upperRight.count({i, j}), onOrAbove ? 1u : 0u) << i << "," << j;
        EXPECT_EQ(lowerLeft.count({i, j}), onOrAbove ? 0u : 1u) << i << "," << j;
      }
    // The other winding of either triangle covers the same pixels.
    EXPECT_EQ(coverage(square, {0, 2, 1}, 16, 16, w), upperRight);
    EXPECT_EQ(coverage(square, {0, 3, 2}, 16, 16, w), lowerLeft);
  }
}

// A rectangle whose four edges run exactly through pixel centres: the top and left rows of
// centres are in, the bottom and right ones out, so adjacent rectangles tile without overlap.
TEST(FillRule, EdgesThroughPixelCentres) {
  // Corners at centres of pixels (3, 4) and (9, 10): x in [3.5, 9.5], y in [4.5, 10.5].
  const std::vector<std::array<double, 2>> rect{{3.5, 4.5}, {9.5, 4.5}, {9.5, 10.5}, {3.5, 10.5}};
  for (const std::vector<uint32_t>& tris :
       {std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, std::vector<uint32_t>{0, 1, 3, 1, 2, 3},
        std::vector<uint32_t>{0, 2, 1, 0, 3, 2}}) {
    const PixelSet s = coverage(rect, tris);
    PixelSet expected;
    for (int j = 4; j < 10; ++j)
      for (int i = 3; i < 9; ++i) expected.insert({i, j});
    EXPECT_EQ(s, expected);
  }
}

// Single triangles: a horizontal top edge through centres is in, a horizontal bottom edge out;
// a left edge (not horizontal) through centres in, a right edge out.
TEST(FillRule, SingleTriangleEdgeCases) {
  // Top edge y = 2.5 from x = 2.5 to 10.5, apex below at (6.5, 8.5).
  PixelSet s = coverage({{2.5, 2.5}, {10.5, 2.5}, {6.5, 8.5}}, {0, 1, 2});
  for (int i = 2; i < 10; ++i) EXPECT_EQ(s.count({i, 2}), 1u) << "top edge centre " << i;
  EXPECT_EQ(s.count({10, 2}), 0u);  // the right end of the top edge touches a right edge
  // Bottom edge y = 8.5, apex above.
  s = coverage({{2.5, 8.5}, {6.5, 2.5}, {10.5, 8.5}}, {0, 1, 2});
  for (int i = 0; i < 16; ++i) EXPECT_EQ(s.count({i, 8}), 0u) << "bottom edge centre " << i;
  EXPECT_EQ(s.count({6, 7}), 1u);
  // Vertical left edge x = 3.5 from y = 1.5 to 11.5, apex to the right.
  s = coverage({{3.5, 1.5}, {3.5, 11.5}, {10.5, 6.5}}, {0, 1, 2});
  for (int j = 2; j < 11; ++j) EXPECT_EQ(s.count({3, j}), 1u) << "left edge centre " << j;
  // Vertical right edge x = 10.5, apex to the left.
  s = coverage({{10.5, 1.5}, {10.5, 11.5}, {3.5, 6.5}}, {0, 1, 2});
  for (int j = 0; j < 16; ++j) EXPECT_EQ(s.count({10, j}), 0u) << "right edge centre " << j;
  EXPECT_EQ(s.count({9, 6}), 1u);
  // A slanted left edge through centres (slope 2): (2.5, 1.5) -> (6.5, 9.5), apex to the right.
  s = coverage({{2.5, 1.5}, {6.5, 9.5}, {12.5, 1.5}}, {0, 1, 2});
  for (int j = 3; j <= 7; j += 2) EXPECT_EQ(s.count({2 + (j - 1) / 2, j}), 1u) << "slanted left " << j;
  // The same edge as a right edge (apex to the left): those centres are out.
  s = coverage({{6.5, 1.5}, {10.5, 9.5}, {1.5, 1.5}}, {0, 1, 2});
  for (int j = 3; j <= 9; j += 2) EXPECT_EQ(s.count({6 + (j - 1) / 2, j}), 0u) << "slanted right " << j;
}

// Four triangles meeting at a vertex on a pixel centre: the centre is covered exactly once.
TEST(FillRule, SharedVertexOnPixelCentre) {
  const std::vector<std::array<double, 2>> pts{{6.5, 6.5}, {2.25, 2.25}, {11.25, 2.25}, {11.25, 11.25}, {2.25, 11.25}};
  for (bool reversed : {false, true}) {
    std::vector<uint32_t> idx;
    for (uint32_t k = 0; k < 4; ++k) {
      const uint32_t a = 1 + k, b = 1 + (k + 1) % 4;
      if (reversed)
        idx.insert(idx.end(), {0, b, a});
      else
        idx.insert(idx.end(), {0, a, b});
    }
    const PixelSet s = coverage(pts, idx);
    EXPECT_EQ(s.count({6, 6}), 1u);
    EXPECT_EQ(s.size(), 81u);  // centres 2.5 .. 10.5 in both axes
  }
}

}  // namespace
}  // namespace rastertest
