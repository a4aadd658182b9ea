// End-to-end tests of `cavern run` headless on the shipped CAVE: frames.csv, summary.json and frame_times.png are written and agree.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    size_t start = 0;
    for (size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') {
        cells.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    rows.push_back(cells);
  }
  return rows;
}

TEST(CliRun, HeadlessRunWritesSummaryFramesAndPlot) {
  const fs::path out = freshTempDir("run_headless");
  const CommandResult r = runCavern("run --frames 5 --headless --quiet --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;

  const auto rows = readCsv(out / "frames.csv");
  ASSERT_EQ(rows.size(), 6u) << "a header and one row per frame";
  const std::vector<std::string>& head = rows[0];
  ASSERT_GE(head.size(), 6u + 8u);
  EXPECT_EQ(head[0], "frame");
  EXPECT_EQ(head[3], "pose");
  EXPECT_EQ(head[4], "pose_age_ms");
  EXPECT_EQ(head[6], "front_left_ms");
  EXPECT_EQ(head[13], "floor_right_ms");
  auto column = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return static_cast<size_t>(it - head.begin());
  };
  const size_t missed = column("missed"), reused = column("reused"), total = column("total_ms");
  const size_t render = column("render_ms"), present = column("present_ms");
  int missedCount = 0, reusedCount = 0;
  double prevDisplay = -1;
  for (size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), head.size()) << k;
    EXPECT_EQ(std::stol(rows[k][0]), static_cast<long>(k - 1));
    EXPECT_EQ(rows[k][3], "fresh") << "the simulated head always has a pose";
    const double display = std::stod(rows[k][1]);
    EXPECT_GT(display, prevDisplay) << "display times increase";
    prevDisplay = display;
    EXPECT_NEAR(std::stod(rows[k][total]), std::stod(rows[k][render]) + std::stod(rows[k][present]), 2e-4);
    missedCount += std::stoi(rows[k][missed]);
    reusedCount += std::stoi(rows[k][reused]);
  }
  // No input moves the simulated head: the frame is rendered at least once and re-presented
  // unless the quality changed in between.
  EXPECT_EQ(rows[1][reused], "0");

  const auto s = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(s.at("frames"), 5);
  EXPECT_EQ(s.at("walls"), 4);
  EXPECT_EQ(s.at("eyes"), 2);
  EXPECT_NEAR(s.at("budget_ms").get<double>(), 1000.0 / 90.0, 1e-9);
  EXPECT_EQ(s.at("frames_missed").get<int>(), missedCount);
  EXPECT_EQ(s.at("frames_reused").get<int>(), reusedCount);
  const auto& ms = s.at("frame_ms");
  EXPECT_LE(ms.at("p50").get<double>(), ms.at("p99").get<double>());
  EXPECT_LE(ms.at("p99").get<double>(), ms.at("max").get<double>());
  EXPECT_EQ(s.at("poses").at("fresh"), 5);
  EXPECT_TRUE(s.at("degradation").at("enabled").get<bool>());
  uint64_t atLevels = 0;
  for (const auto& l : s.at("degradation").at("levels")) atLevels += l.at("frames").get<uint64_t>();
  EXPECT_EQ(atLevels, 5u) << "every frame is at one quality level";
  EXPECT_EQ(s.at("pose_source"), "simulated head (keyboard and mouse)");

  auto png = OIIO::ImageInput::open((out / "frame_times.png").string());
  ASSERT_TRUE(png) << "frame_times.png";
  EXPECT_EQ(png->spec().width, 960);
  EXPECT_EQ(png->spec().height, 600);
  png->close();
  fs::remove_all(out);
}

TEST(CliRun, ARecordedTrackerDrivesTheHeadAndEveryFrameRenders) {
  const fs::path out = freshTempDir("run_replay_tracker");
  const CommandResult r = runCavern("run --frames 4 --headless --quiet --no-degrade --tracker replay:" +
                                    sourcePath("trackers/data/default_track.csv") + " --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto s = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(s.at("frames"), 4);
  EXPECT_EQ(s.at("frames_reused"), 0) << "the track moves the head every frame";
  EXPECT_FALSE(s.at("degradation").at("enabled").get<bool>());
  EXPECT_EQ(s.at("degradation").at("levels").size(), 1u);
  EXPECT_NE(s.at("pose_source").get<std::string>().find("default_track.csv"), std::string::npos);
  fs::remove_all(out);
}

TEST(CliRun, BadArgumentsFailWithAdvice) {
  const CommandResult zero = runCavern("run --frames 0 --headless");
  EXPECT_NE(zero.exitCode, 0);
  EXPECT_NE(zero.output.find("--frames must be at least 1"), std::string::npos) << zero.output;
  EXPECT_NE(runCavern("run --frames 3 --seconds 1 --headless").exitCode, 0);
}

TEST(CliRun, ABadTrackerSpecFailsAndHelpListsTheOptions) {
  const CommandResult bad = runCavern("run --headless --frames 1 --tracker nonsense:1");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("nonsense"), std::string::npos) << bad.output;
  const CommandResult help = runCavern("run --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("--tracker SPEC"), std::string::npos);
}

}  // namespace
}  // namespace cavern::e2e
