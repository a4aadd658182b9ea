// Tests the GLFW window presenter in real windows (an X server, e.g. Xvfb, must be reachable via
// DISPLAY; without one these tests fail): for every packing the pixels read back from the window
// equal the image built independently from two distinct eye patterns.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/present/ImagePresenter.h"
#include "cavern/present/WindowPresenter.h"
#include "window/PackingReference.h"

namespace cavern {
namespace {

// Two walls, "a" 64 x 48 px and "b" 40 x 30 px, and the given outputs section.
DisplayConfig config(const std::string& outputs) {
  const std::string text = R"({"cavern_display": 1, "name": "win", "units": "m", "up": "+y",
  "walls": [
    {"name": "a", "resolution": [64, 48], "center": [0, 0, -1], "width": 1.6, "height": 1.2},
    {"name": "b", "resolution": [40, 30], "center": [0, -1, 0], "width": 2, "height": 1.5, "pitch": -90}
  ],
  "outputs": )" + outputs + "}";
  DisplayConfig c = parseDisplayConfig(text, "win.json");
  resolveOutputs(c);
  return c;
}

std::unique_ptr<WindowPresenter> open(const DisplayConfig& c) {
  const char* display = std::getenv("DISPLAY");
  EXPECT_TRUE(display && *display) << "DISPLAY is not set: the window tests need an X server (scripts/test.sh starts Xvfb)";
  WindowPresenterOptions o;
  o.captureBeforeSwap = true;
  o.log = [](const std::string&) {};
  return makeWindowPresenter(c, o);
}

// Presents `frame` and compares every window's read-back with the reference.
void expectWindowsShow(WindowPresenter& p, const Frame& frame, uint64_t frameNumber, const std::string& what) {
  p.present(frame, frameNumber);
  for (int i = 0; i < p.windowCount(); ++i) {
    const WindowOutput& out = p.output(i);
    const auto [sx, sy] = p.screenPosition(i);
    const test::RefState s{p.shownPacking(i), out.firstEye, out.swapEyes, frameNumber};
    const Rgba8Image want = test::expectedWindow(out, s, frame, sx, sy);
    const int tolerance = s.packing == StereoPacking::AnaglyphDubois ? 1 : 0;
    const test::ImageDiff d = test::compareImages(want, p.capture(i), tolerance);
    EXPECT_EQ(d.count, 0) << what << ": window " << out.name << " at " << sx << "," << sy << " "
                          << packingName(s.packing) << ": " << d.first;
  }
}

TEST(WindowPresenter, EveryPackingReadsBackAsBuiltFromTheEyePatterns) {
  // Wall-sized, full side-by-side (twice as wide) and full top-bottom (twice as high) viewports,
  // at odd and even screen positions.
  const DisplayConfig c = config(R"({"windows": [
    {"name": "one", "walls": ["a"], "position": [101, 57]},
    {"name": "sbs", "walls": ["a"], "position": [300, 40], "packing": "side_by_side"},
    {"name": "tb", "walls": ["b"], "position": [501, 300], "packing": "top_bottom", "first_eye": "right"}]})");
  auto p = open(c);
  ASSERT_EQ(p->windowCount(), 3);
  EXPECT_EQ(p->screenPosition(0), std::make_pair(101, 57));
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  for (StereoPacking packing : test::allPackings()) {
    p->setPacking(packing);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(p->shownPacking(i), packing == StereoPacking::QuadBuffer && !p->quadBuffered(i) ? p->output(i).fallback : packing);
    expectWindowsShow(*p, f, 0, "run-time switch");
    expectWindowsShow(*p, f, 1, "run-time switch, odd frame");
  }
}

TEST(WindowPresenter, InterleaveParityIsCountedOnTheScreen) {
  const DisplayConfig c = config(R"({"packing": "row_interleaved", "windows": [
    {"name": "odd", "walls": ["a"], "position": [20, 333]},
    {"name": "even", "walls": ["a"], "position": [200, 334]},
    {"name": "cols", "walls": ["b"], "position": [401, 100], "packing": "column_interleaved"},
    {"name": "turned", "walls": ["b"], "position": [600, 101], "packing": "checkerboard", "rotation": 90, "flip_x": true}]})");
  auto p = open(c);
  ASSERT_EQ(p->screenPosition(0).second % 2, 1) << "the window system moved the window off its odd row";
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  expectWindowsShow(*p, f, 0, "parity");
  // The first row of the window at odd y is an odd screen row: the right eye; at even y the left.
  EXPECT_EQ(p->capture(0).at(10, 0), test::eyePixel(0, Eye::Right, 10, 0));
  EXPECT_EQ(p->capture(0).at(10, 1), test::eyePixel(0, Eye::Left, 10, 1));
  EXPECT_EQ(p->capture(1).at(10, 0), test::eyePixel(0, Eye::Left, 10, 0));
  // Column 0 of the window at odd x is an odd screen column.
  EXPECT_EQ(p->capture(2).at(0, 5), test::eyePixel(1, Eye::Right, 0, 5));
}

