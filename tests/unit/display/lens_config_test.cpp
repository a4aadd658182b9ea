// Tests reading a wall's "lens" section: the documented fields, units, defaults, and every error naming file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {
namespace {

// A one-wall head-attached config whose lens section is `lens` (placed on line 9).
std::string configWithLens(const std::string& lens, const std::string& units = "m") {
  const double s = units == "mm" ? 1000.0 : 1.0;
  auto n = [&](double v) { return std::to_string(v * s); };
  return "{\n"
         "  \"cavern_display\": 1,\n"
         "  \"name\": \"lens\",\n"
         "  \"units\": \"" + units + "\",\n"
         "  \"up\": \"y\",\n"
         "  \"walls\": [\n"
         "    {\"name\": \"left_eye\", \"resolution\": [960, 1080], \"attached_to\": \"head\",\n"
         "     \"corners\": {\"lower_left\": [" + n(-0.06288) + ", " + n(-0.03537) + ", " + n(-0.041) + "], \"lower_right\": [0, " +
         n(-0.03537) + ", " + n(-0.041) + "], \"upper_left\": [" + n(-0.06288) + ", " + n(0.03537) + ", " + n(-0.041) + "]},\n"
         "     \"lens\": " + lens + "}\n"
         "  ]\n"
         "}\n";
}

const char* DK2_LENS =
    R"({"model": "openhmd_poly", "coefficients": [0.247, -0.145, 0.103, 0.795], "warp_scale": 0.03175,
         "center": [0.03113, 0.03537], "chromatic": [0.985, 1.0, 1.015], "eye": "left"})";

// Parses and expects an InputError at `line` whose path is `path` and whose problem contains `words`.
void expectError(const std::string& text, int line, const std::string& path, const std::string& words) {
  try {
    parseDisplayConfig(text, "lens.json");
    ADD_FAILURE() << "no error; expected " << path << ": " << words;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "lens.json") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
    // The message names all three.
    EXPECT_NE(std::string(e.what()).find("lens.json:" + std::to_string(line) + ": " + path), std::string::npos) << e.what();
  }
}

TEST(LensConfig, ReadsEveryDocumentedField) {
  const DisplayConfig c = parseDisplayConfig(configWithLens(DK2_LENS), "lens.json");
  ASSERT_TRUE(c.walls[0].lens.has_value());
  const LensConfig& l = *c.walls[0].lens;
  EXPECT_TRUE(l.given);
  EXPECT_EQ(l.model, LensModel::OpenHmdPoly);
  EXPECT_EQ(lensModelName(l.model), "openhmd_poly");
  EXPECT_EQ(l.coefficients[0], 0.247);
  EXPECT_EQ(l.coefficients[1], -0.145);
  EXPECT_EQ(l.coefficients[2], 0.103);
  EXPECT_EQ(l.coefficients[3], 0.795);
  EXPECT_EQ(l.warpScale, 0.03175);
  EXPECT_EQ(l.centre, Vec2d(0.03113, 0.03537));
  EXPECT_EQ(l.chromatic[0], 0.985);
  EXPECT_EQ(l.chromatic[1], 1.0);
  EXPECT_EQ(l.chromatic[2], 1.015);
  EXPECT_EQ(l.eye, Eye::Left);
  EXPECT_EQ(l.line, 9);
  EXPECT_EQ(l.path, "/walls/0/lens");
}

TEST(LensConfig, ChromaticDefaultsToOneAndRightEyeReads) {
  const DisplayConfig c = parseDisplayConfig(
      configWithLens(R"({"model": "openhmd_poly", "coefficients": [0, 0, 0, 1], "warp_scale": 0.03, "center": [0.03, 0.035], "eye": "right"})"),
      "lens.json");
  const LensConfig& l = *c.walls[0].lens;
  EXPECT_EQ(l.chromatic[0], 1.0);
  EXPECT_EQ(l.chromatic[1], 1.0);
  EXPECT_EQ(l.chromatic[2], 1.0);
  EXPECT_EQ(l.eye, Eye::Right);
}

TEST(LensConfig, LengthsAreInTheFileUnits) {
  const DisplayConfig c = parseDisplayConfig(
      configWithLens(R"({"model": "openhmd_poly", "coefficients": [0.247, -0.145, 0.103, 0.795], "warp_scale": 31.75,
                         "center": [31.13, 35.37], "eye": "left"})", "mm"),
      "lens.json");
  const LensConfig& l = *c.walls[0].lens;
  EXPECT_DOUBLE_EQ(l.warpScale, 0.03175);
  EXPECT_DOUBLE_EQ(l.centre.x, 0.03113);
  EXPECT_DOUBLE_EQ(l.centre.y, 0.03537);
  // Coefficients and chromatic scales are dimensionless: not converted.
  EXPECT_EQ(l.coefficients[3], 0.795);
}

