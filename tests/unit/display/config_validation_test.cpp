// Tests every display-config validation error: file, line, JSON path, problem, residual, advice.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <random>
#include <regex>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {
namespace {

// 1-based line of the first occurrence of `needle` in `text` (counted here, not by the reader).
int lineOf(const std::string& text, const std::string& needle, std::size_t from = 0) {
  const std::size_t at = text.find(needle, from);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

InputError loadError(const std::string& text, const std::string& file = "site/cave.json", const LoadOptions& opts = {}) {
  try {
    parseDisplayConfig(text, file, opts);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, "", "");
}

// The number matched by the first group of `pattern` in `s`.
double grab(const std::string& s, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(s, m, std::regex(pattern))) {
    ADD_FAILURE() << "no match for /" << pattern << "/ in: " << s;
    return NAN;
  }
  return std::stod(m[1].str());
}

constexpr const char* NUM = "(-?[0-9.]+(?:e[-+]?[0-9]+)?)";

// Asserts that what() reads "file:line: path: problem" and the problem holds every word.
void expectParts(const InputError& e, const std::string& file, int line, const std::string& path,
                 std::initializer_list<std::string> words) {
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.path(), path) << e.what();
  const std::string what = e.what();
  const std::string prefix = file + ":" + std::to_string(line) + ": " + (path.empty() ? "" : path + ": ");
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  for (const std::string& w : words) EXPECT_NE(e.problem().find(w), std::string::npos) << "'" << w << "' not in: " << what;
}

const char* DEFAULT_VIEWER = R"({"default_head": {"position": [0, 0.65, 0.3]}})";

// A config around the given walls (and viewer), in metres unless told.
std::string config(const std::string& walls, const std::string& viewer = DEFAULT_VIEWER, const std::string& units = "m",
                   const std::string& extra = "") {
  return "{\n  \"cavern_display\": 1,\n  \"name\": \"t\",\n  \"units\": \"" + units + "\",\n  \"up\": \"+y\",\n" + extra +
         "  \"viewer\": " + viewer + ",\n  \"walls\": [\n" + walls + "\n  ]\n}\n";
}

std::string cornerWall(const std::string& ll, const std::string& lr, const std::string& ul, const std::string& ur = "",
                       const std::string& name = "front") {
  std::string s = "    {\"name\": \"" + name + "\", \"resolution\": [1024, 768],\n     \"corners\": {\n" +
                  "       \"lower_left\": " + ll + ",\n       \"lower_right\": " + lr + ",\n       \"upper_left\": " + ul;
  if (!ur.empty()) s += ",\n       \"upper_right\": " + ur;
  return s + "}}";
}

const std::string LL = "[-1.5, -1, -1.5]", LR = "[1.5, -1, -1.5]", UL = "[-1.5, 1.25, -1.5]", UR = "[1.5, 1.25, -1.5]";

TEST(ConfigValidation, AValidWallLoads) {
  EXPECT_NO_THROW(parseDisplayConfig(config(cornerWall(LL, LR, UL, UR)), "t.json"));
}

TEST(ConfigValidation, SyntaxErrorsCarryFileLineAndColumn) {
  const std::string text = "{\n  \"cavern_display\": 1,\n  \"name\": \"t\"\n  \"units\": \"m\"\n}";
  const InputError e = loadError(text);
  expectParts(e, "site/cave.json", 4, "", {"column 3", "expected ',' or '}' after object member"});
}

TEST(ConfigValidation, TopLevelMustBeAnObjectWithVersion1) {
  expectParts(loadError("[1, 2]"), "site/cave.json", 1, "", {"expected an object", "found an array"});
  expectParts(loadError("{\n \"name\": \"x\"}"), "site/cave.json", 1, "/cavern_display",
              {"missing required field \"cavern_display\"", "not a cavern display configuration", "\"cavern_display\": 1"});
  const std::string v2 = "{\n \"cavern_display\": 2, \"name\": \"x\"}";
  expectParts(loadError(v2), "site/cave.json", 2, "/cavern_display", {"unsupported format version 2", "reads \"cavern_display\": 1"});
}

