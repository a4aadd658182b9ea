// End-to-end tests of the application demos (public API only): they run headless, animate, replay their navigation bit for bit.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

CommandResult runDemo(const std::string& name, const std::string& args) {
  const std::string cmd = std::string(CAVERN_DEMO_DIR) + "/demo_" + name + " " + args + " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string frameFile(const std::filesystem::path& out, const std::string& output, int frame) {
  char b[32];
  std::snprintf(b, sizeof b, "_%06d.png", frame);
  return readFile(out / "frames" / (output + b));
}

const std::string HEADLESS = " --headless --frame-clock --save-frames";

TEST(AppDemos, CaveAnimationAnimatesAndIsDeterministic) {
  const auto a = freshTempDir("demo_cave_a"), b = freshTempDir("demo_cave_b");
  const CommandResult ra = runDemo("cave_animation", "--frames 3" + HEADLESS + " --out " + a.string());
  ASSERT_EQ(ra.exitCode, 0) << ra.output;
  EXPECT_NE(ra.output.find("cave animation: 8 cubes"), std::string::npos) << ra.output;
  const CommandResult rb = runDemo("cave_animation", "--frames 3" + HEADLESS + " --out " + b.string());
  ASSERT_EQ(rb.exitCode, 0) << rb.output;
  for (const char* wall : {"front", "left", "right", "floor"})
    for (int k = 0; k < 3; ++k) EXPECT_EQ(frameFile(a, wall, k), frameFile(b, wall, k)) << wall << " frame " << k;
  // The cubes orbit in front of the front wall: its image changes from frame to frame although
  // the head does not move.
  EXPECT_NE(frameFile(a, "front", 0), frameFile(a, "front", 2));
  for (const char* f : {"frames.csv", "summary.json", "frame_times.png", "navigation.csv"})
    EXPECT_TRUE(std::filesystem::exists(a / f)) << f;
}

TEST(AppDemos, NavigationIsRecordedAndReplaysBitForBit) {
  const auto still = freshTempDir("demo_nav_still"), moved = freshTempDir("demo_nav_moved"),
             replayed = freshTempDir("demo_nav_replayed");
  // I held for frames 0..3: fly forward at 1.5 m/s (1/90 s per frame on the frame clock).
  ASSERT_EQ(runDemo("cave_animation", "--frames 4" + HEADLESS + " --out " + still.string()).exitCode, 0);
  const CommandResult m = runDemo("cave_animation", "--frames 4 --keys I:0-3" + HEADLESS + " --out " + moved.string());
  ASSERT_EQ(m.exitCode, 0) << m.output;
  // navigation.csv: frame 0 has no time step yet; frames 1..3 each move the scene 1.5/90 m
  // towards the viewer (the head looks along -z in cave4's default pose).
  std::ifstream nav(moved / "navigation.csv");
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(nav, line))
    if (!line.empty() && line[0] != '#' && line.rfind("frame", 0) != 0) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  double tz[4];
  for (int k = 0; k < 4; ++k) {
    std::stringstream s(rows[k]);
    std::string c;
    for (int i = 0; i < 4; ++i) std::getline(s, c, ',');
    tz[k] = std::stod(c);
  }
  EXPECT_EQ(tz[0], 0.0);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(tz[k] - tz[k - 1], 1.5 / 90.0, 1e-9) << k;
  EXPECT_NE(frameFile(still, "front", 3), frameFile(moved, "front", 3));
  // Replaying the recorded navigation without any input gives the navigated frames exactly.
  const CommandResult r = runDemo("cave_animation", "--frames 4 --navigation " + (moved / "navigation.csv").string() +
                                                       HEADLESS + " --out " + replayed.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (int k = 0; k < 4; ++k)
    for (const char* wall : {"front", "floor"}) EXPECT_EQ(frameFile(moved, wall, k), frameFile(replayed, wall, k)) << k;
}

TEST(AppDemos, FishTankViewerRunsHeadless) {
  const auto out = freshTempDir("demo_fishtank");
  const CommandResult r = runDemo("fishtank_viewer", "--frames 2" + HEADLESS + " --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("fish-tank viewer: the wand was on the scene in"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  const CommandResult bad = runDemo("fishtank_viewer", "--keys Z:0");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("unknown key \"Z\""), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace cavern::e2e