TEST(LensConfig, WallWithoutLensHasNone) {
  const std::string text = configWithLens("{}");
  // An empty section is an error (model is required); a wall without one has no lens.
  expectError(text, 9, "/walls/0/lens/model", "missing required field \"model\"");
  std::string noLens = text;
  noLens.replace(noLens.find(",\n     \"lens\": {}"), std::string(",\n     \"lens\": {}").size(), "");
  const DisplayConfig c = parseDisplayConfig(noLens, "lens.json");
  EXPECT_FALSE(c.walls[0].lens.has_value());
}

TEST(LensConfig, EveryErrorNamesFileLineAndField) {
  // Not an object.
  expectError(configWithLens("[1, 2]"), 9, "/walls/0/lens", "expected an object");
  // Unknown field, with the nearest name.
  expectError(configWithLens(R"({"modle": "openhmd_poly"})"), 9, "/walls/0/lens/modle", "did you mean \"model\"?");
  // Model: wrong type, unknown name (with the nearest).
  expectError(configWithLens(R"({"model": 3})"), 9, "/walls/0/lens/model", "expected a string");
  expectError(configWithLens(R"({"model": "openhmd_pol"})"), 9, "/walls/0/lens/model", "did you mean \"openhmd_poly\"?");
  // Coefficients: missing, wrong count, non-number element, d <= 0.
  expectError(configWithLens(R"({"model": "openhmd_poly"})"), 9, "/walls/0/lens/coefficients", "missing required field");
  expectError(configWithLens(R"({"model": "openhmd_poly", "coefficients": [1, 2, 3]})"), 9, "/walls/0/lens/coefficients",
              "an array of 3");
  expectError(configWithLens(R"({"model": "openhmd_poly", "coefficients": [1, 2, "x", 1]})"), 9,
              "/walls/0/lens/coefficients/2", "element 2 is a string");
  expectError(configWithLens(R"({"model": "openhmd_poly", "coefficients": [0.2, 0, 0, 0]})"), 9,
              "/walls/0/lens/coefficients/3", "must be > 0");
  const std::string k = R"("model": "openhmd_poly", "coefficients": [0.247, -0.145, 0.103, 0.795])";
  // warp_scale: missing, zero, not a number.
  expectError(configWithLens("{" + k + "}"), 9, "/walls/0/lens/warp_scale", "missing required field");
  expectError(configWithLens("{" + k + R"(, "warp_scale": 0})"), 9, "/walls/0/lens/warp_scale", "positive length");
  expectError(configWithLens("{" + k + R"(, "warp_scale": "big"})"), 9, "/walls/0/lens/warp_scale", "expected a number");
  const std::string kw = k + R"(, "warp_scale": 0.03175)";
  // center: missing, wrong shape.
  expectError(configWithLens("{" + kw + "}"), 9, "/walls/0/lens/center", "missing required field");
  expectError(configWithLens("{" + kw + R"(, "center": [1, 2, 3]})"), 9, "/walls/0/lens/center", "an array of 3");
  const std::string kwc = kw + R"(, "center": [0.03113, 0.03537])";
  // chromatic: wrong count, out of range (names the channel).
  expectError(configWithLens("{" + kwc + R"(, "chromatic": [1, 1]})"), 9, "/walls/0/lens/chromatic", "an array of 2");
  expectError(configWithLens("{" + kwc + R"(, "chromatic": [1, 1, 3]})"), 9, "/walls/0/lens/chromatic/2",
              "blue scale 3 is outside [0.5, 2]");
  // eye: missing, unknown.
  expectError(configWithLens("{" + kwc + "}"), 9, "/walls/0/lens/eye", "missing required field");
  expectError(configWithLens("{" + kwc + R"(, "eye": "mono"})"), 9, "/walls/0/lens/eye", "\"left\" or \"right\"");
}

TEST(LensConfig, ErrorLinesPointAtTheValueWhenTheSectionSpansLines) {
  const std::string lens = "{\"model\": \"openhmd_poly\",\n"
                           "       \"coefficients\": [0.247, -0.145, 0.103, 0.795],\n"
                           "       \"warp_scale\": 0.03175,\n"
                           "       \"center\": [0.03113, 0.03537],\n"
                           "       \"chromatic\": [0.985, 1.0,\n"
                           "                     0.1],\n"
                           "       \"eye\": \"left\"}";
  expectError(configWithLens(lens), 14, "/walls/0/lens/chromatic/2", "outside [0.5, 2]");
}

}  // namespace
}  // namespace cavern
