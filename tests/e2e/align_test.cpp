// `cavern align` headless: scripted keys swap the eyes and step the IPD, the images show it, and the printed config JSON carries the adjusted values.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "E2eSupport.h"
#include "cavern/present/AlignmentPattern.h"

namespace cavern::e2e {
namespace {

namespace fs = std::filesystem;

// An 8-bit RGB image read back from a PNG.
struct Png {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  std::array<uint8_t, 3> at(int x, int y) const {
    const size_t i = (size_t(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};
Png readPng(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw std::runtime_error("cannot open " + file.string());
  const OIIO::ImageSpec& spec = in->spec();
  Png p;
  p.width = spec.width;
  p.height = spec.height;
  std::vector<uint8_t> all(size_t(p.width) * p.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data());
  p.rgb.resize(size_t(p.width) * p.height * 3);
  for (size_t i = 0; i < size_t(p.width) * p.height; ++i)
    for (int c = 0; c < 3; ++c) p.rgb[i * 3 + c] = all[i * spec.nchannels + c];
  return p;
}

// The label of the eye image at x offset x0 (width w) of a packed image, read back with the font.
std::string readLabel(const Png& p, int x0, int w, size_t chars) {
  const AlignmentLabelLayout l = alignmentLabelLayout(w, p.height, chars);
  std::string out;
  for (size_t i = 0; i < chars; ++i) {
    std::array<uint8_t, 7> g{};
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 5; ++c) {
        const auto px = p.at(x0 + l.x + 6 * l.scale * int(i) + c * l.scale + l.scale / 2, l.y + r * l.scale + l.scale / 2);
        g[r] |= uint8_t(px == std::array<uint8_t, 3>{255, 255, 255}) << (4 - c);
      }
    char found = '#';
    for (char ch : std::string(ALIGN_FONT_CHARS))
      if (alignmentGlyph(ch) == g) found = ch;
    out += found;
  }
  return out;
}

std::optional<double> colourCentroidX(const Png& p, int x0, int x1, const AlignColour& colour) {
  double n = 0, sx = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (p.at(x, y) == colour) {
        n += 1;
        sx += x + 0.5;
      }
  if (n < 10) return std::nullopt;
  return sx / n;
}

// The last JSON object the command printed.
nlohmann::json lastJson(const std::string& output) {
  const size_t at = output.rfind("\n{\n");
  if (at == std::string::npos) throw std::runtime_error("no JSON in: " + output);
  return nlohmann::json::parse(output.substr(at + 1));
}

TEST(CliAlign, ScriptedKeysSwapTheEyesAndStepTheIpd) {
  const fs::path out = freshTempDir("align");
  const CommandResult r = runCavern("align --out " + out.string() + " --keys tab,plus,plus,p");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // One image per wall, eye and frame: frame 0, then one after each key.
  for (const char* o : {"front", "left", "right", "floor"})
    for (const char* e : {"left", "right"})
      for (int k = 0; k <= 4; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "%s_%s_%06d.png", o, e, k);
        EXPECT_TRUE(fs::exists(out / name)) << name;
      }
  // Printed twice (P, then on exit), the same values: cave4's 63 mm + 2 steps of 1 mm, eyes swapped.
  EXPECT_NE(r.output.find("\"ipd\": 0.065"), r.output.rfind("\"ipd\": 0.065")) << r.output;
  const nlohmann::json j = lastJson(r.output);
  EXPECT_DOUBLE_EQ(j["viewer"]["ipd"].get<double>(), 0.065);
  EXPECT_DOUBLE_EQ(j["viewer"]["eyes"]["left"][0].get<double>(), -0.0325);
  EXPECT_DOUBLE_EQ(j["viewer"]["eyes"]["right"][0].get<double>(), 0.0325);
  ASSERT_EQ(j["outputs"]["windows"].size(), 4u);
  EXPECT_EQ(j["outputs"]["windows"][0]["name"], "front");
  EXPECT_EQ(j["outputs"]["windows"][0]["swap_eyes"], true);