TEST(ConfigValidation, UnknownFieldsAtEveryLevelNameTheAllowedOnesAndTheNearest) {
  struct Case {
    std::string text, needle, path, typo, suggestion, allowed;
  };
  const std::string wall = cornerWall(LL, LR, UL);
  std::vector<Case> cases;
  {
    std::string t = config(wall, DEFAULT_VIEWER, "m", "  \"nmae\": \"x\",\n");
    cases.push_back({t, "\"nmae\"", "/nmae", "nmae", "name", "\"cavern_display\", \"name\", \"description\""});
  }
  {
    std::string w = wall;
    w.replace(w.find("\"resolution\""), 12, "\"resolutoin\"");
    cases.push_back({config(w), "\"resolutoin\"", "/walls/0/resolutoin", "resolutoin", "resolution",
                     "\"name\", \"output\", \"resolution\", \"attached_to\", \"corners\""});
  }
  {
    std::string w = cornerWall(LL, LR, UL, UR);
    w.replace(w.find("\"upper_right\""), 13, "\"upper_rihgt\"");
    cases.push_back({config(w), "\"upper_rihgt\"", "/walls/0/corners/upper_rihgt", "upper_rihgt", "upper_right",
                     "\"lower_left\", \"lower_right\", \"upper_left\", \"upper_right\""});
  }
  cases.push_back({config(wall, "{\n    \"ipdd\": 0.063}"), "\"ipdd\"", "/viewer/ipdd", "ipdd", "ipd", "\"ipd\", \"eyes\""});
  cases.push_back({config(wall, "{\"default_head\": {\n   \"positon\": [0, 0, 0]}}"), "\"positon\"", "/viewer/default_head/positon",
                   "positon", "position", "\"position\", \"orientation\""});
  cases.push_back({config(wall, "{\"eyes\": {\"left\": [-0.03, 0, 0], \"right\": [0.03, 0, 0],\n \"centre\": [0, 0, 0]}}"),
                   "\"centre\"", "/viewer/eyes/centre", "centre", "", "\"left\", \"right\""});
  {
    std::string w = wall;
    w.replace(w.find("\"name\""), 6, "\"centre\": [0, 0, 0], \"name\"");
    cases.push_back({config(w), "\"centre\"", "/walls/0/centre", "centre", "center", "\"center\", \"width\", \"height\""});
  }
  for (const Case& c : cases) {
    const InputError e = loadError(c.text);
    std::vector<std::string> words = {"unknown field \"" + c.typo + "\"", c.allowed};
    if (!c.suggestion.empty()) words.push_back("did you mean \"" + c.suggestion + "\"?");
    expectParts(e, "site/cave.json", lineOf(c.text, c.needle), c.path, {});
    for (const std::string& w : words) EXPECT_NE(e.problem().find(w), std::string::npos) << w << " not in " << e.what();
    if (c.suggestion.empty()) {
      EXPECT_EQ(e.problem().find("did you mean"), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigValidation, UnitsAreRequiredAndMustBeKnown) {
  const std::string wall = cornerWall(LL, LR, UL);
  std::string text = config(wall);
  text.erase(text.find("  \"units\""), std::string("  \"units\": \"m\",\n").size());
  expectParts(loadError(text), "site/cave.json", 1, "/units",
              {"missing required field \"units\"", "say which unit the lengths are in: one of m, cm, mm, in, ft"});
  const std::string meters = config(wall, DEFAULT_VIEWER, "meters");
  expectParts(loadError(meters), "site/cave.json", lineOf(meters, "\"meters\""), "/units",
              {"unknown unit \"meters\"", "use one of m, cm, mm, in, ft", "did you mean \"m\"?"});
  const std::string furlong = config(wall, DEFAULT_VIEWER, "furlong");
  const InputError e = loadError(furlong);
  expectParts(e, "site/cave.json", lineOf(furlong, "\"furlong\""), "/units", {"unknown unit \"furlong\"", "m, cm, mm, in, ft"});
  EXPECT_EQ(e.problem().find("did you mean"), std::string::npos);
}

TEST(ConfigValidation, UpAxisIsRequiredAndMustBeAnAxis) {
  const std::string wall = cornerWall(LL, LR, UL);
  std::string text = config(wall);
  text.replace(text.find("\"+y\""), 4, "\"w\"");
  expectParts(loadError(text), "site/cave.json", lineOf(text, "\"w\""), "/up",
              {"unknown up axis \"w\"", "y, +y, -y, z, +z, -z, x, +x, -x"});
  std::string missing = config(wall);
  missing.erase(missing.find("  \"up\""), std::string("  \"up\": \"+y\",\n").size());
  expectParts(loadError(missing), "site/cave.json", 1, "/up", {"missing required field \"up\"", "\"up\": \"+y\""});
}

TEST(ConfigValidation, WrongTypesSayWhatWasExpected) {
  struct Case {
    std::string text, needle, path;
    std::vector<std::string> words;
  };
  std::vector<Case> cases;
  {
    const std::string t = config(cornerWall(LL, "[1.5, -1]", UL));
    cases.push_back({t, "[1.5, -1]", "/walls/0/corners/lower_right",
                     {"expected an array of 3 numbers (x, y, z in m)", "found an array of 2"}});
  }
  {
    const std::string t = config(cornerWall(LL, LR, "\"top\""));
    cases.push_back({t, "\"top\"", "/walls/0/corners/upper_left", {"expected an array of 3 numbers (x, y, z in m)", "found a string"}});
  }
  {
    const std::string t = config(cornerWall("[-1.5, \"-1\", -1.5]", LR, UL));
    cases.push_back({t, "\"-1\"", "/walls/0/corners/lower_left/1", {"expected an array of 3 numbers", "element 1 is a string"}});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), "{\n  \"ipd\": \"63mm\"}");
    cases.push_back({t, "\"63mm\"", "/viewer/ipd", {"expected a number (a length in m)", "found a string"}});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), "{\n  \"stereo\": 1}");
    cases.push_back({t, "\"stereo\"", "/viewer/stereo", {"expected true or false", "found a number"}});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), "{\"default_head\": {\"orientation\":\n [1, 0, 0]}}");
    cases.push_back({t, "[1, 0, 0]", "/viewer/default_head/orientation", {"expected an array of 4 numbers (a quaternion w, x, y, z)"}});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), "[\n 1]");
    cases.push_back({t, "[\n 1]", "/viewer", {"expected an object", "found an array"}});
  }
  {
    std::string t = config(cornerWall(LL, LR, UL));
    t.replace(t.find("\"name\": \"t\""), 11, "\"name\": 7");
    cases.push_back({t, "\"name\": 7", "/name", {"expected a string, found a number"}});
  }
  for (const Case& c : cases) expectParts(loadError(c.text), "site/cave.json", lineOf(c.text, c.needle), c.path, {});
  for (const Case& c : cases) {
    const InputError e = loadError(c.text);
    for (const std::string& w : c.words) EXPECT_NE(e.problem().find(w), std::string::npos) << w << " not in " << e.what();
  }
}

