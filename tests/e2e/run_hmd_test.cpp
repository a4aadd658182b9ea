// End-to-end: `cavern run` on the shipped DK2 config pre-warps each eye for its lens before presenting it.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

struct Rgb8 {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;
  const unsigned char* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

Rgb8 readPng(const std::filesystem::path& file) {
  Rgb8 img;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return img;
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width, img.height = spec.height, img.channels = spec.nchannels;
  img.pixels.resize(size_t(img.width) * img.height * img.channels);
  in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.pixels.data());
  return img;
}

bool black(const unsigned char* p) { return p[0] == 0 && p[1] == 0 && p[2] == 0; }

TEST(RunHmd, EachEyeIsPreWarpedForItsLens) {
  const auto out = freshTempDir("run_hmd");
  const CommandResult r = runCavern("run --display " + sourcePath("display_configs/hmd_dk2.json") +
                                    " --headless --frames 1 --save-frames --quiet --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Rgb8 left = readPng(out / "frames" / "left_eye_000000.png");
  ASSERT_GT(left.width, 0) << r.output;
  // The panel's corners lie beyond what the lens shows (their lookup falls outside the rendered
  // image, or past the polynomial's monotonic radius): black after the warp. Unwarped, they would
  // show the scene's background, which is not black.
  for (const auto& [x, y] : {std::pair{0, 0}, {left.width - 1, 0}, {0, left.height - 1}, {left.width - 1, left.height - 1}})
    EXPECT_TRUE(black(left.at(x, y))) << "corner " << x << "," << y;
  int lit = 0;
  for (int y = left.height / 4; y < 3 * left.height / 4; y += 8)
    for (int x = left.width / 4; x < 3 * left.width / 4; x += 8) lit += !black(left.at(x, y));
  EXPECT_GT(lit, 100);  // the middle of the panel shows the scene
}

}  // namespace
}  // namespace cavern::e2e
