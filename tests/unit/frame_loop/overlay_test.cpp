// Tests the bitmap font, text and overlay drawing, the upscaler and the frame-time figure.
#include <gtest/gtest.h>

#include <string>

#include "cavern/frame/FrameTimePlot.h"
#include "cavern/frame/Overlay.h"
#include "cavern/frame/Upscale.h"

namespace cavern {
namespace {

raster::Target blank(int w, int h, uint32_t c = 0) {
  raster::Target t;
  t.width = w;
  t.height = h;
  t.colour.assign(size_t(w) * size_t(h), c);
  return t;
}

TEST(Overlay, EveryCharacterTheLoopWritesHasAGlyphAndGlyphsDiffer) {
  const std::string used = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz .,:-+=/%><()_#*!?'|";
  for (char c : used) EXPECT_TRUE(hasGlyph(c)) << c;
  EXPECT_FALSE(hasGlyph('~'));
  for (char a : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"))
    for (char b : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ")) {
      if (a >= b) continue;
      bool same = true;
      for (int r = 0; r < GLYPH_HEIGHT; ++r) same = same && glyphRow(a, r) == glyphRow(b, r);
      EXPECT_FALSE(same) << a << " and " << b;
    }
  for (int r = 0; r < GLYPH_HEIGHT; ++r) EXPECT_EQ(glyphRow('a', r), glyphRow('A', r));
}

TEST(Overlay, TextPixelsAreTheGlyphCellsScaled) {
  raster::Target t = blank(40, 30);
  const uint32_t ink = packRgba(255, 0, 0);
  drawText(t, 3, 2, "4", ink, 2);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      bool want = false;
      const int cx = (x - 3) / 2, cy = (y - 2) / 2;
      if (x >= 3 && y >= 2 && cx < GLYPH_WIDTH && cy < GLYPH_HEIGHT)
        want = glyphRow('4', cy) & (1u << (GLYPH_WIDTH - 1 - cx));
      EXPECT_EQ(t.colour[size_t(y) * 40 + size_t(x)], want ? ink : 0u) << x << "," << y;
    }
  EXPECT_EQ(textWidth("AB", 2), (2 * GLYPH_ADVANCE - 1) * 2);
  // Clipped at every edge without writing outside.
  raster::Target small = blank(4, 4);
  drawText(small, -3, -3, "W8", ink, 3);
  drawText(small, 2, 2, "W8", ink, 3);
  EXPECT_EQ(small.colour.size(), 16u);
}

TEST(Overlay, TheOverlayStaysInATopLeftBox) {
  raster::Target t = blank(300, 200, packRgba(1, 2, 3));
  drawOverlay(t, {"FRAME 10.0 MS", "MISSES 0 OF 1"});
  int changedTop = 0, changedElsewhere = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x)
      if (t.colour[size_t(y) * 300 + size_t(x)] != packRgba(1, 2, 3)) (x < 150 && y < 40 ? changedTop : changedElsewhere)++;
  EXPECT_GT(changedTop, 500);
  EXPECT_EQ(changedElsewhere, 0);
}

TEST(Upscale, NearestNeighbourRepeatsEachPixelAndSameSizeCopies) {
  raster::Target src = blank(2, 2);
  src.colour = {1, 2, 3, 4};
  raster::Target dst;
  upscaleColour(src, 4, 4, dst);
  const std::vector<uint32_t> want = {1, 1, 2, 2, 1, 1, 2, 2, 3, 3, 4, 4, 3, 3, 4, 4};
  EXPECT_EQ(dst.colour, want);
  EXPECT_TRUE(dst.depth.empty());
  upscaleColour(src, 2, 2, dst);
  EXPECT_EQ(dst.colour, src.colour);
  // 3 -> 4 columns: centres 0.375, 1.125, 1.875, 2.625 -> 0, 1, 1, 2.
  raster::Target row = blank(3, 1);
  row.colour = {7, 8, 9};
  upscaleColour(row, 4, 1, dst);
  EXPECT_EQ(dst.colour, (std::vector<uint32_t>{7, 8, 8, 9}));
}

TEST(FrameTimePlot, LateFramesAreRedAndOnTimeFramesAreNot) {
  const uint32_t red = packRgba(215, 50, 40);
  auto countRed = [&](const raster::Target& t, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < t.width; ++x) n += t.colour[size_t(y) * size_t(t.width) + size_t(x)] == red;
    return n;
  };
  std::vector<double> fine(100, 5.0), late(100, 5.0);
  late[50] = 30.0;
  const raster::Target a = plotFrameTimes(fine, 11.1, "TEST");
  const raster::Target b = plotFrameTimes(late, 11.1, "TEST");
  EXPECT_EQ(a.width, 960);
  EXPECT_EQ(a.height, 600);
  // Only late frames are red: the late bar and its histogram bin.
  EXPECT_EQ(countRed(a, 0, a.height), 0);
  EXPECT_GT(countRed(b, 0, b.height), 100);
  EXPECT_EQ(plotFrameTimes(late, 11.1, "TEST").colour, b.colour) << "deterministic";
  EXPECT_NO_THROW(plotFrameTimes({}, 11.1, "EMPTY"));
}

}  // namespace
}  // namespace cavern
