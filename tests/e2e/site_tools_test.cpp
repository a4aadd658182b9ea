// End-to-end tests of `cavern import` and `cavern check-display` on the shipped configs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "E2eSupport.h"
#include "cavern/display/DisplayImport.h"

namespace cavern::e2e {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(sourcePath(dir)))
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CliImport, EverySiteFileConvertsToCavernJsonThatReadsBackToTheSameWalls) {
  const fs::path out = freshTempDir("import");
  const auto sites = filesIn("display_configs/sites");
  ASSERT_EQ(sites.size(), 7u);
  for (const fs::path& site : sites) {
    SCOPED_TRACE(site.string());
    const fs::path json = out / (site.filename().string() + ".json");
    const CommandResult r = runCavern("import " + site.string() + " -o " + json.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const DisplayConfig direct = importDisplayConfig(site);
    const DisplayConfig back = loadDisplayConfig(json);
    EXPECT_EQ(back.up, direct.up);
    ASSERT_EQ(back.walls.size(), direct.walls.size());
    for (size_t w = 0; w < back.walls.size(); ++w) {
      EXPECT_EQ(back.walls[w].name, direct.walls[w].name);
      EXPECT_EQ(back.walls[w].pixelWidth, direct.walls[w].pixelWidth);
      EXPECT_LT(glm::length(back.walls[w].screen.lowerLeft - direct.walls[w].screen.lowerLeft), 1e-12);
      EXPECT_LT(glm::length(back.walls[w].screen.upperLeft - direct.walls[w].screen.upperLeft), 1e-12);
    }
    // --display takes the site file directly, with the same projection as its cavern JSON.
    const CommandResult a = runCavern("frustum --json --display " + site.string());
    const CommandResult b = runCavern("frustum --json --display " + json.string());
    ASSERT_EQ(a.exitCode, 0) << a.output;
    EXPECT_EQ(a.output, b.output);
  }
  fs::remove_all(out);
}

TEST(CliImport, MalformedFileAndBadOptionsFailWithAMessage) {
  const fs::path out = freshTempDir("import_bad");
  const fs::path bad = out / "broken.jconf";
  {
    std::ofstream f(bad);
    f << "<?xml version=\"1.0\"?>\n<configuration>\n  <elements>\n    <surface_viewport name=\"x\">\n";
  }
  const CommandResult r = runCavern("import " + bad.string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("broken.jconf"), std::string::npos) << r.output;
  EXPECT_NE(runCavern("import " + sourcePath("display_configs/sites/cave4.cfg") + " --units furlongs").exitCode, 0);
  EXPECT_NE(runCavern("import").exitCode, 0);
  fs::remove_all(out);
}

TEST(CliCheckDisplay, PrintsAndDrawsEveryShippedConfig) {
  const fs::path out = freshTempDir("check_display");
  for (const fs::path& cfg : filesIn("display_configs")) {
    if (cfg.extension() != ".json") continue;
    SCOPED_TRACE(cfg.string());
    const DisplayConfig c = loadDisplayConfig(cfg);
    const fs::path png = out / (c.name + ".png");
    const CommandResult r = runCavern("check-display " + cfg.string() + " --out " + png.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const WallConfig& w : c.walls) EXPECT_NE(r.output.find(w.name), std::string::npos) << w.name;
    EXPECT_NE(r.output.find("wrote"), std::string::npos);
    EXPECT_GT(fs::file_size(png), 10000u);
  }
  // Default output name: <config name>_layout.png in the current directory.
  const std::string cmd = "cd " + out.string() + " && " + CAVERN_CLI + " check-display " +
                          sourcePath("display_configs/cave4.json") + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::is_regular_file(out / "cave4_layout.png"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace cavern::e2e