TEST(WindowPresenter, FrameSequentialAlternatesEyesFrameByFrame) {
  const DisplayConfig c = config(R"({"windows": [{"name": "fs", "walls": ["a"], "position": [64, 64],
                                      "packing": "frame_sequential"}]})");
  auto p = open(c);
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  for (uint64_t n = 0; n < 6; ++n) {
    expectWindowsShow(*p, f, n, "frame " + std::to_string(n));
    const Eye shown = n % 2 == 0 ? Eye::Left : Eye::Right;
    EXPECT_EQ(p->capture(0).at(7, 9), test::eyePixel(0, shown, 7, 9)) << "frame " << n;
  }
  p->setSwapEyes(true);
  p->present(f, 0);
  EXPECT_EQ(p->capture(0).at(7, 9), test::eyePixel(0, Eye::Right, 7, 9)) << "swapped eyes";
}

TEST(WindowPresenter, QuadBufferWithoutAStereoVisualFallsBackWithAClearNote) {
  const DisplayConfig c = config(R"({"windows": [{"name": "active", "walls": ["a"], "position": [80, 90],
                                      "packing": "quad_buffer", "fallback": "checkerboard"}]})");
  auto p = open(c);
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  if (p->quadBuffered(0)) {
    // A driver with stereo visuals: each back buffer holds its eye.
    p->present(f, 0);
    EXPECT_EQ(test::compareImages(test::expectedWindow(p->output(0), {StereoPacking::LeftOnly}, f, 0, 0), p->capture(0, Eye::Left)).count, 0);
    EXPECT_EQ(test::compareImages(test::expectedWindow(p->output(0), {StereoPacking::RightOnly}, f, 0, 0), p->capture(0, Eye::Right)).count, 0);
    return;
  }
  // Xvfb offers no quad-buffered visual: the configured fallback is shown, and a note says why.
  EXPECT_EQ(p->shownPacking(0), StereoPacking::Checkerboard);
  ASSERT_FALSE(p->notes().empty());
  const std::string& note = p->notes()[0];
  EXPECT_NE(note.find("quad_buffer"), std::string::npos) << note;
  EXPECT_NE(note.find("checkerboard"), std::string::npos) << note;
  EXPECT_NE(note.find("\"active\""), std::string::npos) << note;
  EXPECT_NE(p->describe().find("fallback for quad_buffer"), std::string::npos) << p->describe();
  expectWindowsShow(*p, f, 0, "fallback");
  // Switching to quad_buffer at run time gives the fallback again, and says so.
  p->setPacking(StereoPacking::Mono);
  const std::string lines = p->setPacking(StereoPacking::QuadBuffer);
  EXPECT_NE(lines.find("fallback"), std::string::npos) << lines;
  EXPECT_EQ(p->shownPacking(0), StereoPacking::Checkerboard);
}

TEST(WindowPresenter, FullscreenOnAMonitorThatIsNotConnectedIsAnError) {
  const std::vector<std::string> monitors = monitorNames();
  ASSERT_FALSE(monitors.empty());
  const DisplayConfig c = config(R"({"windows": [{"name": "proj", "walls": ["a"], "fullscreen": true,
                                      "monitor": "DP-9-not-here"}]})");
  try {
    open(c);
    FAIL() << "no error for a missing monitor";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("win.json"), std::string::npos) << m;
    EXPECT_NE(m.find("/outputs/windows/0"), std::string::npos) << m;
    EXPECT_NE(m.find("\"DP-9-not-here\", which is not connected"), std::string::npos) << m;
    EXPECT_NE(m.find("\"" + monitors[0] + "\""), std::string::npos) << m;
  }
}

