// Tests of the DTrack ASCII decoder on the documented example packet, each line type, truncations and garbage.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "CollectingSink.h"
#include "cavern/trackers/net/DTrackDecoder.h"

namespace cavern {
namespace {

// The example from ../shared/reference/trackers.md section 5 (body 0, +5 degrees about Y).
const std::string EXAMPLE =
    "fr 21753\r\n"
    "ts 39596.024831\r\n"
    "6dcal 1\r\n"
    "6d 1 [0 1.000][326.848 -187.216 1152.596][0.996 0.000 -0.087 0.000 1.000 0.000 0.087 0.000 0.996]\r\n";

TEST(DTrackDecoder, DocumentedExampleDecodesToBodyZeroRotatedFiveDegreesAboutY) {
  test::CollectingSink sink;
  ASSERT_EQ(decodeDTrackPacket(EXAMPLE, 100.0, std::nullopt, sink), 1);
  const auto ms = sink.measurements();
  ASSERT_EQ(ms.size(), 1u);
  const TrackerMeasurement& m = ms[0];
  EXPECT_EQ(m.body, 0u);
  EXPECT_TRUE(m.hasPosition);
  EXPECT_TRUE(m.hasOrientation);
  EXPECT_NEAR(m.trackerFromSensor.position.x, 0.326848, 1e-12);
  EXPECT_NEAR(m.trackerFromSensor.position.y, -0.187216, 1e-12);
  EXPECT_NEAR(m.trackerFromSensor.position.z, 1.152596, 1e-12);
  // Independent: a +5 degree turn about +y maps x to (cos 5, 0, -sin 5) and z to (sin 5, 0, cos 5).
  const double a = 5.0 * M_PI / 180.0;
  const Vec3d x = m.trackerFromSensor.orientation * Vec3d(1, 0, 0);
  const Vec3d z = m.trackerFromSensor.orientation * Vec3d(0, 0, 1);
  EXPECT_NEAR(x.x, std::cos(a), 2e-3);
  EXPECT_NEAR(x.z, -std::sin(a), 2e-3);
  EXPECT_NEAR(z.x, std::sin(a), 2e-3);
  EXPECT_NEAR(z.z, std::cos(a), 2e-3);
  // Rotation angle: 2 acos(w) = 5 degrees (the matrix has 3 decimals: 0.087 = sin 4.99 degrees).
  EXPECT_NEAR(2.0 * std::acos(std::fabs(m.trackerFromSensor.orientation.w)) * 180.0 / M_PI, 5.0, 0.05);
  EXPECT_NEAR(m.deviceTime, 39596.024831, 1e-9);
  EXPECT_TRUE(std::isnan(m.latency));
  EXPECT_EQ(m.hostTime, 100.0);
  EXPECT_EQ(m.arrivalTime, 100.0);
  EXPECT_TRUE(sink.rejects().empty());
}

TEST(DTrackDecoder, Ts2GivesUnixTimeAndLatencyAndHostTimeBeforeArrival) {
  test::CollectingSink sink;
  const std::string p = "fr 5\nts2 1700000000 250000 12000\n"
                        "6d 1 [3 0.9][0 0 1000][1 0 0 0 1 0 0 0 1]\n";
  ASSERT_EQ(decodeDTrackPacket(p, 50.0, std::nullopt, sink), 1);
  const TrackerMeasurement m = sink.measurements().at(0);
  EXPECT_EQ(m.body, 3u);
  EXPECT_NEAR(m.deviceTime, 1700000000.25, 1e-6);
  EXPECT_NEAR(m.latency, 0.012, 1e-15);
  EXPECT_NEAR(m.hostTime, 50.0 - 0.012, 1e-12);
  EXPECT_NEAR(m.trackerFromSensor.position.z, 1.0, 1e-15);
  EXPECT_NEAR(m.trackerFromSensor.orientation.w, 1.0, 1e-15);
}

TEST(DTrackDecoder, BodySelectionAndUntrackedBodies) {
  const std::string p = "fr 1\n6d 3 [0 1.0][1 2 3][1 0 0 0 1 0 0 0 1][1 -1][0 0 0][1 0 0 0 1 0 0 0 1]"
                        "[2 0.5][4 5 6][1 0 0 0 1 0 0 0 1]\n";
  test::CollectingSink all, two, one;
  EXPECT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, all), 2);  // body 1 has quality -1: not tracked
  EXPECT_EQ(all.measurements().at(1).body, 2u);
  EXPECT_EQ(decodeDTrackPacket(p, 1.0, 2u, two), 1);
  EXPECT_NEAR(two.measurements().at(0).trackerFromSensor.position.x, 0.004, 1e-15);
  EXPECT_EQ(decodeDTrackPacket(p, 1.0, 1u, one), 0);
  EXPECT_TRUE(one.rejects().empty());
}

