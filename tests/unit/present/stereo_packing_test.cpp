// Tests every stereo packing, flip and rotation of composeOutput against an independent reference
// built in screen space from two distinct eye patterns (tests/window/PackingReference.h).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include <unistd.h>

#include "cavern/display/DisplayConfig.h"
#include "cavern/present/ImagePresenter.h"
#include "cavern/present/StereoPacking.h"
#include "window/PackingReference.h"

namespace cavern {
namespace {

using test::RefState;

// One window showing wall 0 (w x h) in a viewport (vx, vy, vw, vh) of a canvas cw x ch.
WindowOutput oneWall(int cw, int ch, int vx, int vy, int vw, int vh, bool flipX = false, bool flipY = false,
                     int rotation = 0) {
  WindowOutput out;
  out.name = "test";
  OutputViewport vp;
  vp.wall = "w0";
  vp.wallIndex = 0;
  vp.x = vx;
  vp.y = vy;
  vp.width = vw;
  vp.height = vh;
  out.walls.push_back(vp);
  out.flipX = flipX;
  out.flipY = flipY;
  out.rotationDeg = rotation;
  out.width = rotation % 180 == 0 ? cw : ch;
  out.height = rotation % 180 == 0 ? ch : cw;
  return out;
}

Rgba8Image compose(const WindowOutput& out, const RefState& s, const Frame& f, int sx, int sy) {
  Rgba8Image canvas, window;
  composeOutput(out, PackingState{s.packing, s.firstEye, s.swapEyes, s.frameNumber}, f, sx, sy, canvas, window);
  return window;
}

void expectMatches(const WindowOutput& out, const RefState& s, const Frame& f, int sx, int sy, const std::string& what) {
  const Rgba8Image got = compose(out, s, f, sx, sy);
  const Rgba8Image want = test::expectedWindow(out, s, f, sx, sy);
  // Dubois rounds a linear-light sum: the reference's pow-based encoding may differ by one code
  // where the sum lies within rounding error of a half code; every other packing is exact.
  const int tolerance = s.packing == StereoPacking::AnaglyphDubois ? 1 : 0;
  const test::ImageDiff d = test::compareImages(want, got, tolerance);
  EXPECT_EQ(d.count, 0) << what << " " << packingName(s.packing) << ": " << d.first;
}

TEST(StereoPacking, EyePatternsDifferEverywhere) {
  for (int y = 0; y < 600; y += 7)
    for (int x = 0; x < 1100; x += 5) {
      EXPECT_NE(test::eyePixel(0, Eye::Left, x, y), test::eyePixel(0, Eye::Right, x, y));
      EXPECT_NE(test::eyePixel(1, Eye::Left, x, y), test::eyePixel(0, Eye::Left, x, y));
    }
}

TEST(StereoPacking, EveryPackingOneWallMatchesReference) {
  const Frame f = test::eyeFrame({{40, 24}});
  for (StereoPacking p : test::allPackings()) {
    // Full-size viewports (side by side twice as wide, top-bottom twice as high) and half ones.
    const auto [pw, ph] = packedSize(p, 40, 24);
    expectMatches(oneWall(pw, ph, 0, 0, pw, ph), RefState{p}, f, 0, 0, "full");
    expectMatches(oneWall(40, 24, 0, 0, 40, 24), RefState{p}, f, 0, 0, "wall-sized");
    // Odd screen positions and a viewport off the canvas origin in a larger canvas.
    expectMatches(oneWall(57, 41, 5, 3, 45, 31), RefState{p}, f, 3, 7, "offset, odd screen position");
  }
}

TEST(StereoPacking, KnownPixelsByHand) {
  // A few pixels written out by hand, so the reference itself is checked.
  const Frame f = test::eyeFrame({{4, 2}});
  const WindowOutput out = oneWall(4, 2, 0, 0, 4, 2);
  const auto L = [](int x, int y) { return test::eyePixel(0, Eye::Left, x, y); };
  const auto R = [](int x, int y) { return test::eyePixel(0, Eye::Right, x, y); };
  Rgba8Image sbs = compose(out, RefState{StereoPacking::SideBySideHalf}, f, 0, 0);
  EXPECT_EQ(sbs.at(0, 0), L(1, 0));  // half width: every other column, the odd ones
  EXPECT_EQ(sbs.at(1, 1), L(3, 1));
  EXPECT_EQ(sbs.at(2, 0), R(1, 0));
  EXPECT_EQ(sbs.at(3, 1), R(3, 1));
  Rgba8Image rows = compose(out, RefState{StereoPacking::RowInterleaved}, f, 10, 1);  // odd screen row
  EXPECT_EQ(rows.at(2, 0), R(2, 0));
  EXPECT_EQ(rows.at(2, 1), L(2, 1));
  Rgba8Image cols = compose(out, RefState{StereoPacking::ColumnInterleaved}, f, 1, 0);
  EXPECT_EQ(cols.at(0, 0), R(0, 0));
  EXPECT_EQ(cols.at(1, 0), L(1, 0));
  Rgba8Image check = compose(out, RefState{StereoPacking::Checkerboard}, f, 0, 0);
  EXPECT_EQ(check.at(0, 0), L(0, 0));
  EXPECT_EQ(check.at(1, 0), R(1, 0));
  EXPECT_EQ(check.at(1, 1), L(1, 1));
  Rgba8Image ana = compose(out, RefState{StereoPacking::AnaglyphRedCyan}, f, 0, 0);
  EXPECT_EQ(ana.at(3, 1), (L(3, 1) & 0xFF0000FFu) | (R(3, 1) & 0x00FFFF00u));
}

TEST(StereoPacking, FlipsAndRotationsMatchReference) {
  const Frame f = test::eyeFrame({{30, 18}});
  for (int rotation : {0, 90, 180, 270})
    for (int flips = 0; flips < 4; ++flips)
      for (StereoPacking p : {StereoPacking::LeftOnly, StereoPacking::SideBySideHalf, StereoPacking::TopBottom,
                              StereoPacking::RowInterleaved, StereoPacking::ColumnInterleaved,
                              StereoPacking::Checkerboard, StereoPacking::AnaglyphRedCyan}) {
        const auto [pw, ph] = packedSize(p, 30, 18);
        const WindowOutput out = oneWall(pw + 3, ph + 2, 2, 1, pw, ph, flips & 1, flips & 2, rotation);
        for (auto [sx, sy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{-3, 5}})
          expectMatches(out, RefState{p}, f, sx, sy,
                        "rotation " + std::to_string(rotation) + " flips " + std::to_string(flips) + " at " +
                            std::to_string(sx) + "," + std::to_string(sy));
      }
}

TEST(StereoPacking, RotationMovesTheCanvasTopToTheRight) {
  const Frame f = test::eyeFrame({{6, 4}});
  const Rgba8Image img = compose(oneWall(6, 4, 0, 0, 6, 4, false, false, 90), RefState{StereoPacking::LeftOnly}, f, 0, 0);
  ASSERT_EQ(img.width, 4);
  ASSERT_EQ(img.height, 6);
  EXPECT_EQ(img.at(3, 0), test::eyePixel(0, Eye::Left, 0, 0));  // canvas top-left -> window top-right
  EXPECT_EQ(img.at(0, 0), test::eyePixel(0, Eye::Left, 0, 3));  // canvas bottom-left -> window top-left
  const Rgba8Image mirrored = compose(oneWall(6, 4, 0, 0, 6, 4, true), RefState{StereoPacking::LeftOnly}, f, 0, 0);
  EXPECT_EQ(mirrored.at(0, 0), test::eyePixel(0, Eye::Left, 5, 0));
}

TEST(StereoPacking, FirstEyeSwapEyesAndFrameSequential) {
  const Frame f = test::eyeFrame({{20, 10}});
  const WindowOutput out = oneWall(20, 10, 0, 0, 20, 10);
  for (Eye first : {Eye::Left, Eye::Right})
    for (bool swap : {false, true})
      for (uint64_t frame : {0u, 1u, 2u, 7u})
        for (StereoPacking p : {StereoPacking::FrameSequential, StereoPacking::RowInterleaved,
                                StereoPacking::SideBySideHalf, StereoPacking::AnaglyphDubois})
          expectMatches(out, RefState{p, first, swap, frame}, f, 1, 1,
                        std::string("first ") + std::string(eyeName(first)) + (swap ? " swapped" : "") + " frame " +
                            std::to_string(frame));
  // Frame-sequential alternates: frame 0 shows the left eye, frame 1 the right.
  const Rgba8Image even = compose(out, RefState{StereoPacking::FrameSequential, Eye::Left, false, 0}, f, 0, 0);
  const Rgba8Image odd = compose(out, RefState{StereoPacking::FrameSequential, Eye::Left, false, 1}, f, 0, 0);
  EXPECT_EQ(even.at(5, 5), test::eyePixel(0, Eye::Left, 5, 5));
  EXPECT_EQ(odd.at(5, 5), test::eyePixel(0, Eye::Right, 5, 5));
}

TEST(StereoPacking, SeveralWallsMonoViewsAndMissingWalls) {
  const Frame stereo = test::eyeFrame({{16, 8}, {12, 8}});
  WindowOutput out = oneWall(40, 10, 0, 0, 16, 8);
  OutputViewport second = out.walls[0];
  second.wall = "w1";
  second.wallIndex = 1;
  second.x = 20;
  second.y = 2;
  second.width = 12;
  second.height = 8;
  out.walls.push_back(second);
  for (StereoPacking p : test::allPackings()) expectMatches(out, RefState{p}, stereo, 1, 0, "two walls");
  // A mono frame: every packing shows the mono view for both eyes.
  const Frame mono = test::eyeFrame({{16, 8}, {12, 8}}, false);
  for (StereoPacking p : test::allPackings()) expectMatches(out, RefState{p}, mono, 0, 0, "mono frame");
  const Rgba8Image m = compose(out, RefState{StereoPacking::SideBySide}, mono, 0, 0);
  EXPECT_EQ(m.at(9, 0), test::eyePixel(0, Eye::Mono, 2 * 1 + 1, 0));
  // A wall the frame lacks is black; the canvas outside viewports too.
  WindowOutput missing = out;
  missing.walls[1].wallIndex = 5;
  const Rgba8Image img = compose(missing, RefState{StereoPacking::LeftOnly}, stereo, 0, 0);
  EXPECT_EQ(img.at(25, 5), 0xFF000000u);
  EXPECT_EQ(img.at(18, 9), 0xFF000000u);
}

TEST(StereoPacking, SrgbHelpersRoundTripEveryCode) {
  for (int c = 0; c < 256; ++c) {
    EXPECT_EQ(packingEncodeSrgb8(packingDecodeSrgb8(static_cast<uint8_t>(c))), c);
    EXPECT_NEAR(packingDecodeSrgb8(static_cast<uint8_t>(c)), test::refDecode(c), 1e-15);
  }
  EXPECT_EQ(packingEncodeSrgb8(-1.0), 0);
  EXPECT_EQ(packingEncodeSrgb8(2.0), 255);
  // Codes agree with the exact curve rounded to nearest on a fine grid.
  for (int i = 0; i <= 20000; ++i) EXPECT_EQ(packingEncodeSrgb8(i / 20000.0), test::refEncode(i / 20000.0)) << i;
}

TEST(StereoPacking, DuboisMatricesAreThePublishedOnes) {
  // Rows sum as published (a grey left and black right gives the left matrix's row sums).
  EXPECT_DOUBLE_EQ(DUBOIS_RED_CYAN_LEFT[0][0], 0.437);
  EXPECT_DOUBLE_EQ(DUBOIS_RED_CYAN_LEFT[0][1], 0.449);
  EXPECT_DOUBLE_EQ(DUBOIS_RED_CYAN_RIGHT[1][1], 0.761);
  EXPECT_DOUBLE_EQ(DUBOIS_RED_CYAN_RIGHT[2][2], 1.234);
  // White left, black right: red = 0.437 + 0.449 + 0.164 = 1.05 -> clamped to 255; green, blue < 0 -> 0.
  const Rgba8View white{nullptr, 0, 0};
  std::vector<uint32_t> w(4, 0xFFFFFFFFu), k(4, 0xFF000000u);
  Rgba8Image canvas;
  canvas.resize(2, 2);
  packWall(PackingState{StereoPacking::AnaglyphDubois}, Rgba8View{w.data(), 2, 2}, Rgba8View{k.data(), 2, 2}, canvas,
           0, 0, 2, 2, ScreenParity{});
  EXPECT_EQ(canvas.at(1, 1), 0xFF0000FFu);
  (void)white;
}

// An 8-bit RGB PNG read back as opaque RGBA8.
Rgba8Image readPng(const std::filesystem::path& path) {
  Rgba8Image img;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    ADD_FAILURE() << "cannot open " << path;
    return img;
  }
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.nchannels, 3);
  std::vector<uint8_t> rgb(static_cast<std::size_t>(spec.width) * spec.height * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data());
  img.resize(spec.width, spec.height);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = 0xFF000000u | rgb[3 * i] | (uint32_t(rgb[3 * i + 1]) << 8) | (uint32_t(rgb[3 * i + 2]) << 16);
  return img;
}