TEST(ConfigValidation, MissingRequiredFields) {
  {
    std::string t = config(cornerWall(LL, LR, UL));
    t.erase(t.find("  \"name\": \"t\",\n"), std::string("  \"name\": \"t\",\n").size());
    expectParts(loadError(t), "site/cave.json", 1, "/name", {"missing required field \"name\"", "\"name\": \"cave4\""});
  }
  {
    const std::string t = "{\"cavern_display\": 1, \"name\": \"t\", \"units\": \"m\", \"up\": \"y\"}";
    expectParts(loadError(t), "site/cave.json", 1, "/walls", {"missing required field \"walls\"", "at least one wall"});
    const std::string empty = "{\"cavern_display\": 1, \"name\": \"t\", \"units\": \"m\", \"up\": \"y\",\n \"walls\": []}";
    expectParts(loadError(empty), "site/cave.json", 2, "/walls", {"\"walls\" is empty", "at least one wall"});
  }
  {
    const std::string t = config("    {\"resolution\": [1024, 768],\n     \"corners\": {}}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "{\"resolution\""), "/walls/0/name",
                {"missing required field \"name\"", "unique name"});
  }
  {
    const std::string t = config("    {\"name\": \"front\",\n \"corners\": {}}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "{\"name\""), "/walls/0/resolution",
                {"missing required field \"resolution\"", "[width, height]", "[1024, 768]"});
  }
  {
    const std::string t = config("    {\"name\": \"front\", \"resolution\": [1024, 768],\n     \"corners\": {\n"
                                 "       \"lower_left\": [-1.5, -1, -1.5], \"upper_left\": [-1.5, 1.25, -1.5]}}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners/lower_right",
                {"missing required corner \"lower_right\"", "lower_left, lower_right and upper_left"});
  }
  {
    const std::string t = config("    {\"name\": \"front\", \"resolution\": [1024, 768],\n     \"center\": [0, 0.125, -1.5],\n"
                                 "     \"height\": 2.25}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "{\"name\""), "/walls/0/width",
                {"missing required field \"width\"", "\"width\" and \"height\""});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), "{\"eyes\": {\n \"left\": [-0.03, 0, 0]}}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "{\"eyes\"") , "/viewer/eyes/right",
                {"missing required field \"right\"", "both eye positions"});
  }
}

TEST(ConfigValidation, DuplicateWallNamesAndOutputs) {
  const std::string a = cornerWall(LL, LR, UL, "", "front");
  {
    const std::string t = config(a + ",\n" + cornerWall(LL, LR, UL, "", "front"));
    const std::size_t second = t.find("\"front\"", t.find("\"front\"") + 1);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"front\"", second), "/walls/1/name",
                {"duplicate wall name \"front\"", "also /walls/0 on line " + std::to_string(lineOf(t, "{\"name\": \"front\"")),
                 "give each wall its own name"});
  }
  {
    std::string b = cornerWall(LL, LR, UL, "", "front2");
    b.replace(b.find("\"resolution\""), 12, "\"output\": \"front\", \"resolution\"");
    const std::string t = config(a + ",\n" + b);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"output\""), "/walls/1/output",
                {"duplicate output name \"front\"", "also wall \"front\", /walls/0", "its own \"output\""});
  }
  {
    std::string b = cornerWall(LL, LR, UL, "", "front");
    b.replace(b.find("\"resolution\""), 12, "\"output\": \"front/wall 1\", \"resolution\"");
    const std::string t = config(b);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"output\""), "/walls/0/output",
                {"output name \"front/wall 1\"", "only letters, digits, '_' and '-'", "\"front_wall_1\""});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL, "", "front wall"));
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"front wall\""), "/walls/0/name",
                {"not usable as an output name", "add \"output\": \"front_wall\""});
  }
}

TEST(ConfigValidation, ResolutionMustBeTwoWholeNumbersUpTo16384) {
  struct Case {
    std::string value, path, found;
  };
  const Case cases[] = {{"[0, 768]", "/walls/0/resolution/0", "found 0 as the width"},
                        {"[1024, -768]", "/walls/0/resolution/1", "found -768 as the height"},
                        {"[1024.5, 768]", "/walls/0/resolution/0", "found 1024.5 as the width"},
                        {"[16385, 768]", "/walls/0/resolution/0", "found 16385 as the width"},
                        {"[1024, \"768\"]", "/walls/0/resolution/1", "found \"768\" as the height"},
                        {"[1024]", "/walls/0/resolution", "found an array of 1"},
                        {"\"1024x768\"", "/walls/0/resolution", "found a string"}};
  for (const Case& c : cases) {
    std::string w = cornerWall(LL, LR, UL);
    w.replace(w.find("[1024, 768]"), 11, "\n" + c.value);
    const std::string t = config(w);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\n" + c.value) + 1, c.path,
                {"resolution must be [width, height] in pixels: two whole numbers from 1 to 16384", c.found});
  }
  std::string ok = cornerWall(LL, LR, UL);
  ok.replace(ok.find("[1024, 768]"), 11, "[16384, 1]");
  EXPECT_NO_THROW(parseDisplayConfig(config(ok), "t"));
}

TEST(ConfigValidation, GeometryIsCornersOrCentreNeverBothOrNeither) {
  {
    std::string w = cornerWall(LL, LR, UL);
    w.replace(w.find("\"corners\""), 9, "\"center\": [0, 0, -1.5],\n     \"corners\"");
    const std::string t = config(w);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"center\""), "/walls/0/center",
                {"give either \"corners\" or \"center\"", "not both"});
  }
  {
    const std::string t = config("    {\"name\": \"front\",\n     \"resolution\": [1024, 768]}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "{\"name\""), "/walls/0/corners",
                {"missing the wall's geometry", "\"corners\"", "\"center\", \"width\" and \"height\""});
  }
  {
    std::string w = cornerWall(LL, LR, UL);
    w.replace(w.find("\"corners\""), 9, "\"heading\": 90,\n     \"corners\"");
    const std::string t = config(w);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"heading\""), "/walls/0/heading",
                {"\"heading\" belongs to the centre form", "with \"corners\" remove it"});
  }
  {
    std::string w = cornerWall(LL, LR, UL);
    w.replace(w.find("\"corners\""), 9, "\"attached_to\": \"hed\",\n     \"corners\"");
    const std::string t = config(w);
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"attached_to\""), "/walls/0/attached_to",
                {"attached_to must be \"room\"", "or \"head\"", "found \"hed\""});
  }
  {
    const std::string t = config("    {\"name\": \"front\", \"resolution\": [1024, 768], \"center\": [0, 0.125, -1.5],\n"
                                 "     \"width\": 0, \"height\": 2.25}");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"width\""), "/walls/0/width", {"width must be a positive length (in m)", "found 0"});
  }
}

