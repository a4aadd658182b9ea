// Tests the display analysis (wall sizes, adjacency, interior angles, seam gaps, coplanar groups) on hand-built configs with hand-derived answers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cavern/display/DisplayAnalysis.h"
#include "unit/WallFixture.h"

namespace cavern {
namespace {

constexpr double EPS_MM = 1e-9;   // gaps, mm
constexpr double EPS_DEG = 1e-9;  // angles, degrees

WallConfig wall(const std::string& name, Vec3d ll, Vec3d lr, Vec3d ul, int px = 1024, int py = 768) {
  return fixture::wallFromCorners(name, ll, lr, ul, px, py);
}

// cave4's geometry: origin at the centre 1 m above the floor, y up; walls 3 x 2.25 m, floor 3 x 3 m.
// leftShift moves the left wall along x (negative: outwards); leftFrontExtra lengthens it past
// the front wall (towards -z).
DisplayConfig cave(double leftShift = 0.0, double leftFrontExtra = 0.0) {
  DisplayConfig c;
  c.name = "cave";
  const double lx = -1.5 + leftShift;
  c.walls.push_back(wall("front", {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5}));
  c.walls.push_back(wall("left", {lx, -1, 1.5}, {lx, -1, -1.5 - leftFrontExtra}, {lx, 1.25, 1.5}));
  c.walls.push_back(wall("right", {1.5, -1, -1.5}, {1.5, -1, 1.5}, {1.5, 1.25, -1.5}));
  c.walls.push_back(wall("floor", {-1.5, -1, 1.5}, {1.5, -1, 1.5}, {-1.5, -1, -1.5}, 1024, 1024));
  return c;
}

const WallPairReport* findPair(const DisplayAnalysis& a, size_t i, size_t j) {
  for (const WallPairReport& p : a.pairs)
    if (p.first == i && p.second == j) return &p;
  return nullptr;
}

TEST(DisplayAnalysis, WallSizeAndPitch) {
  const DisplayConfig c = cave();
  const DisplayAnalysis a = analyzeDisplay(c);
  ASSERT_EQ(a.walls.size(), 4u);
  EXPECT_NEAR(a.walls[0].widthM, 3.0, 1e-12);
  EXPECT_NEAR(a.walls[0].heightM, 2.25, 1e-12);
  EXPECT_NEAR(a.walls[0].pitchXMm, 3000.0 / 1024.0, 1e-12);  // 2.9296875 mm
  EXPECT_NEAR(a.walls[0].pitchYMm, 2250.0 / 768.0, 1e-12);
  EXPECT_NEAR(a.walls[3].pitchYMm, 3000.0 / 1024.0, 1e-12);
  EXPECT_NEAR(a.walls[0].areaM2, 6.75, 1e-12);
  EXPECT_NEAR(a.walls[0].centre.y, 0.125, 1e-12);
  EXPECT_NEAR(a.walls[1].normal.x, 1.0, 1e-12);  // the left wall faces +x, into the CAVE
  WallConfig noRes = c.walls[0];
  noRes.pixelWidth = noRes.pixelHeight = 0;
  EXPECT_EQ(analyzeWall(noRes).pitchXMm, 0.0);  // no resolution: no pitch, never Inf
}

TEST(DisplayAnalysis, CaveCornersAreNinetyDegreesWithoutGaps) {
  const DisplayAnalysis a = analyzeDisplay(cave());
  // front|left, front|right, front|floor, left|floor, right|floor; left and right are 3 m apart.
  ASSERT_EQ(a.pairs.size(), 5u);
  EXPECT_EQ(findPair(a, 1, 2), nullptr);
  struct Expect {
    size_t i, j;
    WallEdge ei, ej;
    double seam;
  };
  const Expect expected[] = {
      {0, 1, WallEdge::Left, WallEdge::Right, 2.25},  {0, 2, WallEdge::Right, WallEdge::Left, 2.25},
      {0, 3, WallEdge::Bottom, WallEdge::Top, 3.0},   {1, 3, WallEdge::Bottom, WallEdge::Left, 3.0},
      {2, 3, WallEdge::Bottom, WallEdge::Right, 3.0},
  };
  for (const Expect& e : expected) {
    const WallPairReport* p = findPair(a, e.i, e.j);
    ASSERT_NE(p, nullptr) << e.i << "," << e.j;
    EXPECT_EQ(p->kind, ContactKind::Edge);
    EXPECT_NEAR(p->interiorAngleDeg, 90.0, EPS_DEG) << e.i << "," << e.j;
    EXPECT_NEAR(p->gapMm, 0.0, EPS_MM) << e.i << "," << e.j;
    EXPECT_NEAR(p->seamLengthM, e.seam, 1e-12);
    EXPECT_EQ(p->firstEdge, e.ei) << wallEdgeName(p->firstEdge);
    EXPECT_EQ(p->secondEdge, e.ej) << wallEdgeName(p->secondEdge);
    EXPECT_TRUE(p->facingConsistent);
    EXPECT_FALSE(p->coplanar);
  }
  EXPECT_TRUE(a.coplanarGroups.empty());
}

TEST(DisplayAnalysis, LeftWallTwelveMillimetresOutwardIsATwelveMillimetreGap) {
  // The left wall at x = -1.512: its edge is 12 mm from the front wall's left edge and from the
  // floor's left edge; the ideal corners are at x = -1.512, which the front and floor stop short of.
  const DisplayAnalysis a = analyzeDisplay(cave(-0.012));
  const WallPairReport* fl = findPair(a, 0, 1);
  const WallPairReport* lf = findPair(a, 1, 3);
  ASSERT_NE(fl, nullptr);
  ASSERT_NE(lf, nullptr);
  EXPECT_NEAR(fl->gapMm, 12.0, 1e-9);
  EXPECT_NEAR(lf->gapMm, 12.0, 1e-9);
  EXPECT_NEAR(fl->interiorAngleDeg, 90.0, EPS_DEG);
  EXPECT_NEAR(findPair(a, 0, 2)->gapMm, 0.0, EPS_MM);  // the right side is untouched
}

TEST(DisplayAnalysis, LeftWallRunningFiveMillimetresPastTheFrontIsAnOverlap) {
  // The left wall reaches z = -1.505, 5 mm behind the front wall's plane: overlap of 5 mm.
  const DisplayAnalysis a = analyzeDisplay(cave(0.0, 0.005));
  const WallPairReport* fl = findPair(a, 0, 1);
  ASSERT_NE(fl, nullptr);
  EXPECT_NEAR(fl->gapMm, -5.0, 1e-9);
  EXPECT_NEAR(fl->interiorAngleDeg, 90.0, EPS_DEG);
  EXPECT_NEAR(findPair(a, 1, 3)->gapMm, 0.0, EPS_MM);  // along the floor nothing changed
}

// A 3 x 2 powerwall of 1.2 x 0.9 m tiles at z = -2 with a mullion between tiles (gap < 0: overlap).
DisplayConfig powerwall(double mullion) {
  DisplayConfig c;
  c.name = "powerwall";
  for (int r = 0; r < 2; ++r)
    for (int col = 0; col < 3; ++col) {
      const double x = col * (1.2 + mullion), y = r * (0.9 + mullion);
      c.walls.push_back(wall("r" + std::to_string(r) + "c" + std::to_string(col), {x, y, -2}, {x + 1.2, y, -2},
                             {x, y + 0.9, -2}, 1920, 1440));
    }
  return c;
}

TEST(DisplayAnalysis, PowerwallMullionsAreThreeMillimetreGapsAtOneEightyDegrees) {
  const DisplayAnalysis a = analyzeDisplay(powerwall(0.003));
  int edges = 0, corners = 0;
  for (const WallPairReport& p : a.pairs) {
    EXPECT_NEAR(p.interiorAngleDeg, 180.0, EPS_DEG);
    EXPECT_TRUE(p.coplanar);
    EXPECT_TRUE(p.facingConsistent);
    EXPECT_NEAR(p.stepMm, 0.0, 1e-9);
    if (p.kind == ContactKind::Edge) {
      ++edges;
      EXPECT_NEAR(p.gapMm, 3.0, 1e-9);
      const bool sameRow = p.first / 3 == p.second / 3;
      EXPECT_NEAR(p.seamLengthM, sameRow ? 0.9 : 1.2, 1e-9);
      EXPECT_EQ(p.firstEdge, sameRow ? WallEdge::Right : WallEdge::Top);
      EXPECT_EQ(p.secondEdge, sameRow ? WallEdge::Left : WallEdge::Bottom);
    } else {
      ++corners;
      EXPECT_NEAR(p.gapMm, std::sqrt(2.0) * 3.0, 1e-9);  // diagonal tiles: corner to corner
    }
  }
  EXPECT_EQ(edges, 7);    // 2 rows x 2 + 3 columns
  EXPECT_EQ(corners, 4);  // the diagonal neighbours
  ASSERT_EQ(a.coplanarGroups.size(), 1u);
  EXPECT_EQ(a.coplanarGroups[0].walls.size(), 6u);
  EXPECT_NEAR(a.coplanarGroups[0].planarityMm, 0.0, 1e-9);
}

TEST(DisplayAnalysis, OverlappingTilesAreNegative) {
  const DisplayAnalysis a = analyzeDisplay(powerwall(-0.005));
  int edges = 0;
  for (const WallPairReport& p : a.pairs)
    if (p.kind == ContactKind::Edge) {
      ++edges;
      EXPECT_NEAR(p.gapMm, -5.0, 1e-9);
      EXPECT_NEAR(p.interiorAngleDeg, 180.0, EPS_DEG);
    }
  EXPECT_EQ(edges, 7);
  // An overlap beyond the tolerance is still adjacent: the rectangles intersect.
  DisplayConfig c;
  c.walls.push_back(wall("a", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  c.walls.push_back(wall("b", {0.9, 0, 0}, {1.9, 0, 0}, {0.9, 1, 0}));
  const DisplayAnalysis b = analyzeDisplay(c);
  ASSERT_EQ(b.pairs.size(), 1u);
  EXPECT_NEAR(b.pairs[0].gapMm, -100.0, 1e-9);
  EXPECT_EQ(b.pairs[0].firstEdge, WallEdge::Right);
  EXPECT_EQ(b.pairs[0].secondEdge, WallEdge::Left);
}

TEST(DisplayAnalysis, CurvedWallOfTwentyDegreeSegmentsIsOneSixtyDegrees) {
  // Seven chords of a circle of radius 3 m about the room's vertical axis, vertices at -70 + 20 k
  // degrees, facing the centre: each joint of an inscribed 18-gon has an interior angle of
  // 180 - 360/18 = 160 degrees.
  constexpr double PI = 3.14159265358979323846;
  const double r = 3.0;
  auto at = [&](int k, double y) {
    const double phi = (-70.0 + 20.0 * k) * PI / 180.0;
    return Vec3d(r * std::sin(phi), y, -r * std::cos(phi));
  };
  DisplayConfig c;
  for (int k = 0; k < 7; ++k) c.walls.push_back(wall("seg" + std::to_string(k), at(k, -1), at(k + 1, -1), at(k, 1)));
  const DisplayAnalysis a = analyzeDisplay(c);
  ASSERT_EQ(a.pairs.size(), 6u);
  for (const WallPairReport& p : a.pairs) {
    EXPECT_EQ(p.second, p.first + 1);
    EXPECT_EQ(p.kind, ContactKind::Edge);
    EXPECT_NEAR(p.interiorAngleDeg, 160.0, 1e-9);
    EXPECT_NEAR(p.gapMm, 0.0, 1e-9);
    EXPECT_NEAR(p.seamLengthM, 2.0, 1e-9);
    EXPECT_EQ(p.firstEdge, WallEdge::Right);
    EXPECT_EQ(p.secondEdge, WallEdge::Left);
    EXPECT_FALSE(p.coplanar);
  }
  EXPECT_TRUE(a.coplanarGroups.empty());
}

TEST(DisplayAnalysis, ConvexCornerIsTwoSeventyDegrees) {
  // Two faces of a box seen from outside: the front face (normal +z) and the right face (normal +x).
  const WallConfig front = wall("front", {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const WallConfig side = wall("side", {1, 0, 0}, {1, 0, -1}, {1, 1, 0});
  auto p = analyzeWallPair(front.screen, side.screen);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->interiorAngleDeg, 270.0, EPS_DEG);
  EXPECT_NEAR(p->gapMm, 0.0, EPS_MM);
  EXPECT_TRUE(p->facingConsistent);
}

TEST(DisplayAnalysis, WallFacingAwayIsFlagged) {
  // cave4's left wall with lower-left and lower-right swapped (and the upper-left moved with it):
  // its normal points out of the CAVE (-x) while the front wall's points in.
  const WallConfig front = wall("front", {-1.5, -1, -1.5}, {1.5, -1, -1.5}, {-1.5, 1.25, -1.5});
  const WallConfig flipped = wall("left", {-1.5, -1, -1.5}, {-1.5, -1, 1.5}, {-1.5, 1.25, -1.5});
  ASSERT_LT(flipped.screen.normal.x, 0.0);
  auto p = analyzeWallPair(front.screen, flipped.screen);
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(p->facingConsistent);
  EXPECT_NEAR(p->gapMm, 0.0, EPS_MM);
}

TEST(DisplayAnalysis, SteppedTilesReportStepAndPlanarity) {
  // Two side-by-side tiles, the second 2 mm behind the first: step -2 mm along the first's normal
  // (+z); the group's plane passes through z = -1 mm, so the corners are 1 mm off it.
  DisplayConfig c;
  c.walls.push_back(wall("a", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  c.walls.push_back(wall("b", {1, 0, -0.002}, {2, 0, -0.002}, {1, 1, -0.002}));
  const DisplayAnalysis a = analyzeDisplay(c);
  ASSERT_EQ(a.pairs.size(), 1u);
  EXPECT_NEAR(a.pairs[0].stepMm, -2.0, 1e-9);
  EXPECT_NEAR(a.pairs[0].gapMm, 0.0, 1e-9);
  ASSERT_EQ(a.coplanarGroups.size(), 1u);
  EXPECT_NEAR(a.coplanarGroups[0].planarityMm, 1.0, 1e-9);
  EXPECT_NEAR(a.coplanarGroups[0].normalSpreadDeg, 0.0, 1e-9);
}

TEST(DisplayAnalysis, FarApartWallsAndDifferentFramesAreNotAdjacent) {
  DisplayConfig c;
  c.walls.push_back(wall("a", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  c.walls.push_back(wall("b", {1.06, 0, 0}, {2.06, 0, 0}, {1.06, 1, 0}));  // 60 mm > 50 mm
  EXPECT_TRUE(analyzeDisplay(c).pairs.empty());
  AnalysisOptions wide;
  wide.adjacencyToleranceM = 0.1;
  const DisplayAnalysis w = analyzeDisplay(c, wide);
  ASSERT_EQ(w.pairs.size(), 1u);
  EXPECT_NEAR(w.pairs[0].gapMm, 60.0, 1e-9);
  // The same rectangle fixed to the head and to the room is never one seam.
  DisplayConfig h;
  h.walls.push_back(wall("room", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  h.walls.push_back(wall("head", {1, 0, 0}, {2, 0, 0}, {1, 1, 0}));
  h.walls[1].headAttached = true;
  EXPECT_TRUE(analyzeDisplay(h).pairs.empty());
  h.walls[0].headAttached = true;
  EXPECT_EQ(analyzeDisplay(h).pairs.size(), 1u);
}

TEST(DisplayAnalysis, DegenerateWallsGiveNothingAndNoNaN) {
  DisplayConfig c;
  c.walls.push_back(wall("a", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  WallConfig bad;
  bad.name = "bad";
  bad.screen.lowerLeft = Vec3d(std::nan(""), 0, 0);
  bad.screen.width = bad.screen.height = 1;
  c.walls.push_back(bad);
  const DisplayAnalysis a = analyzeDisplay(c);
  EXPECT_TRUE(a.pairs.empty());
  EXPECT_EQ(a.walls[1].pitchXMm, 0.0);
}

}  // namespace
}  // namespace cavern