DisplayConfig twoWalls(const std::string& outputs) {
  DisplayConfig c = parseDisplayConfig(R"({"cavern_display": 1, "name": "img", "units": "m", "up": "+y",
  "walls": [
    {"name": "a", "resolution": [32, 24], "center": [0, 0, -1], "width": 1.6, "height": 1.2},
    {"name": "b", "resolution": [20, 16], "center": [0, -1, 0], "width": 2, "height": 1.6, "pitch": -90}
  ])" + (outputs.empty() ? std::string() : ", \"outputs\": " + outputs) + "}", "img.json");
  return c;
}

TEST(ImagePresenter, WritesEachOutputsWindowImage) {
  const DisplayConfig c = twoWalls(R"({"windows": [
    {"name": "rows", "walls": ["a"], "position": [3, 5], "packing": "row_interleaved", "rotation": 180},
    {"name": "active", "walls": ["a", "b"], "packing": "quad_buffer"}]})");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("cavern_image_presenter_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  ImagePresenter p(c, ImagePresenterOptions{dir, std::nullopt});
  ASSERT_EQ(p.outputCount(), 2);
  const Frame f = test::eyeFrame({{32, 24}, {20, 16}});
  p.present(f, 12);
  ASSERT_EQ(p.lastFiles().size(), 3u);
  EXPECT_EQ(p.lastFiles()[0], dir / "rows_000012.png");
  EXPECT_EQ(p.lastFiles()[1], dir / "active_000012_left.png");
  EXPECT_EQ(p.lastFiles()[2], dir / "active_000012_right.png");
  // The row parity counts from the configured window position (3, 5): odd first row.
  const Rgba8Image rows = test::expectedWindow(p.output(0), {StereoPacking::RowInterleaved}, f, 3, 5);
  EXPECT_EQ(test::compareImages(rows, readPng(p.lastFiles()[0])).count, 0);
  EXPECT_EQ(test::compareImages(rows, p.image(0)).count, 0);
  const Rgba8Image left = test::expectedWindow(p.output(1), {StereoPacking::LeftOnly}, f, 0, 0);
  const Rgba8Image right = test::expectedWindow(p.output(1), {StereoPacking::RightOnly}, f, 0, 0);
  EXPECT_EQ(test::compareImages(left, readPng(p.lastFiles()[1])).count, 0);
  EXPECT_EQ(test::compareImages(right, readPng(p.lastFiles()[2])).count, 0);
  EXPECT_EQ(test::compareImages(right, p.image(1, Eye::Right)).count, 0);
  // Run-time switch and swap.
  p.setPacking(StereoPacking::SideBySideHalf, 0);
  p.setSwapEyes(true);
  p.present(f, 13);
  EXPECT_EQ(test::compareImages(test::expectedWindow(p.output(0), {StereoPacking::SideBySideHalf, Eye::Left, true, 13}, f, 3, 5),
                                p.image(0)).count, 0);
  std::filesystem::remove_all(dir);
}

TEST(ImagePresenter, WithoutOutputsOneImagePerWallInMemory) {
  ImagePresenter p(twoWalls(""), ImagePresenterOptions{});
  ASSERT_EQ(p.outputCount(), 2);
  const Frame f = test::eyeFrame({{32, 24}, {20, 16}});
  p.present(f, 0);
  EXPECT_TRUE(p.lastFiles().empty());
  EXPECT_EQ(p.image(1).width, 20);
  EXPECT_EQ(p.image(1).at(3, 4), test::eyePixel(1, Eye::Left, 3, 4));
  EXPECT_NE(p.describe().find("b 20x16 mono"), std::string::npos) << p.describe();
}

}  // namespace
}  // namespace cavern