TEST(ConfigValidation, CoincidentCornersReportTheEdgeLength) {
  {
    const std::string t = config(cornerWall(LL, LL, UL));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"lower_right\""), "/walls/0/corners/lower_right",
                {"lower_left and lower_right coincide", "the lower edge is 0 m long", "shorter than 1e-9 m",
                 "the wall's width to the right of lower_left"});
  }
  {
    // An edge of 5e-10 m, in metres near the origin so the length is exactly the double 5e-10.
    const std::string t = config(cornerWall("[0, 0, -1.5]", "[5e-10, 0, -1.5]", "[0, 2.25, -1.5]"));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"lower_right\""), "/walls/0/corners/lower_right", {"coincide"});
    EXPECT_DOUBLE_EQ(grab(e.problem(), std::string("lower edge is ") + NUM + " m long"), 5e-10);
  }
  {
    const std::string t = config(cornerWall("[-1500, -1000, -1500]", "[1500, -1000, -1500]", "[-1500, -1000, -1500]"),
                                 R"({"default_head": {"position": [0, 650, 300]}})", "mm");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"upper_left\""), "/walls/0/corners/upper_left",
                {"lower_left and upper_left coincide", "the left edge is 0 mm long", "height above lower_left"});
  }
}

TEST(ConfigValidation, CollinearCornersReportTheAngle) {
  {
    const std::string t = config(cornerWall(LL, LR, "[0, -1, -1.5]"));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"collinear", "the angle at lower_left is 0 degrees", "sine 0,", "below 1e-6", "at a right angle to the lower edge"});
  }
  {
    const double y = -0.9999999;  // upper_left 1e-7 m above the lower edge, 1.5 m along it
    const std::string t = config(cornerWall(LL, LR, "[0, -0.9999999, -1.5]"));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners", {"collinear", "below 1e-6"});
    const long double ex = 3.0L, eyx = 1.5L, eyy = static_cast<long double>(y) - (-1.0L);
    const long double angle = std::atan2(ex * eyy, ex * eyx) * 180.0L / 3.14159265358979323846L;
    const long double sine = eyy / std::sqrt(eyx * eyx + eyy * eyy);
    EXPECT_NEAR(grab(e.problem(), std::string("angle at lower_left is ") + NUM + " degrees"), static_cast<double>(angle),
                static_cast<double>(angle) * 1e-5);
    EXPECT_NEAR(grab(e.problem(), std::string("sine ") + NUM), static_cast<double>(sine), static_cast<double>(sine) * 1e-5);
  }
}

// Signed distance of p from the plane of (ll, lr, ul) along (lr-ll) x (ul-ll), in long double.
long double signedDistance(const long double ll[3], const long double lr[3], const long double ul[3], const long double p[3]) {
  const long double a[3] = {lr[0] - ll[0], lr[1] - ll[1], lr[2] - ll[2]};
  const long double b[3] = {ul[0] - ll[0], ul[1] - ll[1], ul[2] - ll[2]};
  const long double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const long double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return (n[0] * (p[0] - ll[0]) + n[1] * (p[1] - ll[1]) + n[2] * (p[2] - ll[2])) / len;
}

TEST(ConfigValidation, SwappedCornersNameTheExchangeAndTheSignedDistance) {
  const long double head[3] = {0, 0.65L, 0.3L};
  {
    // lower_left and lower_right exchanged.
    const std::string t = config(cornerWall(LR, LL, UL));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"faces away from the default head", "would be shown mirrored",
                 "lower_left and lower_right look swapped; exchange them",
                 "lower_left [-1.5, -1, -1.5], lower_right [1.5, -1, -1.5], upper_left [-1.5, 1.25, -1.5] (m)"});
    const long double ll[3] = {1.5L, -1, -1.5L}, lr[3] = {-1.5L, -1, -1.5L}, ul[3] = {-1.5L, 1.25L, -1.5L};
    EXPECT_NEAR(grab(e.problem(), std::string("signed distance ") + NUM + " m"), static_cast<double>(signedDistance(ll, lr, ul, head)), 1e-9);
    EXPECT_LT(signedDistance(ll, lr, ul, head), 0);
  }
  {
    // lower_left and upper_left exchanged.
    const std::string t = config(cornerWall(UL, LR, LL));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"lower_left and upper_left look swapped; exchange them"});
    const long double ll[3] = {-1.5L, 1.25L, -1.5L}, lr[3] = {1.5L, -1, -1.5L}, ul[3] = {-1.5L, -1, -1.5L};
    EXPECT_NEAR(grab(e.problem(), std::string("signed distance ") + NUM + " m"), static_cast<double>(signedDistance(ll, lr, ul, head)), 1e-9);
  }
  {
    // All four named as seen from behind the wall: left and right mirrored.
    const std::string t = config(cornerWall(LR, LL, UR, UL));
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"left and right look exchanged", "exchange lower_left with lower_right and upper_left with upper_right",
                 "upper_right [1.5, 1.25, -1.5]", "signed distance -1.8 m"});
  }
  {
    // The default head behind a correct wall: the same check, and the message says so.
    const std::string t = config(cornerWall(LL, LR, UL), R"({"default_head": {"position": [0, 0.65, -2]}})");
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"faces away", "signed distance -0.5 m", "the default head is behind it: move viewer.default_head in front of it"});
  }
  {
    const std::string t = config(cornerWall(LL, LR, UL), R"({"default_head": {"position": [0.2, 0.1, -1.5]}})");
    expectParts(loadError(t), "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
                {"plane passes through the default head", "signed distance 0 m"});
  }
}

