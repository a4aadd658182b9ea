// End-to-end: F2 in `cavern run` swaps the scene for the alignment patterns and back.
#include <gtest/gtest.h>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

TEST(RunAlignKey, F2ShowsTheAlignmentPatternsUntilPressedAgain) {
  const auto plain = freshTempDir("run_align_plain"), toggled = freshTempDir("run_align_toggled");
  const std::string common = "run --headless --frames 4 --save-frames --quiet --no-degrade --out ";
  ASSERT_EQ(runCavern(common + plain.string()).exitCode, 0);
  // F2 pressed during frame 0 (patterns from frame 1 on) and again during frame 2 (scene from frame 3).
  const CommandResult r = runCavern(common + toggled.string() + " --keys F2:0,F2:2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto frame = [](const std::filesystem::path& dir, int k) {
    return readFile(dir / "frames" / ("front_00000" + std::to_string(k) + ".png"));
  };
  EXPECT_EQ(frame(plain, 0), frame(toggled, 0));
  EXPECT_NE(frame(plain, 1), frame(toggled, 1));
  EXPECT_NE(frame(plain, 2), frame(toggled, 2));
  EXPECT_EQ(frame(plain, 3), frame(toggled, 3));
}

}  // namespace
}  // namespace cavern::e2e

namespace cavern::e2e {
namespace {

// P steps every output's packing: mono -> left -> right. The right eye's image differs
// from the mono one (the eyes are 63 mm apart); F3 swaps the eyes back to the left eye's image.
TEST(RunPackingKeys, PCyclesThePackingAndF3SwapsTheEyes) {
  const auto plain = freshTempDir("run_packing_plain"), cycled = freshTempDir("run_packing_cycled");
  const std::string common = "run --headless --frames 4 --save-frames --quiet --no-degrade --out ";
  ASSERT_EQ(runCavern(common + plain.string()).exitCode, 0);
  const CommandResult r = runCavern(common + cycled.string() + " --keys P:0,P:1,F3:2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("packing: right"), std::string::npos) << r.output;
  auto frame = [](const std::filesystem::path& dir, int k) {
    return readFile(dir / "frames" / ("front_00000" + std::to_string(k) + ".png"));
  };
  EXPECT_EQ(frame(plain, 0), frame(cycled, 0));
  EXPECT_NE(frame(plain, 2), frame(cycled, 2));  // right only
  EXPECT_NE(frame(cycled, 2), frame(cycled, 3));  // right only with the eyes swapped: the left eye
}

}  // namespace
}  // namespace cavern::e2e