  // The images, as each eye's output receives them: frame 0 as configured, frame 4 swapped.
  auto img = [&](const char* eye, int k) {
    char name[64];
    std::snprintf(name, sizeof name, "front_%s_%06d.png", eye, k);
    return readPng(out / name);
  };
  const Png firstL = img("left", 0), firstR = img("right", 0), lastL = img("left", 4), lastR = img("right", 4);
  ASSERT_EQ(firstL.width, 1024);
  ASSERT_EQ(firstL.height, 768);
  EXPECT_EQ(readLabel(firstL, 0, 1024, 10), "FRONT LEFT");
  EXPECT_EQ(readLabel(firstR, 0, 1024, 11), "FRONT RIGHT");
  EXPECT_EQ(readLabel(lastL, 0, 1024, 11), "FRONT RIGHT");
  EXPECT_EQ(readLabel(lastR, 0, 1024, 10), "FRONT LEFT");
  // The probe rings (1 m along the gaze, the front wall 1.8 m from the eyes): each eye's ring is
  // 0.4 ipd from the wall's middle, on the other side; frame 0 at 63 mm, frame 4 at 65 mm.
  const double px = 1024 / 3.0;
  for (const auto& [leftEye, rightEye, ipd] : {std::tuple{&firstL, &firstR, 0.063}, std::tuple{&lastR, &lastL, 0.065}}) {
    const auto l = colourCentroidX(*leftEye, 0, 1024, ALIGN_LEFT_COLOUR);
    const auto rr = colourCentroidX(*rightEye, 0, 1024, ALIGN_RIGHT_COLOUR);
    ASSERT_TRUE(l && rr);
    EXPECT_NEAR(*l, 512 + 0.4 * ipd * px, 0.5) << ipd;
    EXPECT_NEAR(*rr, 512 - 0.4 * ipd * px, 0.5) << ipd;
  }
}

TEST(CliAlign, HmdPatternsGoThroughTheLensPreWarp) {
  const fs::path out = freshTempDir("align_hmd");
  const CommandResult r = runCavern("align --display " + sourcePath("display_configs/hmd_dk2.json") + " --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Png warped = readPng(out / "left_eye_left_000000.png"), plain = readPng(out / "left_eye_right_000000.png");
  ASSERT_EQ(warped.width, 960);
  ASSERT_EQ(warped.height, 1080);
  // The left eye's image of its panel is pre-warped: its corners look up outside the pattern and
  // are black; the right eye's (unwarped) view of the same wall keeps the yellow outline there.
  EXPECT_EQ(warped.at(2, 2), (std::array<uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(plain.at(0, 0), (std::array<uint8_t, 3>{ALIGN_BORDER_COLOUR[0], ALIGN_BORDER_COLOUR[1], ALIGN_BORDER_COLOUR[2]}));
  const nlohmann::json j = lastJson(r.output);
  EXPECT_DOUBLE_EQ(j["viewer"]["ipd"].get<double>(), 0.0635);
  EXPECT_FALSE(j.contains("outputs"));  // nothing swapped
}

TEST(CliAlign, BadKeysAndOptionsAreErrors) {
  const CommandResult a = runCavern("align --out " + freshTempDir("align_bad").string() + " --keys tab,jump");
  EXPECT_EQ(a.exitCode, 1);
  EXPECT_NE(a.output.find("unknown key 'jump'"), std::string::npos) << a.output;
  const CommandResult b = runCavern("align --out " + freshTempDir("align_bad2").string() + " --ipd-step 50");
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_NE(b.output.find("--ipd-step"), std::string::npos) << b.output;
  const CommandResult h = runCavern("align --help");
  EXPECT_EQ(h.exitCode, 0);
  EXPECT_NE(h.output.find("swap the eyes"), std::string::npos);
}

}  // namespace
}  // namespace cavern::e2e