TEST(ConfigValidation, SwappedCentreFormWallSuggestsTheHeadingThatFacesTheViewer) {
  const std::string t = config("    {\"name\": \"left\", \"resolution\": [1024, 768],\n     \"center\": [-1.5, 0.125, 0],"
                               " \"width\": 3, \"height\": 2.25, \"heading\": -90}");
  const InputError e = loadError(t);
  expectParts(e, "site/cave.json", lineOf(t, "\"center\""), "/walls/0/center",
              {"faces away from the default head", "signed distance -1.5 m", "\"heading\": 90 would face the viewer"});
}

TEST(ConfigValidation, HeadAttachedWallsMustFaceTheHeadOrigin) {
  // A 4:3 screen (like its 1024x768 pixels) named as seen from behind: left and right mirrored.
  std::string w = cornerWall("[0.04, -0.03, -0.04]", "[-0.04, -0.03, -0.04]", "[0.04, 0.03, -0.04]");
  w.replace(w.find("\"corners\""), 9, "\"attached_to\": \"head\", \"corners\"");
  const std::string t = config(w);
  const InputError e = loadError(t);
  expectParts(e, "site/cave.json", lineOf(t, "\"corners\""), "/walls/0/corners",
              {"faces away from the head origin", "head coordinates", "signed distance -0.04 m",
               "left and right look exchanged", "lower_left [-0.04, -0.03, -0.04], lower_right [0.04, -0.03, -0.04], "
               "upper_left [-0.04, 0.03, -0.04] (m)", "a head-attached wall must lie in front of the head origin"});
}

// Long-double residuals of a corner set, computed here from the values written in the test.
struct Residuals {
  long double angleDeg, angleErrorDeg, angleErrorMm, fourthMm, fourthPx, planarityMm, pitchMm;
  long double expectedUl[3], expectedUr[3];
};

Residuals residuals(const long double ll[3], const long double lr[3], const long double ul[3], const long double ur[3],
                    int pw, int ph) {
  Residuals r{};
  long double ex[3], ey[3];
  for (int i = 0; i < 3; ++i) {
    ex[i] = lr[i] - ll[i];
    ey[i] = ul[i] - ll[i];
  }
  auto dot = [](const long double* a, const long double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const long double exl = std::sqrt(dot(ex, ex)), eyl = std::sqrt(dot(ey, ey));
  const long double cosine = dot(ex, ey) / (exl * eyl);
  r.angleDeg = std::acos(cosine) * 180.0L / 3.14159265358979323846L;
  r.angleErrorDeg = std::fabs(90.0L - r.angleDeg);
  r.angleErrorMm = eyl * std::sin(r.angleErrorDeg * 3.14159265358979323846L / 180.0L) * 1000.0L;  // height * sin(error)
  r.pitchMm = std::min(exl / pw, eyl / ph) * 1000.0L;
  long double d[3];
  for (int i = 0; i < 3; ++i) d[i] = ur[i] - (lr[i] + ul[i] - ll[i]);
  r.fourthMm = std::sqrt(dot(d, d)) * 1000.0L;
  r.fourthPx = r.fourthMm / r.pitchMm;
  r.planarityMm = std::fabs(signedDistance(ll, lr, ul, ur)) * 1000.0L;
  // Right corners: keep ll and the lower edge; up is the part of ey normal to ex, scaled to |ey|.
  long double up[3];
  const long double along = dot(ey, ex) / (exl * exl);
  for (int i = 0; i < 3; ++i) up[i] = ey[i] - along * ex[i];
  const long double upl = std::sqrt(dot(up, up));
  for (int i = 0; i < 3; ++i) {
    r.expectedUl[i] = ll[i] + eyl * up[i] / upl;
    r.expectedUr[i] = lr[i] + eyl * up[i] / upl;
  }
  return r;
}

// The three numbers of "[x, y, z]" right after `prefix` in s.
std::array<double, 3> grabVec(const std::string& s, const std::string& prefix) {
  std::array<double, 3> v{NAN, NAN, NAN};
  const std::size_t at = s.find(prefix + "[");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no '" << prefix << "[' in: " << s;
    return v;
  }
  const char* c = s.c_str() + at + prefix.size() + 1;
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(c, &end);
    c = end;
    while (*c == ',' || *c == ' ') ++c;
  }
  return v;
}

void expectNear(double got, long double want, double rel, const std::string& what) {
  EXPECT_NEAR(got, static_cast<double>(want), std::max(1e-12, std::fabs(static_cast<double>(want)) * rel)) << what;
}

