// End-to-end: `cavern record` from a live loopback DTrack stream sent by the test, then `cavern replay` of the file.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "E2eSupport.h"
#include "cavern/trackers/net/UdpSocket.h"

namespace cavern::e2e {
namespace {

namespace fs = std::filesystem;

constexpr double FRAME_PERIOD = 0.004;  // seconds between DTrack frames (the test's `ts` step)
constexpr double TS0 = 40000.0;         // `ts` of frame 0 (seconds since midnight)

// The pose the test sends in frame k: position in mm (3 decimals, as DTrack prints), a turn of
// 0.5 k degrees about +y (matrix with 6 decimals).
struct SentPose {
  double mm[3];
  double angleDeg;
};
SentPose sentPose(int k) {
  SentPose p;
  p.mm[0] = 100.0 + 1.5 * k;
  p.mm[1] = std::round((1700.0 + 10.0 * std::sin(0.1 * k)) * 1000.0) / 1000.0;
  p.mm[2] = -300.25;
  p.angleDeg = 0.5 * k;
  return p;
}
std::string packet(int k) {
  const SentPose p = sentPose(k);
  const double a = p.angleDeg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  char b[512];
  // Column-wise matrix of Ry(a): columns (c 0 -s), (0 1 0), (s 0 c).
  std::snprintf(b, sizeof b,
                "fr %d\r\nts %.6f\r\n6dcal 2\r\n"
                "6d 2 [0 1.000][%.3f %.3f %.3f][%.6f 0.000000 %.6f 0.000000 1.000000 0.000000 %.6f 0.000000 %.6f]"
                "[1 1.000][0 0 0][1 0 0 0 1 0 0 0 1]\r\n",
                k, TS0 + FRAME_PERIOD * k, p.mm[0], p.mm[1], p.mm[2], c, -s, s, c);
  return b;
}

// The recorded file, read with the test's own parser: rows of t,px,py,pz,qw,qx,qy,qz.
std::vector<std::vector<double>> readRows(const fs::path& file, std::string& header) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      header += line + "\n";
      continue;
    }
    if (line.rfind("t,", 0) == 0) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
    rows.push_back(v);
  }
  return rows;
}

TEST(RecordReplay, LiveDTrackStreamRecordsThePosesSentAndReplaysBitIdentically) {
  // A free UDP port on loopback (taken and released; the recorder binds it right after).
  uint16_t port = 0;
  {
    const UdpSocket probe = UdpSocket::bind("127.0.0.1", 0);
    port = probe.localPort();
  }
  const fs::path dir = freshTempDir("record_replay");
  const fs::path track = dir / "recorded.csv";
  std::atomic<bool> stop{false};
  std::thread sender([&] {
    const UdpSocket out = UdpSocket::sender();
    for (int k = 0; !stop.load() && k < 20000; ++k) {
      const std::string p = packet(k);
      out.sendTo("127.0.0.1", port, p.data(), p.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  const CommandResult rec = runCavern("record --tracker 'dtrack:" + std::to_string(port) + "?body=0' --samples 40 --out " +
                                      track.string());
  stop.store(true);
  sender.join();
  ASSERT_EQ(rec.exitCode, 0) << rec.output;
  EXPECT_NE(rec.output.find("40 samples"), std::string::npos) << rec.output;

  std::string header;
  const auto rows = readRows(track, header);
  ASSERT_EQ(rows.size(), 40u) << header;
  EXPECT_NE(header.find("# up: "), std::string::npos);
  // Times are the device clock (`ts`) relative to the first sample: multiples of the frame period.
  EXPECT_EQ(rows[0][0], 0.0);
  // Which frame the first row is: the one whose x matches (x = 100 + 1.5 k mm).
  const int k0 = static_cast<int>(std::lround((rows[0][1] * 1000.0 - 100.0) / 1.5));
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 8u);
    const double steps = r[0] / FRAME_PERIOD;
    const int k = k0 + static_cast<int>(std::lround(steps));
    EXPECT_NEAR(steps, std::round(steps), 1e-3) << r[0];
    const SentPose p = sentPose(k);
    EXPECT_NEAR(r[1], p.mm[0] / 1000.0, 1e-9) << k;
    EXPECT_NEAR(r[2], p.mm[1] / 1000.0, 1e-9) << k;
    EXPECT_NEAR(r[3], p.mm[2] / 1000.0, 1e-9) << k;
    // Quaternion of a turn a about +y: (cos a/2, 0, sin a/2, 0), up to sign.
    const double h = p.angleDeg * M_PI / 360.0;
    const double sign = r[4] * std::cos(h) + r[6] * std::sin(h) < 0 ? -1.0 : 1.0;  // q and -q: one rotation
    EXPECT_NEAR(sign * r[4], std::cos(h), 2e-6) << k;
    EXPECT_NEAR(sign * r[5], 0.0, 2e-6) << k;
    EXPECT_NEAR(sign * r[6], std::sin(h), 2e-6) << k;
    EXPECT_NEAR(sign * r[7], 0.0, 2e-6) << k;
  }

  // Replay the recording twice: every image bit-identical.
  const fs::path a = dir / "a", b = dir / "b";
  const std::string common = "replay --track " + track.string() + " --frames 3 --images all --quiet --out ";
  const CommandResult ra = runCavern(common + a.string());
  ASSERT_EQ(ra.exitCode, 0) << ra.output;
  const CommandResult rb = runCavern(common + b.string());
  ASSERT_EQ(rb.exitCode, 0) << rb.output;
  int compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    if (e.path().extension() != ".png") continue;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(fs::is_regular_file(b / name)) << name;
    EXPECT_EQ(readFile(e.path()), readFile(b / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 3 * 2);  // 3 frames x at least one wall's two eyes
  fs::remove_all(dir);
}

TEST(RecordReplay, RecordWithoutAStreamFailsWithWhatItSaw) {
  const fs::path dir = freshTempDir("record_nothing");
  const CommandResult r = runCavern("record --tracker dtrack:0 --wait 0.2 --out " + (dir / "x.csv").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("no sample"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
  EXPECT_NE(runCavern("record --out x.csv").exitCode, 0);
  EXPECT_NE(runCavern("record --tracker bogus:1 --out x.csv").output.find("bogus"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cavern::e2e
