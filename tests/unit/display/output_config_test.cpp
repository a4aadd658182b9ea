// Tests the display config's "outputs" section: fields, defaults, resolution against the walls,
// and every error naming file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {
namespace {

const std::string SHIPPED = std::string(CAVERN_SOURCE_DIR) + "/display_configs/";

// Two walls: "front" 200 x 100 px and "floor" 100 x 100 px, then `outputs` (its text starts on line 7).
std::string withOutputs(const std::string& outputs) {
  return R"({"cavern_display": 1, "name": "t", "units": "m", "up": "+y",
  "walls": [
    {"name": "front", "resolution": [200, 100], "center": [0, 0, -1], "width": 2, "height": 1},
    {"name": "floor", "resolution": [100, 100], "center": [0, -1, 0], "width": 2, "height": 2, "pitch": -90}
  ],
  "outputs":
)" + outputs + "}";
}

// 1-based line of the first `needle` inside the outputs section (counted here, not by the reader).
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle, text.find("\"outputs\":"));
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// Parses and resolves (resolveOutputs is idempotent: it also runs where the loader calls it).
DisplayConfig load(const std::string& text, const std::string& file = "site/out.json") {
  DisplayConfig c = parseDisplayConfig(text, file);
  resolveOutputs(c);
  return c;
}

InputError loadError(const std::string& text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, "", "");
}

// The error names the file, the line of `needle` in `text`, the JSON path and every word.
void expectError(const std::string& outputs, const std::string& needle, const std::string& path,
                 std::initializer_list<std::string> words) {
  const std::string text = withOutputs(outputs);
  const InputError e = loadError(text);
  EXPECT_EQ(e.file(), "site/out.json");
  EXPECT_EQ(e.line(), lineOf(text, needle)) << e.what();
  EXPECT_EQ(e.path(), path) << e.what();
  const std::string prefix = "site/out.json:" + std::to_string(lineOf(text, needle)) + ": " + path + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  for (const std::string& w : words) EXPECT_NE(e.problem().find(w), std::string::npos) << "'" << w << "' not in: " << e.what();
}

TEST(OutputConfig, PackingNamesRoundTrip) {
  ASSERT_EQ(packingNames().size(), static_cast<std::size_t>(StereoPacking::Count));
  for (int p = 0; p < static_cast<int>(StereoPacking::Count); ++p) {
    const auto packing = static_cast<StereoPacking>(p);
    EXPECT_EQ(findPacking(packingName(packing)), packing);
  }
  EXPECT_EQ(findPacking("side_by_side_half"), StereoPacking::SideBySideHalf);
  EXPECT_EQ(findPacking("anaglyph_dubois"), StereoPacking::AnaglyphDubois);
  EXPECT_FALSE(findPacking("sbs").has_value());
  EXPECT_EQ(packedSize(StereoPacking::SideBySide, 10, 20), std::make_pair(20, 20));
  EXPECT_EQ(packedSize(StereoPacking::TopBottom, 10, 20), std::make_pair(10, 40));
  EXPECT_EQ(packedSize(StereoPacking::TopBottomHalf, 10, 20), std::make_pair(10, 20));
}