TEST(ConfigValidation, NotARectangleReportsAngleFarCornerFourthCornerAndTheRightCorners) {
  // upper_left 5 mm to the right of where a rectangle needs it; upper_right where it should be.
  const std::string t = config(cornerWall(LL, LR, "[-1.495, 1.25, -1.5]", UR));
  const InputError e = loadError(t);
  expectParts(e, "site/cave.json", lineOf(t, "\"upper_left\""), "/walls/0/corners/upper_left",
              {"not a rectangle", "degrees from 90", "mm at the far corner", "more than the tolerance of",
               "1 pixel at the smaller of the wall's pitch", "the reference pitch of 1.5625 mm, 1920 px across 3 m",
               "corner_tolerance_mm", "px) from lower_right + upper_left - lower_left (",
               "mm from the plane of the other three corners", "upper_left would be [-1.5, 1.25000556, -1.5]",
               "upper_right [1.5, 1.25000556, -1.5] (m)"});
  const long double ll[3] = {-1.5L, -1, -1.5L}, lr[3] = {1.5L, -1, -1.5L}, ul[3] = {-1.495L, 1.25L, -1.5L},
                    ur[3] = {1.5L, 1.25L, -1.5L};
  const Residuals r = residuals(ll, lr, ul, ur, 1024, 768);
  const std::string p = e.problem();
  expectNear(grab(p, std::string("angle at lower_left is ") + NUM + " degrees"), r.angleDeg, 1e-8, "angle");
  expectNear(grab(p, std::string(NUM) + " degrees from 90"), r.angleErrorDeg, 1e-5, "angle error");
  expectNear(grab(p, std::string(NUM) + " mm at the far corner"), r.angleErrorMm, 1e-5, "far corner mm");
  expectNear(grab(p, std::string("tolerance of ") + NUM + " mm"), std::min(r.pitchMm, 1.5625L), 1e-5, "tolerance");
  expectNear(grab(p, std::string("smaller of the wall's pitch, ") + NUM + " mm"), r.pitchMm, 1e-5, "wall pitch");
  expectNear(grab(p, std::string("upper_right is ") + NUM + " mm"), r.fourthMm, 1e-5, "fourth corner mm");
  expectNear(grab(p, std::string("mm \\(") + NUM + " px\\)"), r.fourthPx, 1e-5, "fourth corner px");
  expectNear(grab(p, std::string("lower_left \\(") + NUM + " px at the reference pitch"), r.fourthMm / 1.5625L, 1e-5,
             "fourth corner px at the reference pitch");
  expectNear(grab(p, std::string("and ") + NUM + " mm from the plane"), r.planarityMm, 1e-5, "planarity");
  const std::array<double, 3> gotUl = grabVec(p, "upper_left would be ");
  const std::array<double, 3> gotUr = grabVec(p, "and upper_right ");
  for (int k = 0; k < 3; ++k) {
    expectNear(gotUl[k], r.expectedUl[k], 1e-8, "expected upper_left");
    expectNear(gotUr[k], r.expectedUr[k], 1e-8, "expected upper_right");
  }
}

TEST(ConfigValidation, AFourthCornerOffTheRectangleIsRejectedWithMmAndPixels) {
  // upper_right 4 mm too far right (in the plane): the three others are a rectangle.
  const std::string t = config(cornerWall(LL, LR, UL, "[1.504, 1.25, -1.5]"));
  const InputError e = loadError(t);
  expectParts(e, "site/cave.json", lineOf(t, "\"upper_right\""), "/walls/0/corners/upper_right",
              {"upper_right does not complete a rectangle", "from lower_right + upper_left - lower_left",
               "more than the tolerance of", "the angle at lower_left is 90 degrees",
               "for a rectangle upper_right would be [1.5, 1.25, -1.5] (m)"});
  const long double ll[3] = {-1.5L, -1, -1.5L}, lr[3] = {1.5L, -1, -1.5L}, ul[3] = {-1.5L, 1.25L, -1.5L},
                    ur[3] = {1.504L, 1.25L, -1.5L};
  const Residuals r = residuals(ll, lr, ul, ur, 1024, 768);
  expectNear(grab(e.problem(), std::string("upper_right is ") + NUM + " mm"), r.fourthMm, 1e-5, "fourth mm");
  expectNear(grab(e.problem(), std::string("mm \\(") + NUM + " px\\)"), r.fourthPx, 1e-5, "fourth px");
  expectNear(grab(e.problem(), std::string("and ") + NUM + " mm from the plane"), r.planarityMm, 1e-5, "planarity");
  EXPECT_NEAR(static_cast<double>(r.fourthPx), 4.0 / (3000.0 / 1024.0), 1e-9);  // the hand value
}

TEST(ConfigValidation, ANonPlanarFourthCornerReportsItsDistanceFromThePlane) {
  // upper_right 3 mm in front of the plane of the other three, in centimetres.
  const std::string t = config(cornerWall("[-150, -100, -150]", "[150, -100, -150]", "[-150, 125, -150]", "[150, 125, -149.7]"),
                               R"({"default_head": {"position": [0, 65, 30]}})", "cm");
  const InputError e = loadError(t);
  expectParts(e, "site/cave.json", lineOf(t, "\"upper_right\""), "/walls/0/corners/upper_right",
              {"upper_right does not complete a rectangle", "from the plane of the other three corners",
               "upper_right would be [150, 125, -150] (cm)"});
  const long double ll[3] = {-1.5L, -1, -1.5L}, lr[3] = {1.5L, -1, -1.5L}, ul[3] = {-1.5L, 1.25L, -1.5L},
                    ur[3] = {1.5L, 1.25L, -1.497L};
  const Residuals r = residuals(ll, lr, ul, ur, 1024, 768);
  expectNear(grab(e.problem(), std::string("and ") + NUM + " mm from the plane"), r.planarityMm, 1e-5, "planarity");
  expectNear(grab(e.problem(), std::string("upper_right is ") + NUM + " mm"), r.fourthMm, 1e-5, "fourth mm");
  EXPECT_NEAR(static_cast<double>(r.planarityMm), 3.0, 1e-9);
}

TEST(ConfigValidation, ToleranceComesFromTheFileOrTheOptions) {
  const std::string oneMm = cornerWall(LL, LR, "[-1.499, 1.25, -1.5]");
  // Default 1 px (2.93 mm): 1 mm is repaired.
  EXPECT_NO_THROW(parseDisplayConfig(config(oneMm), "t"));
  // The file asks for 0.5 mm: rejected, and the message names that tolerance.
  const std::string strict = config(oneMm, DEFAULT_VIEWER, "m", "  \"corner_tolerance_mm\": 0.5,\n");
  expectParts(loadError(strict), "site/cave.json", lineOf(strict, "\"upper_left\""), "/walls/0/corners/upper_left",
              {"not a rectangle", "the tolerance of 0.5 mm (corner_tolerance_mm)"});
  // The options override the file.
  LoadOptions loose;
  loose.cornerToleranceMm = 2.0;
  EXPECT_NO_THROW(parseDisplayConfig(strict, "t", loose));
  const std::string fiveMm = config(cornerWall(LL, LR, "[-1.495, 1.25, -1.5]"));
  EXPECT_THROW(parseDisplayConfig(fiveMm, "t"), InputError);
  LoadOptions ten;
  ten.cornerToleranceMm = 10.0;
  const DisplayConfig c = parseDisplayConfig(fiveMm, "t", ten);
  EXPECT_FALSE(c.walls[0].residuals.repair.empty());
  const std::string negative = config(oneMm, DEFAULT_VIEWER, "m", "  \"corner_tolerance_mm\": -1,\n");
  expectParts(loadError(negative), "site/cave.json", lineOf(negative, "-1,"), "/corner_tolerance_mm",
              {"must be a positive number of millimetres", "found -1"});
}

