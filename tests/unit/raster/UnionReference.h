// Exact references shared by the fill-rule, MSAA and guard-band tests: coverage of a union of
// integer loops by the top-left rule, sample positions on the sub-pixel grid, and Delaunay-like
// triangulations on the integer grid.
#pragma once

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "RasterTestUtil.h"
#include "cavern/raster/SamplePattern.h"

namespace rastertest {

using Loop = std::vector<IPoint>;
__extension__ typedef __int128 Int128;

// The reference: exact integer coverage of a union of closed loops by the top-left rule.

// Whether lattice point p (sub-pixels, y down) lies in the union of `loops` (even-odd) by the
// top-left rule, tested as: p is covered iff p + (d, d^2) is inside for every small enough
// d > 0. That is the rule exactly: a centre on an edge with the interior to its right (a left
// edge) moves inside, one on a horizontal edge with the interior below (a top edge) too, right
// and bottom edges exclude; at a vertex the shift decides as the two edges meeting there do.
// Unlike polygonCovers, p may be a vertex of the loops; loops may touch at vertices. Evaluated
// a row at a time: only the edges crossing the row's line are looked at per point.
class UnionRows {
public:
  explicit UnionRows(const std::vector<Loop>& loops) : mLoops(loops) {}
  void row(int64_t y) {
    mY = y;
    mEdges.clear();
    for (const Loop& loop : mLoops)
      for (size_t i = 0, n = loop.size(); i < n; ++i) {
        const IPoint a = loop[i], b = loop[(i + 1) % n];
        // The line at y + d^2 crosses edge (a, b) iff exactly one end has its y <= y.
        if ((a.y <= y) != (b.y <= y)) mEdges.push_back({a, b});
      }
  }
  bool covers(int64_t x) const {
    bool inside = false;
    for (const auto& [a, b] : mEdges) {
      // It crosses right of the shifted point iff the edge's x at y exceeds x (an edge through
      // the point is at x + O(d^2) there: left of x + d). num = (xEdge - x) (b.y - a.y).
      const int64_t num = (a.x - x) * (b.y - a.y) + (mY - a.y) * (b.x - a.x);
      if (b.y > a.y ? num > 0 : num < 0) inside = !inside;
    }
    return inside;
  }

private:
  std::vector<Loop> mLoops;
  std::vector<std::pair<IPoint, IPoint>> mEdges;
  int64_t mY = 0;
};


// Sample positions of a pixel on the sub-pixel grid: the centre plus samplePattern's offsets
// (pixels, x right, y down like pixel coordinates; multiples of 1/16, exact on the grid).
inline std::vector<IPoint> sampleOffsets(int samples) {
  std::vector<IPoint> out;
  for (const Vec2f& o : samplePattern(samples))
    out.push_back(IPoint{int64_t(std::lround(double(o.x) * SUB)), int64_t(std::lround(double(o.y) * SUB))});
  return out;
}

// ---------------------------------------------------------------------------------------------
// Delaunay-like triangulations on the integer grid (orientation and in-circle exact).

struct Triangulation {
  std::vector<IPoint> points;
  std::vector<std::array<uint32_t, 3>> triangles;  // each with cross(a, b, c) > 0
};

// Fan from `kernel` to a loop star-shaped around it (every fan triangle strictly positive);
// false when some is not.
inline bool fanTriangulation(IPoint kernel, const Loop& loop, Triangulation& t) {
  t.points = loop;
  t.points.push_back(kernel);
  const uint32_t k = uint32_t(loop.size());
  t.triangles.clear();
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t j = (i + 1) % k;
    if (cross(kernel, loop[i], loop[j]) <= 0) return false;
    t.triangles.push_back({k, i, j});
  }
  return true;
}

// Splits the triangle strictly containing p into three; false (nothing added) when p is on an
// edge or outside every triangle.
inline bool insertPoint(Triangulation& t, IPoint p) {
  for (size_t i = 0; i < t.triangles.size(); ++i) {
    const auto [a, b, c] = t.triangles[i];
    const IPoint &A = t.points[a], &B = t.points[b], &C = t.points[c];
    if (cross(A, B, p) > 0 && cross(B, C, p) > 0 && cross(C, A, p) > 0) {
      const uint32_t k = uint32_t(t.points.size());
      t.points.push_back(p);
      t.triangles[i] = {a, b, k};
      t.triangles.push_back({b, c, k});
      t.triangles.push_back({c, a, k});
      return true;
    }
  }
  return false;
}

// > 0 when d is strictly inside the circumcircle of (a, b, c), cross(a, b, c) > 0 (Shewchuk's
// determinant, exact for coordinates below 2^30).
inline Int128 inCircle(IPoint a, IPoint b, IPoint c, IPoint d) {
  const Int128 adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x,
               cdy = c.y - d.y;
  const Int128 al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady);
}

// Lawson flips towards the Delaunay triangulation: an interior edge whose opposite vertex is
// inside the circumcircle is flipped when its quad is strictly convex. Boundary edges (one
// triangle) never change, so the union stays the input's.
inline void lawsonFlips(Triangulation& t) {
  for (int pass = 0; pass < 200; ++pass) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> owner;  // directed edge -> triangle
    for (uint32_t i = 0; i < t.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) owner[{t.triangles[i][k], t.triangles[i][(k + 1) % 3]}] = i;
    std::vector<bool> touched(t.triangles.size(), false);
    bool flipped = false;
    for (uint32_t i = 0; i < t.triangles.size(); ++i)
      for (int k = 0; k < 3 && !touched[i]; ++k) {
        const uint32_t a = t.triangles[i][k], b = t.triangles[i][(k + 1) % 3], c = t.triangles[i][(k + 2) % 3];
        const auto it = owner.find({b, a});
        if (it == owner.end() || touched[it->second]) continue;
        const uint32_t j = it->second;
        uint32_t d = 0;
        for (uint32_t v : t.triangles[j])
          if (v != a && v != b) d = v;
        const IPoint &A = t.points[a], &B = t.points[b], &C = t.points[c], &D = t.points[d];
        if (inCircle(A, B, C, D) <= 0 || cross(A, D, C) <= 0 || cross(D, B, C) <= 0) continue;
        t.triangles[i] = {a, d, c};
        t.triangles[j] = {d, b, c};
        touched[i] = touched[j] = true;
        flipped = true;
      }
    if (!flipped) return;
  }
}

}  // namespace rastertest