TEST(OutputConfig, EveryFieldIsReadAndDefaultsAreInherited) {
  const DisplayConfig c = load(withOutputs(R"({
    "packing": "row_interleaved", "fallback": "top_bottom_half", "vsync": false, "first_eye": "right",
    "windows": [
      {"name": "proj-1", "walls": ["front"], "position": [-5, 7], "flip_x": true, "rotation": 90},
      {"name": "console", "walls": [{"wall": "front", "viewport": [0, 0, 100, 50]},
                                    {"wall": "floor", "viewport": [100, 0, 50, 50]}],
       "size": [150, 60], "flip_y": true, "packing": "quad_buffer", "fallback": "checkerboard",
       "first_eye": "left", "swap_eyes": true, "vsync": true},
      {"name": "sbs", "walls": ["front", "floor"], "packing": "side_by_side"},
      {"name": "tv", "walls": ["floor"], "fullscreen": true, "monitor": "HDMI-1", "rotation": 270}
    ]})"));
  ASSERT_TRUE(c.outputs.given);
  ASSERT_TRUE(c.outputs.resolved);
  ASSERT_EQ(c.outputs.windows.size(), 4u);
  const WindowOutput& a = c.outputs.windows[0];
  EXPECT_EQ(a.name, "proj-1");
  EXPECT_EQ(a.path, "/outputs/windows/0");
  EXPECT_EQ(a.line, 10);
  EXPECT_EQ(a.packing, StereoPacking::RowInterleaved);
  EXPECT_EQ(a.fallback, StereoPacking::TopBottomHalf);
  EXPECT_FALSE(a.vsync);
  EXPECT_EQ(a.firstEye, Eye::Right);
  EXPECT_FALSE(a.swapEyes);
  ASSERT_TRUE(a.position.has_value());
  EXPECT_EQ(*a.position, std::make_pair(-5, 7));
  EXPECT_TRUE(a.flipX);
  EXPECT_FALSE(a.flipY);
  EXPECT_EQ(a.rotationDeg, 90);
  // The wall's 200 x 100 viewport, the window turned to 100 x 200.
  ASSERT_EQ(a.walls.size(), 1u);
  EXPECT_EQ(a.walls[0].wallIndex, 0);
  EXPECT_EQ(a.walls[0].width, 200);
  EXPECT_EQ(a.walls[0].height, 100);
  EXPECT_EQ(a.width, 100);
  EXPECT_EQ(a.height, 200);
  EXPECT_EQ(a.canvasWidth(), 200);
  EXPECT_EQ(a.canvasHeight(), 100);

  const WindowOutput& b = c.outputs.windows[1];
  EXPECT_EQ(b.packing, StereoPacking::QuadBuffer);
  EXPECT_EQ(b.fallback, StereoPacking::Checkerboard);
  EXPECT_EQ(b.firstEye, Eye::Left);
  EXPECT_TRUE(b.swapEyes);
  EXPECT_TRUE(b.vsync);
  EXPECT_TRUE(b.flipY);
  EXPECT_EQ(b.width, 150);
  EXPECT_EQ(b.height, 60);
  ASSERT_EQ(b.walls.size(), 2u);
  EXPECT_EQ(b.walls[1].wall, "floor");
  EXPECT_EQ(b.walls[1].wallIndex, 1);
  EXPECT_EQ(b.walls[1].x, 100);
  EXPECT_EQ(b.walls[1].width, 50);
  EXPECT_TRUE(b.walls[1].viewportGiven);

  // Side by side: each wall twice as wide, laid out left to right.
  const WindowOutput& s = c.outputs.windows[2];
  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].x, 0);
  EXPECT_EQ(s.walls[0].width, 400);
  EXPECT_EQ(s.walls[1].x, 400);
  EXPECT_EQ(s.walls[1].width, 200);
  EXPECT_EQ(s.width, 600);
  EXPECT_EQ(s.height, 100);

  const WindowOutput& t = c.outputs.windows[3];
  EXPECT_TRUE(t.fullscreen);
  EXPECT_EQ(t.monitor, "HDMI-1");
  EXPECT_FALSE(t.position.has_value());
}

TEST(OutputConfig, AbsentSectionGivesOneWindowPerWall) {
  const DisplayConfig c = load(R"({"cavern_display": 1, "name": "t", "units": "m", "up": "+y",
  "walls": [
    {"name": "front", "output": "proj-a", "resolution": [200, 100], "center": [0, 0, -1], "width": 2, "height": 1},
    {"name": "floor", "resolution": [100, 100], "center": [0, -1, 0], "width": 2, "height": 2, "pitch": -90}
  ]})");
  EXPECT_FALSE(c.outputs.given);
  ASSERT_EQ(c.outputs.windows.size(), 2u);
  EXPECT_EQ(c.outputs.windows[0].name, "proj-a");
  EXPECT_EQ(c.outputs.windows[1].name, "floor");
  EXPECT_EQ(c.outputs.windows[1].walls[0].wallIndex, 1);
  EXPECT_EQ(c.outputs.windows[1].width, 100);
  EXPECT_EQ(*c.outputs.windows[1].position, std::make_pair(200, 0));
  EXPECT_EQ(c.outputs.windows[0].packing, StereoPacking::Mono);
  // Resolving twice changes nothing.
  DisplayConfig again = c;
  resolveOutputs(again);
  EXPECT_EQ(again.outputs.windows.size(), 2u);
}