TEST(ConfigValidation, SmallErrorsAreOrthonormalizedAndReported) {
  const double x = -1.499;  // upper_left 1 mm to the right: within 1 px (2.93 mm)
  const std::string t = config(cornerWall(LL, LR, "[-1.499, 1.25, -1.5]", UR));
  const DisplayConfig c = parseDisplayConfig(t, "site/cave.json");
  ASSERT_EQ(c.walls.size(), 1u);
  const WallConfig& w = c.walls[0];
  const Screen& s = w.screen;
  // Orthonormal: from the basis and from the stored corners themselves.
  EXPECT_LE(std::abs(glm::dot(s.right, s.up)), 1e-9);
  const Vec3d ex = s.lowerRight - s.lowerLeft, ey = s.upperLeft - s.lowerLeft;
  EXPECT_LE(std::abs(glm::dot(ex, ey)) / (glm::length(ex) * glm::length(ey)), 1e-9);
  // Kept: lower_left, lower_right and the left edge's length; upper_left moved straight up.
  EXPECT_EQ(s.lowerLeft, Vec3d(-1.5, -1, -1.5));
  EXPECT_EQ(s.lowerRight, Vec3d(1.5, -1, -1.5));
  const long double eyx = static_cast<long double>(x) + 1.5L, eyy = 2.25L;
  const long double height = std::sqrt(eyx * eyx + eyy * eyy);
  EXPECT_NEAR(s.upperLeft.x, -1.5, 1e-15);
  EXPECT_NEAR(s.upperLeft.y, static_cast<double>(-1.0L + height), 1e-15);
  EXPECT_NEAR(s.upperLeft.z, -1.5, 1e-15);
  EXPECT_NEAR(s.height, static_cast<double>(height), 1e-15);
  // Residuals reported, computed here from the written corners.
  const long double ll[3] = {-1.5L, -1, -1.5L}, lr[3] = {1.5L, -1, -1.5L}, ul[3] = {static_cast<long double>(x), 1.25L, -1.5L},
                    ur[3] = {1.5L, 1.25L, -1.5L};
  const Residuals r = residuals(ll, lr, ul, ur, 1024, 768);
  expectNear(w.residuals.cornerAngleErrorDeg, r.angleErrorDeg, 1e-9, "angle error deg");
  expectNear(w.residuals.cornerAngleErrorMm, r.angleErrorMm, 1e-9, "angle error mm");
  ASSERT_TRUE(w.residuals.fourthCornerMm.has_value());
  expectNear(*w.residuals.fourthCornerMm, r.fourthMm, 1e-9, "fourth mm");
  expectNear(*w.residuals.fourthCornerPx, r.fourthPx, 1e-9, "fourth px");
  EXPECT_NEAR(w.residuals.planarityMm, 0.0, 1e-9);
  EXPECT_NE(w.residuals.repair.find("orthonormalized"), std::string::npos) << w.residuals.repair;
  expectNear(grab(w.residuals.repair, std::string("moved by ") + NUM + " mm"),
             std::sqrt(eyx * eyx + (height - eyy) * (height - eyy)) * 1000.0L, 1e-5, "moved");
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("wall \"front\""), std::string::npos) << c.notes[0];
  EXPECT_NE(c.notes[0].find("site/cave.json:"), std::string::npos) << c.notes[0];
  EXPECT_NE(c.notes[0].find("orthonormalized"), std::string::npos) << c.notes[0];
  expectNear(grab(c.notes[0], std::string("upper_right residual ") + NUM + " mm"), r.fourthMm, 1e-5, "note residual");
}

TEST(ConfigValidation, NoisyMeasuredCornersAreRepairedOrRejectedByTheirResiduals) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.0004, 0.0004);  // +-0.4 mm per coordinate
  int repaired = 0;
  for (int trial = 0; trial < 50; ++trial) {
    long double c[4][3] = {{-1.5L, -1, -1.5L}, {1.5L, -1, -1.5L}, {-1.5L, 1.25L, -1.5L}, {1.5L, 1.25L, -1.5L}};
    std::string text[4];
    for (int k = 0; k < 4; ++k) {
      text[k] = "[";
      for (int i = 0; i < 3; ++i) {
        const double v = static_cast<double>(c[k][i]) + noise(rng);
        c[k][i] = v;
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        text[k] += std::string(buf) + (i < 2 ? ", " : "]");
      }
    }
    const Residuals r = residuals(c[0], c[1], c[2], c[3], 1024, 768);
    const std::string t = config(cornerWall(text[0], text[1], text[2], text[3]));
    const long double tol = std::min(r.pitchMm, 1.5625L);  // 1 px, at most 1 px at the reference pitch
    const bool within = r.angleErrorMm <= tol && r.fourthMm <= tol;
    if (!within) {
      EXPECT_THROW(parseDisplayConfig(t, "t"), InputError);
      continue;
    }
    const DisplayConfig cfg = parseDisplayConfig(t, "t");
    const WallConfig& w = cfg.walls[0];
    ++repaired;
    EXPECT_LE(std::abs(glm::dot(w.screen.right, w.screen.up)), 1e-9);
    const Vec3d ex = w.screen.lowerRight - w.screen.lowerLeft, ey = w.screen.upperLeft - w.screen.lowerLeft;
    EXPECT_LE(std::abs(glm::dot(ex, ey)) / (glm::length(ex) * glm::length(ey)), 1e-9);
    expectNear(w.residuals.cornerAngleErrorMm, r.angleErrorMm, 1e-6, "angle mm");
    expectNear(*w.residuals.fourthCornerMm, r.fourthMm, 1e-6, "fourth mm");
    expectNear(w.residuals.planarityMm, r.planarityMm, 1e-6, "planarity");
    EXPECT_FALSE(w.residuals.repair.empty());
    EXPECT_GT(glm::dot(w.screen.normal, Vec3d(0, 0.65, 0.3) - w.screen.lowerLeft), 0);
  }
  EXPECT_GT(repaired, 10);
}

