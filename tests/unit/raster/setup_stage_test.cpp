// White-box test of triangle set-up (engine/raster/Setup.cpp): the record's bounds, exact edge
// functions (top-left rule folded in) and double interpolation planes equal, bit for bit, the
// formulas of the spec evaluated here one scalar at a time, for both entry points (clipped
// vertices and transformed vertices), both windings and random sub-pixel positions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "../../../engine/raster/Setup.h"
#include "SetupReference.h"
#include "StageTestUtil.h"

namespace rastertest {
namespace {

// The record fields set-up must produce for (a, b, c) with positive snapped area (already
// ordered), evaluated term by term as the spec writes them.
void expectRecord(const TransformedVertex* v[3], const ViewConstants& view, const TriangleRecord& t) {
  const SnappedBox box = snappedBox(v);
  const int64_t minX = box.minX, maxX = box.maxX, minY = box.minY, maxY = box.maxY;
  const int64_t half = SUB / 2;
  auto clampTo = [](int64_t x, int hi) { return int(std::clamp<int64_t>(x, 0, hi)); };
  EXPECT_EQ(t.bounds.x0, clampTo(-floorDiv(-(minX - half), SUB), view.width));
  EXPECT_EQ(t.bounds.x1, clampTo(floorDiv(maxX - half, SUB) + 1, view.width));
  EXPECT_EQ(t.bounds.y0, clampTo(-floorDiv(-(minY - half), SUB), view.height));
  EXPECT_EQ(t.bounds.y1, clampTo(floorDiv(maxY - half, SUB) + 1, view.height));
  EXPECT_EQ(t.originX, t.bounds.x0);
  EXPECT_EQ(t.originY, t.bounds.y0);
  expectEdgesAndPlanes(v, t);
}

TEST(SetupStage, RecordsMatchTheScalarFormulasForBothEntryPoints) {
  std::mt19937 rng(11);
  const ViewConstants view = viewConstants(640, 480);
  std::uniform_real_distribution<double> pos(-40.0, 680.0), size(0.2, 90.0), unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    TransformedVertex tv[3];
    const double cx = pos(rng), cy = pos(rng), s = trial % 10 == 0 ? 2000.0 : size(rng);
    for (int i = 0; i < 3; ++i) {
      TransformedVertex& v = tv[i];
      v.px = cx + s * unit(rng);
      v.py = cy + s * unit(rng);
      // Snapped slightly apart from the unsnapped position now and then (slivers whose snapped
      // and unsnapped areas disagree take the snapped planes).
      v.sx = int32_t(std::nearbyint(v.px * SUB)) + (trial % 7 == 0 ? int32_t(i) - 1 : 0);
      v.sy = int32_t(std::nearbyint(v.py * SUB));
      const double w = 0.5 + 3.0 * std::fabs(unit(rng));
      v.invW = 1.0 / w;
      v.depth = 0.1 / w;
      for (int m = 0; m < VARYING_COUNT; ++m) v.varyings[m] = float(unit(rng));
    }
    const int64_t area = snappedArea(tv);
    if (area == 0) continue;
    SetUpBothWays both;
    setUpBothWays(tv, area, view, both);
    ASSERT_EQ(both.fromTransformed, both.fromClipped);
    EXPECT_EQ(both.sign, area > 0 ? 1 : -1);
    if (both.fromTransformed != SetupResult::Ok) {
      EXPECT_EQ(both.fromTransformed, SetupResult::NoSamples);
      continue;
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    expectRecord(both.ordered, view, both.transformed);
    expectRecord(both.ordered, view, both.clipped);
    EXPECT_EQ(both.transformed.small, both.clipped.small);
    ++checked;
  }
  EXPECT_GT(checked, 2000);
}

}  // namespace
}  // namespace rastertest