TEST(OutputConfig, ShippedExamplesLoadAndResolve) {
  const DisplayConfig cave = loadDisplayConfig(SHIPPED + "cave4_windows.json");
  const OutputsConfig o = resolvedOutputs(cave);
  ASSERT_TRUE(o.given);
  ASSERT_GE(o.windows.size(), 5u);
  EXPECT_EQ(o.windows[0].packing, StereoPacking::QuadBuffer);
  EXPECT_TRUE(o.windows[0].flipX);  // rear projection
  const DisplayConfig panel = loadDisplayConfig(SHIPPED + "polarized_panel.json");
  const OutputsConfig p = resolvedOutputs(panel);
  ASSERT_EQ(p.windows.size(), 1u);
  EXPECT_EQ(p.windows[0].packing, StereoPacking::RowInterleaved);
  EXPECT_EQ(p.windows[0].width, 1920);
  EXPECT_EQ(p.windows[0].height, 1080);
}

TEST(OutputConfig, SectionErrors) {
  expectError("[]", "[]", "/outputs", {"expected an object"});
  expectError(R"({"window": []})", "\"window\"", "/outputs/window", {"unknown field \"window\"", "did you mean \"windows\"?"});
  expectError(R"({"packing": "mono"})", "{\"packing\"", "/outputs/windows", {"missing required field \"windows\""});
  expectError(R"({"windows": {}})", "{\"windows\"", "/outputs/windows", {"expected an array"});
  expectError(R"({"windows": []})", "{\"windows\"", "/outputs/windows", {"is empty"});
  expectError(R"({"packing": "side_by_sid", "windows": [{"name": "a", "walls": ["front"]}]})", "{\"packing\"",
              "/outputs/packing", {"unknown stereo packing \"side_by_sid\"", "did you mean \"side_by_side\"?", "\"checkerboard\""});
  expectError(R"({"fallback": "quad_buffer", "windows": [{"name": "a", "walls": ["front"]}]})", "{\"fallback\"",
              "/outputs/fallback", {"cannot be a fallback"});
  expectError(R"({"vsync": 1, "windows": [{"name": "a", "walls": ["front"]}]})", "{\"vsync\"", "/outputs/vsync",
              {"expected true or false"});
  expectError(R"({"first_eye": "lefty", "windows": [{"name": "a", "walls": ["front"]}]})", "{\"first_eye\"",
              "/outputs/first_eye", {"unknown eye \"lefty\"", "did you mean \"left\"?"});
}