TEST(ConfigValidation, ViewerValuesMustBeUsable) {
  const std::string wall = cornerWall(LL, LR, UL);
  struct Case {
    std::string viewer, needle, path;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"{\n \"ipd\": 0}", "\"ipd\"", "/viewer/ipd", {"ipd must be a positive length (in m)", "found 0"}},
      {"{\n \"ipd\": -0.063}", "\"ipd\"", "/viewer/ipd", {"ipd must be a positive length", "found -0.063"}},
      {"{\n \"near\": 0}", "\"near\"", "/viewer/near", {"near must be a positive length", "found 0"}},
      {"{\n \"rate_hz\": 0}", "\"rate_hz\"", "/viewer/rate_hz", {"rate_hz must be a positive number", "found 0"}},
      {"{\n \"near\": 1e300}", "\"near\"", "/viewer/near", {"beyond 1e12 m"}},
      {"{\"eyes\":\n {\"left\": [0.03, 0, 0], \"right\": [0.03, 0, 0]}}", "{\"left\"", "/viewer/eyes",
       {"the left and right eyes are at the same point", "0 m apart", "left [-0.0315, 0, 0] and right [0.0315, 0, 0] m"}},
      {"{\"eyes\":\n {\"left\": [0.03, 0, 0], \"right\": [-0.03, 0, 0]}}", "{\"left\"", "/viewer/eyes",
       {"the eyes look swapped", "exchange \"left\" and \"right\""}},
      {"{\"default_head\": {\"orientation\":\n [0, 0, 0, 0]}}", "[0, 0, 0, 0]", "/viewer/default_head/orientation",
       {"the orientation [0, 0, 0, 0] is not a rotation", "its norm is 0", "[1, 0, 0, 0] for no rotation"}},
      {"{\"sensor_to_head\": {\"orientation\":\n [1e-200, 0, 0, 0]}}", "[1e-200", "/viewer/sensor_to_head/orientation",
       {"is not a rotation", "unit quaternion"}},
  };
  for (const Case& c : cases) {
    const std::string t = config(wall, c.viewer);
    const InputError e = loadError(t);
    expectParts(e, "site/cave.json", lineOf(t, c.needle), c.path, {});
    for (const std::string& w : c.words) EXPECT_NE(e.problem().find(w), std::string::npos) << w << " not in " << e.what();
  }
}

TEST(ConfigValidation, LengthsBeyondRangeAreRejected) {
  const std::string t = config(cornerWall("[-1.5, -1, -1e13]", LR, UL));
  expectParts(loadError(t), "site/cave.json", lineOf(t, "-1e13"), "/walls/0/corners/lower_left/2",
              {"the length -1e+13 m is beyond 1e12 m"});
}

TEST(ConfigValidation, FilesThatCannotBeReadSaySo) {
  const std::string missing = std::string(CAVERN_SOURCE_DIR) + "/tests/data/configs/no_such_file.json";
  try {
    loadDisplayConfig(missing);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_NE(e.problem().find("cannot open the display configuration"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("check the path"), std::string::npos) << e.what();
  }
  // A bad file on disk: the message names the path as given.
  const std::string bad = std::string(CAVERN_SOURCE_DIR) + "/tests/data/configs/swapped_front.json";
  try {
    loadDisplayConfig(bad);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), 11) << e.what();
    EXPECT_EQ(e.path(), "/walls/0/corners");
    EXPECT_NE(e.problem().find("lower_left and lower_right look swapped"), std::string::npos) << e.what();
  }
}

TEST(ConfigValidation, MutatedConfigsEitherLoadFiniteOrFailWithAnInputError) {
  std::ifstream in(std::string(CAVERN_SOURCE_DIR) + "/display_configs/cave4.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string base = ss.str();
  ASSERT_GT(base.size(), 100u);
  std::mt19937 rng(5);
  const std::string alphabet = "{}[]\",:-+.0123456789eE \n\\/u\x01\xC3\xFFtrufalsn";
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = rng() % t.size();
      const int op = static_cast<int>(rng() % 3);
      const char c = alphabet[rng() % alphabet.size()];
      if (op == 0) t[at] = c;
      else if (op == 1) t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), c);
      else t.erase(at, 1 + rng() % 8);
    }
    try {
      const DisplayConfig c = parseDisplayConfig(t, "mutated.json");
      ++loaded;
      for (const WallConfig& w : c.walls) {
        EXPECT_TRUE(isFinite(w.screen.lowerLeft) && isFinite(w.screen.lowerRight) && isFinite(w.screen.upperLeft));
        EXPECT_TRUE(isFinite(w.screen.right) && isFinite(w.screen.up) && isFinite(w.screen.normal));
        EXPECT_LE(std::abs(glm::dot(w.screen.right, w.screen.up)), 1e-9);
        EXPECT_GT(glm::dot(w.screen.normal, c.viewer.defaultHead.position - w.screen.lowerLeft), 0.0);  // never mirrored
      }
      EXPECT_TRUE(std::isfinite(c.viewer.nearCap) && c.viewer.nearCap > 0);
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_EQ(e.file(), "mutated.json");
      EXPECT_GE(e.line(), 1) << e.what();
      EXPECT_FALSE(e.problem().empty());
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace cavern