TEST(DTrackDecoder, DTrack1SixValueBlockAndExtraValuesAreIgnored) {
  test::CollectingSink sink;
  const std::string p = "fr 1\n6d 1 [0 1.0 7 8][10 20 30 0 0 0][1 0 0 0 1 0 0 0 1 5]\n";
  ASSERT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, sink), 1);
  EXPECT_NEAR(sink.measurements()[0].trackerFromSensor.position.y, 0.02, 1e-15);
}

TEST(DTrackDecoder, OldFlystickButtonsAndHat) {
  test::CollectingSink sink;
  // bt = 0x21: button 0 and hat bit 0x20 (joystick x = -1).
  const std::string p = "fr 2\n6df 1 [0 1.000 33][100 200 300][1 0 0 0 1 0 0 0 1]\n";
  ASSERT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, sink), 1);
  const TrackerMeasurement m = sink.measurements()[0];
  EXPECT_EQ(m.body, DTRACK_FLYSTICK_BODY + 0);
  EXPECT_EQ(m.buttons, 33u);
  ASSERT_EQ(m.axisCount, 2);
  EXPECT_EQ(m.axes[0], -1.0f);
  EXPECT_EQ(m.axes[1], 0.0f);
}

TEST(DTrackDecoder, NewFlystickButtonsAndControllers) {
  test::CollectingSink sink;
  // 6df2 <ndef> <n> [id qu nbt nct][loc][rot][buttons controllers]: 6 buttons (0b100101), 2 controllers.
  const std::string p = "fr 3\n6df2 2 1 [0 0.8 6 2][-10 20 1500][0 -1 0 1 0 0 0 0 1][37 0.5 -0.25]\n";
  ASSERT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, sink), 1);
  const TrackerMeasurement m = sink.measurements()[0];
  EXPECT_EQ(m.body, DTRACK_FLYSTICK_BODY);
  EXPECT_EQ(m.buttons, 37u);
  ASSERT_EQ(m.axisCount, 2);
  EXPECT_FLOAT_EQ(m.axes[0], 0.5f);
  EXPECT_FLOAT_EQ(m.axes[1], -0.25f);
  // Column-wise matrix: column 0 = (0, -1, 0), so sensor x maps to tracker -y (a -90 degree turn about z).
  const Vec3d x = m.trackerFromSensor.orientation * Vec3d(1, 0, 0);
  EXPECT_NEAR(x.y, -1.0, 1e-12);
  EXPECT_NEAR(m.trackerFromSensor.position.z, 1.5, 1e-15);
}

TEST(DTrackDecoder, SingleMarkersArePositionOnly) {
  test::CollectingSink sink;
  const std::string p = "fr 4\n3d 2 [7 1.0][1 2 3][8 1.0][4 5 6]\n";
  ASSERT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, sink), 2);
  const TrackerMeasurement m = sink.measurements()[1];
  EXPECT_EQ(m.body, DTRACK_MARKER_BODY + 8);
  EXPECT_TRUE(m.hasPosition);
  EXPECT_FALSE(m.hasOrientation);
  EXPECT_NEAR(m.trackerFromSensor.position.z, 0.006, 1e-15);
}

