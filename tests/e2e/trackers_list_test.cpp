// End-to-end: `cavern trackers list` on this machine (no HID/USB devices: exits 0 and says none were found).
#include <gtest/gtest.h>

#include <filesystem>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

bool anyHidrawNode() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev", ec))
    if (e.path().filename().string().rfind("hidraw", 0) == 0) return true;
  return false;
}

TEST(CliTrackers, ListExitsZeroAndSaysNoneWereFound) {
  const CommandResult r = runCavern("trackers list");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  if (!anyHidrawNode() && !std::filesystem::exists("/dev/bus/usb")) {
    // Nothing to find here: the sentence, with what was searched.
    EXPECT_NE(r.output.find("No tracker devices found"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("0 HID interfaces"), std::string::npos) << r.output;
  } else {
    EXPECT_TRUE(r.output.find("No tracker devices found") != std::string::npos ||
                r.output.find("driver") != std::string::npos)
        << r.output;
  }
  const CommandResult all = runCavern("trackers list --all");
  EXPECT_EQ(all.exitCode, 0) << all.output;
}

TEST(CliTrackers, HelpAndErrors) {
  const CommandResult help = runCavern("trackers --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("android-head-tracker"), std::string::npos) << help.output;
  const CommandResult bad = runCavern("trackers frobnicate");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("unknown subcommand"), std::string::npos) << bad.output;
  const CommandResult badSel = runCavern("trackers watch nonsense");
  EXPECT_EQ(badSel.exitCode, 1);
  EXPECT_NE(badSel.output.find("path:/dev/hidrawN"), std::string::npos) << badSel.output;
  const CommandResult missing = runCavern("trackers watch path:/dev/hidraw-none --seconds 0.1");
  EXPECT_EQ(missing.exitCode, 1) << missing.output;
}

}  // namespace
}  // namespace cavern::e2e
