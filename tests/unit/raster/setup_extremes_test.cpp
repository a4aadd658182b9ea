// White-box test of triangle set-up at the limits its vector lanes rely on: snapped coordinates
// anywhere within SNAP_LIMIT_PX (set-up computes edge differences and offsets from the origin in
// 32-bit lanes, their products in 64 bits), the largest viewport, and sample offsets (a nonzero
// sampleReach widens the bounding box). Every field is compared with the spec's formulas in
// int64 and double, evaluated one scalar at a time, for both entry points; and tiny triangles
// are dropped exactly when they cover no pixel centre of their (at most 2 x 2) box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../../../engine/raster/Setup.h"
#include "SetupReference.h"
#include "StageTestUtil.h"

namespace rastertest {
namespace {

constexpr int64_t ONE = SUBPIXEL_ONE;

// Whether the pixel centre (x, y) is inside (a, b, c) (positive snapped area), top-left rule.
bool coversCentre(const TransformedVertex* v[3], int x, int y) {
  const int64_t px = ONE * x + ONE / 2, py = ONE * y + ONE / 2;
  for (int k = 0; k < 3; ++k) {
    const TransformedVertex& p = *v[k];
    const TransformedVertex& q = *v[(k + 1) % 3];
    const int64_t dx = int64_t(q.sx) - p.sx, dy = int64_t(q.sy) - p.sy;
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    const int64_t e = dx * (py - p.sy) - dy * (px - p.sx);
    if (topLeft ? e < 0 : e <= 0) return false;
  }
  return true;
}

// The record set-up must produce for (a, b, c), ordered to a positive snapped area; false when
// it has no record: no pixel's samples can be in the bounding box, or the box has at most 2 x 2
// pixels, the samples are at their centres (sampleReach 0) and the triangle covers none.
bool expectRecord(const TransformedVertex* v[3], const ViewConstants& view, const TriangleRecord& t) {
  const SnappedBox box = snappedBox(v);
  const int64_t minX = box.minX, maxX = box.maxX, minY = box.minY, maxY = box.maxY;
  const int64_t half = ONE / 2, reach = view.sampleReach;
  auto clampTo = [](int64_t x, int hi) { return int(std::clamp<int64_t>(x, 0, hi)); };
  const PixelRect bounds{clampTo(-floorDiv(-(minX - half - reach), ONE), view.width),
                         clampTo(-floorDiv(-(minY - half - reach), ONE), view.height),
                         clampTo(floorDiv(maxX - half + reach, ONE) + 1, view.width),
                         clampTo(floorDiv(maxY - half + reach, ONE) + 1, view.height)};
  if (bounds.empty()) return false;
  if (view.sampleReach == 0 && bounds.x1 - bounds.x0 <= 2 && bounds.y1 - bounds.y0 <= 2) {
    bool any = false;
    for (int y = bounds.y0; y < bounds.y1; ++y)
      for (int x = bounds.x0; x < bounds.x1; ++x) any |= coversCentre(v, x, y);
    if (!any) return false;
  }
  EXPECT_EQ(t.bounds.x0, bounds.x0);
  EXPECT_EQ(t.bounds.y0, bounds.y0);
  EXPECT_EQ(t.bounds.x1, bounds.x1);
  EXPECT_EQ(t.bounds.y1, bounds.y1);
  EXPECT_EQ(t.originX, bounds.x0);
  EXPECT_EQ(t.originY, bounds.y0);
  EXPECT_EQ(t.small, maxX - minX <= SMALL_TRIANGLE_PX * ONE && maxY - minY <= SMALL_TRIANGLE_PX * ONE);
  expectEdgesAndPlanes(v, t);
  return true;
}

// Sets up tv both ways and checks the result against the formulas: Ok (the record checked),
// NoSamples (no record expected) or Degenerate (zero snapped area, not set up).
SetupResult checkTriangle(const TransformedVertex (&tv)[3], const ViewConstants& view) {
  const int64_t area = snappedArea(tv);
  if (area == 0) return SetupResult::Degenerate;
  SetUpBothWays s;
  setUpBothWays(tv, area, view, s);
  const SetupResult r1 = s.fromTransformed;
  EXPECT_EQ(r1, s.fromClipped);
  if (r1 == SetupResult::NoSamples) {
    TriangleRecord unused;
    EXPECT_FALSE(expectRecord(s.ordered, view, unused));
    return r1;
  }
  EXPECT_EQ(r1, SetupResult::Ok);
  EXPECT_TRUE(expectRecord(s.ordered, view, s.transformed));
  EXPECT_TRUE(expectRecord(s.ordered, view, s.clipped));
  return r1;
}

void randomVaryings(std::mt19937& rng, TransformedVertex& v) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double w = 0.1 + 4.0 * std::fabs(unit(rng));
  v.invW = 1.0 / w;
  v.depth = 0.1 / w;
  for (int m = 0; m < VARYING_COUNT; ++m) v.varyings[m] = float(unit(rng));
}

TEST(SetupExtremes, RecordsMatchTheScalarFormulasUpToTheSnapLimit) {
  std::mt19937 rng(5);
  const double limit = SNAP_LIMIT_PX;
  std::uniform_real_distribution<double> anywhere(-limit, limit), unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  const int32_t reaches[] = {0, 1, 96, 127};
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ViewConstants view = viewConstants(trial % 2 ? MAX_VIEWPORT_PX : 1280, trial % 2 ? MAX_VIEWPORT_PX : 1024);
    view.sampleReach = reaches[trial % 4];
    TransformedVertex tv[3];
    // Vertices anywhere within the snap limit, at its corners, or near the viewport (so that many
    // triangles keep samples and their edge functions are large at the origin pixel).
    for (int i = 0; i < 3; ++i) {
      TransformedVertex& v = tv[i];
      switch (pick(rng)) {
        case 0:
          v.px = anywhere(rng), v.py = anywhere(rng);
          break;
        case 1:
          v.px = unit(rng) > 0 ? limit : -limit, v.py = unit(rng) > 0 ? limit : -limit;
          break;
        default:
          v.px = view.width * (0.5 + 0.7 * unit(rng)), v.py = view.height * (0.5 + 0.7 * unit(rng));
      }
      v.sx = int32_t(std::nearbyint(v.px * ONE));
      v.sy = int32_t(std::nearbyint(v.py * ONE));
      randomVaryings(rng, v);
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    checked += checkTriangle(tv, view) == SetupResult::Ok;
  }
  EXPECT_GT(checked, 5000);
}

// Triangles of a pixel or two, with one sample per pixel (the tiny-box coverage test) and with
// sample offsets (no such test: kept when their box has a pixel), near the viewport's edges too.
TEST(SetupExtremes, TinyTrianglesAreDroppedExactlyWhenTheyCoverNoCentre) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.05, 2.5);
  int kept = 0, dropped = 0, keptWithOffsets = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    ViewConstants view = viewConstants(64, 48);
    view.sampleReach = trial % 3 == 2 ? 96 : 0;
    const double cx = 32.0 + 34.0 * unit(rng), cy = 24.0 + 26.0 * unit(rng), s = size(rng);
    TransformedVertex tv[3];
    for (int i = 0; i < 3; ++i) {
      TransformedVertex& v = tv[i];
      v.px = cx + s * unit(rng);
      v.py = cy + s * unit(rng);
      // Now and then on the sub-pixel grid at a pixel centre or edge (exact ties of the rule).
      if (trial % 5 == 0) v.px = std::round(v.px * 2.0) / 2.0, v.py = std::round(v.py * 2.0) / 2.0;
      v.sx = int32_t(std::nearbyint(v.px * ONE));
      v.sy = int32_t(std::nearbyint(v.py * ONE));
      randomVaryings(rng, v);
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    const SetupResult r = checkTriangle(tv, view);
    if (view.sampleReach == 0) {
      kept += r == SetupResult::Ok;
      dropped += r == SetupResult::NoSamples;
    } else {
      keptWithOffsets += r == SetupResult::Ok;
    }
  }
  EXPECT_GT(kept, 5000);
  EXPECT_GT(dropped, 5000);
  EXPECT_GT(keptWithOffsets, 5000);
}

}  // namespace
}  // namespace rastertest