TEST(DTrackDecoder, EveryTruncationOfTheExampleIsRejectedOrDecodesFinitely) {
  for (std::size_t n = 0; n < EXAMPLE.size(); ++n) {
    test::CollectingSink sink;
    const int r = decodeDTrackPacket(std::string_view(EXAMPLE).substr(0, n), 1.0, std::nullopt, sink);
    if (r < 0) {
      EXPECT_EQ(sink.rejects().size(), 1u) << n;
      EXPECT_TRUE(sink.measurements().empty()) << n;
    }
    for (const auto& m : sink.measurements()) {
      EXPECT_TRUE(std::isfinite(m.trackerFromSensor.position.x) && std::isfinite(m.trackerFromSensor.orientation.w));
    }
  }
  // A cut inside the 6d line is always a rejection, never a body.
  const std::size_t sixD = EXAMPLE.find("6d 1");
  for (std::size_t n = sixD + 4; n < EXAMPLE.size() - 3; ++n) {
    test::CollectingSink sink;
    EXPECT_EQ(decodeDTrackPacket(std::string_view(EXAMPLE).substr(0, n), 1.0, std::nullopt, sink), -1) << n;
  }
}

TEST(DTrackDecoder, GarbageIsRejectedWithAReason) {
  const char* bad[] = {
      "",                                                                // nothing
      "hello world\n",                                                   // no DTrack line
      "fr x\n",                                                          // bad counter
      "fr 1\n6d 1 [0 1.0][nan 0 0][1 0 0 0 1 0 0 0 1]\n",                // NaN position
      "fr 1\n6d 1 [0 1.0][inf 0 0][1 0 0 0 1 0 0 0 1]\n",                // infinite position
      "fr 1\n6d 1 [0 1.0][0 0 0][2 0 0 0 2 0 0 0 2]\n",                  // scaled matrix
      "fr 1\n6d 1 [0 1.0][0 0 0][-1 0 0 0 1 0 0 0 1]\n",                 // reflection
      "fr 1\n6d 1 [0 1.0][0 0 0][0 0 0 0 0 0 0 0 0]\n",                  // zero matrix
      "fr 1\n6d 2 [0 1.0][0 0 0][1 0 0 0 1 0 0 0 1]\n",                  // count says 2, one body
      "fr 1\n6d 1 [-1 1.0][0 0 0][1 0 0 0 1 0 0 0 1]\n",                 // negative id
      "fr 1\n6d 1 [0 1.0][0 0 0][1 0 0 0 1 0 0 0 1\n",                   // unclosed block
      "fr 1\n6df2 1 1 [0 1 99 0][0 0 0][1 0 0 0 1 0 0 0 1][]\n",         // 99 buttons
      "fr 1\n6df2 1 1 [0 1 2 2][0 0 0][1 0 0 0 1 0 0 0 1][1 0.5]\n",     // one controller missing
      "fr 1\nts2 1 2000000 0\n",                                         // usec out of range
      "fr 1\n6d 1 [0 1.0][1e300 0 0][1 0 0 0 1 0 0 0 1]\n",              // absurd position
  };
  for (const char* p : bad) {
    test::CollectingSink sink;
    EXPECT_EQ(decodeDTrackPacket(p, 1.0, std::nullopt, sink), -1) << p;
    ASSERT_EQ(sink.rejects().size(), 1u) << p;
    EXPECT_EQ(sink.rejects()[0].rfind("dtrack:", 0), 0u);
    EXPECT_TRUE(sink.measurements().empty()) << p;
  }
  const std::string binary("fr 1\n\0\x01\x02", 8);
  test::CollectingSink sink;
  EXPECT_EQ(decodeDTrackPacket(binary, 1.0, std::nullopt, sink), -1);
}

TEST(DTrackDecoder, UnknownLinesAreIgnored) {
  test::CollectingSink sink;
  EXPECT_EQ(decodeDTrackPacket("fr 9\ngl 0\n6dj 0 0\nxyz 1 2 3\n", 1.0, std::nullopt, sink), 0);
  EXPECT_TRUE(sink.rejects().empty());
}

}  // namespace
}  // namespace cavern
