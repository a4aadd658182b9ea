// Tests `cavern run` in real windows (an X server, e.g. Xvfb, reachable via DISPLAY): it opens a window per output, renders the shipped CAVE with the simulated head and exits 0.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cavern {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exitCode = -1;
  std::string output;
};

Result runCli(const std::string& args) {
  Result r;
  FILE* p = popen((std::string(CAVERN_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(RunWindow, OpensWindowsRendersThreeFramesAndExits) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "DISPLAY is not set: the window tests need an X server (scripts/test.sh starts Xvfb)";
  const fs::path out = fs::temp_directory_path() / ("cavern_run_window_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Result r = runCli("run --frames 3 --quiet --overlay --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("running headless"), std::string::npos) << r.output;
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in) << "summary.json";
  std::stringstream s;
  s << in.rdbuf();
  const std::string summary = s.str();
  EXPECT_NE(summary.find("\"frames\": 3"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("images (in memory)"), std::string::npos) << "a window presenter, not the image one";
  EXPECT_TRUE(fs::is_regular_file(out / "frames.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "frame_times.png"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace cavern