TEST(OutputConfig, WindowErrors) {
  expectError("{\"windows\": [\n 3]}", " 3]", "/outputs/windows/0", {"expected an object"});
  expectError("{\"windows\": [\n {\"walls\": [\"front\"]}]}", "{\"walls\"", "/outputs/windows/0/name",
              {"missing required field \"name\""});
  expectError("{\"windows\": [\n {\"name\": \"a b\", \"walls\": [\"front\"]}]}", "{\"name\"", "/outputs/windows/0/name",
              {"letters, digits"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"]},\n {\"name\": \"a\", \"walls\": [\"floor\"]}]}",
              " {\"name\": \"a\", \"walls\": [\"floor\"]", "/outputs/windows/1/name", {"a second window named \"a\"", "line 7"});
  expectError("{\"windows\": [{\"name\": \"a\",\n \"walls\": [\"front\"], \"fliph_x\": true}]}", "\"fliph_x\"",
              "/outputs/windows/0/fliph_x", {"unknown field \"fliph_x\"", "did you mean \"flip_x\"?", "\"rotation\""});
  expectError("{\"windows\": [{\"name\": \"a\"}]}", "{\"name\"", "/outputs/windows/0/walls", {"missing required field \"walls\""});
  expectError("{\"windows\": [{\"name\": \"a\",\n \"walls\": []}]}", "[]}", "/outputs/windows/0/walls", {"is empty"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\n 7]}]}", " 7]", "/outputs/windows/0/walls/0",
              {"expected a wall name or"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\n {\"viewport\": [0, 0, 1, 1]}]}]}", "{\"viewport\"",
              "/outputs/windows/0/walls/0/wall", {"missing required field \"wall\""});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\",\n \"viewprt\": [0, 0, 1, 1]}]}]}",
              "\"viewprt\"", "/outputs/windows/0/walls/0/viewprt", {"did you mean \"viewport\"?"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\", \"viewport\":\n [0, 0, 1]}]}]}",
              " [0, 0, 1]", "/outputs/windows/0/walls/0/viewport", {"expected an array of 4 whole numbers", "an array of 3"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\", \"viewport\": [0, 0,\n 1.5, 1]}]}]}",
              " 1.5, 1]", "/outputs/windows/0/walls/0/viewport/2", {"whole number", "1.5"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\", \"viewport\":\n [0, 0, 0, 1]}]}]}",
              " [0, 0, 0, 1]", "/outputs/windows/0/walls/0/viewport", {"at least 1 pixel"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\", \"viewport\": [0, 0, 1, 1]},\n \"floor\"]}]}",
              " \"floor\"]", "/outputs/windows/0/walls/1", {"no viewport while others"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"monitor\": \"DP-1\"}]}", "\"monitor\"",
              "/outputs/windows/0/monitor", {"\"fullscreen\": true"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"], \"fullscreen\": true,\n \"monitor\": \"\"}]}",
              "\"monitor\"", "/outputs/windows/0/monitor", {"empty"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"], \"fullscreen\": true,\n \"position\": [0, 0]}]}",
              "\"position\"", "/outputs/windows/0/position", {"fullscreen window covers its monitor"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"position\": [0]}]}", "[0]}",
              "/outputs/windows/0/position", {"expected an array of 2 whole numbers"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"], \"size\": [\n 0, 10]}]}", " 0, 10]",
              "/outputs/windows/0/size/0", {"whole number 1..16384", "found 0"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"rotation\": 45}]}", "\"rotation\"",
              "/outputs/windows/0/rotation", {"0, 90, 180 or 270", "found 45"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"flip_y\": \"yes\"}]}", "\"flip_y\"",
              "/outputs/windows/0/flip_y", {"expected true or false"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"packing\": \"checkerbord\"}]}", "\"packing\"",
              "/outputs/windows/0/packing", {"did you mean \"checkerboard\"?"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"fallback\": \"quad_buffer\"}]}", "\"fallback\"",
              "/outputs/windows/0/fallback", {"cannot be a fallback"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\"],\n \"swap_eyes\": 0}]}", "\"swap_eyes\"",
              "/outputs/windows/0/swap_eyes", {"expected true or false"});
}

TEST(OutputConfig, ErrorsAgainstTheWalls) {
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\"front\",\n \"flor\"]}]}", " \"flor\"",
              "/outputs/windows/0/walls/1", {"unknown wall \"flor\"", "did you mean \"floor\"?", "\"front\", \"floor\""});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [\n {\"wall\": \"ceiling\"}]}]}", "{\"wall\"",
              "/outputs/windows/0/walls/0", {"unknown wall \"ceiling\"", "the walls are"});
  expectError("{\"windows\": [{\"name\": \"a\", \"size\": [100, 100], \"walls\": [\n {\"wall\": \"front\", \"viewport\": [50, 0, 60, 10]}]}]}",
              "{\"wall\"", "/outputs/windows/0/walls/0", {"reaches beyond the window's canvas of 100 x 100"});
  expectError("{\"windows\": [{\"name\": \"a\", \"size\": [100, 200], \"rotation\": 90, \"walls\": [\n {\"wall\": \"front\", \"viewport\": [0, 0, 10, 150]}]}]}",
              "{\"wall\"", "/outputs/windows/0/walls/0", {"canvas of 200 x 100", "turned by the rotation"});
  expectError("{\"windows\": [{\"name\": \"a\", \"walls\": [{\"wall\": \"front\", \"viewport\": [0, 0, 20, 20]},\n {\"wall\": \"floor\", \"viewport\": [19, 19, 5, 5]}]}]}",
              "{\"wall\": \"floor\"", "/outputs/windows/0/walls/1", {"overlaps the viewport [0, 0, 20, 20] of wall \"front\""});
  // A size given without viewports: the walls must fit.
  expectError("{\"windows\": [{\"name\": \"a\", \"size\": [250, 100], \"walls\": [\"front\",\n \"floor\"]}]}", " \"floor\"",
              "/outputs/windows/0/walls/1", {"[200, 0, 100, 100]", "reaches beyond"});
}

}  // namespace
}  // namespace cavern