TEST(WindowPresenter, FullscreenOnANamedMonitorCoversItAtItsMode) {
  const std::vector<std::string> monitors = monitorNames();
  ASSERT_FALSE(monitors.empty());
  const DisplayConfig c = config(R"({"windows": [{"name": "proj", "walls": ["a"], "fullscreen": true,
                                      "packing": "column_interleaved", "monitor": ")" + monitors[0] + R"("}]})");
  auto p = open(c);
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  p->present(f, 0);
  const Rgba8Image& got = p->capture(0);
  ASSERT_GT(got.width, 0);
  // The monitor keeps its mode (Xvfb: 1920 x 1200); the output and its viewport are fitted to it,
  // so the columns still alternate per screen column, and a note says so.
  EXPECT_EQ(p->output(0).width, got.width);
  EXPECT_EQ(p->output(0).height, got.height);
  if (got.width != 64 || got.height != 48) {
    bool noted = false;
    for (const std::string& n : p->notes()) noted = noted || n.find("viewports are scaled") != std::string::npos;
    EXPECT_TRUE(noted);
    EXPECT_EQ(p->output(0).walls[0].width, got.width);
  }
  const auto [sx, sy] = p->screenPosition(0);
  const test::ImageDiff d =
      test::compareImages(test::expectedWindow(p->output(0), {StereoPacking::ColumnInterleaved}, f, sx, sy), got);
  EXPECT_EQ(d.count, 0) << d.first;
  EXPECT_NE(got.at(0, 0) & 0xFF0000u, got.at(1, 0) & 0xFF0000u);  // neighbouring screen columns: other eyes
}

TEST(WindowPresenter, RotatedFlippedMultiWallWindowReadsBack) {
  const DisplayConfig c = config(R"({"windows": [
    {"name": "console", "position": [33, 501], "size": [120, 70], "rotation": 270, "flip_y": true,
     "packing": "anaglyph_red_cyan",
     "walls": [{"wall": "a", "viewport": [0, 0, 64, 48]}, {"wall": "b", "viewport": [0, 50, 70, 70]}]}]})");
  auto p = open(c);
  EXPECT_EQ(p->capture(0).width, 0);  // nothing captured before the first present
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  expectWindowsShow(*p, f, 0, "console");
  EXPECT_EQ(p->capture(0).width, 120);
  EXPECT_EQ(p->capture(0).height, 70);
  p->setPacking(StereoPacking::RowInterleaved);
  expectWindowsShow(*p, f, 1, "console rows");
}

TEST(WindowPresenter, TheHeadlessPresenterShowsWhatTheWindowShows) {
  const DisplayConfig c = config(R"({"packing": "checkerboard", "windows": [
    {"name": "p", "walls": ["a", "b"], "position": [11, 21], "rotation": 90, "flip_x": true},
    {"name": "q", "walls": ["b"], "position": [300, 31], "packing": "anaglyph_dubois"}]})");
  auto window = open(c);
  ImagePresenter images(c);
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  window->present(f, 3);
  images.present(f, 3);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(window->screenPosition(i), *c.outputs.windows[i].position);
    const test::ImageDiff d = test::compareImages(images.image(i), window->capture(i));
    EXPECT_EQ(d.count, 0) << "window " << i << ": " << d.first;
  }
}

TEST(WindowPresenter, VsyncPollAndDescribe) {
  const DisplayConfig c = config(R"({"vsync": true, "windows": [{"name": "v", "walls": ["a"], "position": [0, 0]}]})");
  auto p = open(c);
  const Frame f = test::eyeFrame({{64, 48}, {40, 30}});
  const PresentTiming t = p->present(f, 0);
  EXPECT_EQ(t.vsync, p->vsyncActive(0));
  EXPECT_GE(t.presentMs, 0.0);
  const PresentInput in = p->poll();
  EXPECT_TRUE(in.pressed.empty());
  EXPECT_FALSE(in.closeRequested);
  EXPECT_NE(p->describe().find("v 64x48+0+0 mono"), std::string::npos) << p->describe();
}

TEST(WindowPresenter, WithoutADisplayTheErrorSaysSo) {
  const char* saved = std::getenv("DISPLAY");
  ASSERT_TRUE(saved && *saved) << "DISPLAY is not set: the window tests need an X server";
  const std::string keep = saved;
  unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string keepWayland = wayland ? wayland : "";
  unsetenv("WAYLAND_DISPLAY");
  std::string message;
  try {
    makeWindowPresenter(config(R"({"windows": [{"name": "x", "walls": ["a"]}]})"));
  } catch (const Error& e) {
    message = e.what();
  }
  setenv("DISPLAY", keep.c_str(), 1);
  if (!keepWayland.empty()) setenv("WAYLAND_DISPLAY", keepWayland.c_str(), 1);
  EXPECT_NE(message.find("DISPLAY is not set"), std::string::npos) << message;
  EXPECT_NE(message.find("Xvfb"), std::string::npos) << message;
}

}  // namespace
}  // namespace cavern
