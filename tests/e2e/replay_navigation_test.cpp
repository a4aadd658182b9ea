// End-to-end: `cavern replay --navigation FILE` moves the scene per frame as the navigation track says, and only then.
#include <gtest/gtest.h>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

TEST(ReplayNavigation, TheSceneMovesWhereTheTrackSaysAndNowhereElse) {
  const auto plain = freshTempDir("replay_nav_plain"), moved = freshTempDir("replay_nav_moved");
  const std::string common = "replay --frames 3 --images all --threads 1 --quiet --out ";
  ASSERT_EQ(runCavern(common + plain.string()).exitCode, 0);
  const CommandResult r =
      runCavern(common + moved.string() + " --navigation " + sourcePath("tests/data/tracks/navigation_small.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // Frame 0's transform is the identity: the images are the plain replay's, bit for bit. Frames 1
  // and 2 move (and turn and shrink) the scene: every wall's image changes.
  for (const char* view : {"front_left", "left_right", "floor_left"}) {
    EXPECT_EQ(readFile(plain / ("frame_00000_" + std::string(view) + ".png")),
              readFile(moved / ("frame_00000_" + std::string(view) + ".png")));
    for (const char* k : {"00001", "00002"})
      EXPECT_NE(readFile(plain / ("frame_" + std::string(k) + "_" + view + ".png")),
                readFile(moved / ("frame_" + std::string(k) + "_" + view + ".png")))
          << k << " " << view;
  }
  const CommandResult bad = runCavern(common + moved.string() + " --navigation " + sourcePath("tests/data/tracks/valid_small.csv"));
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("valid_small.csv:"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace cavern::e2e
