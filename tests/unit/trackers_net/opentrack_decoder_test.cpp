// Tests of the opentrack UDP decoder on the documented example bytes, its axes and units, and bad sizes and values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "CollectingSink.h"
#include "cavern/trackers/net/OpenTrackDecoder.h"

namespace cavern {
namespace {

// The example from trackers.md section 5: (1.5, -2, 10, 30, -5, 0), written out byte by byte.
const uint8_t EXAMPLE[48] = {
    0, 0, 0, 0, 0, 0, 0xf8, 0x3f,  // 1.5
    0, 0, 0, 0, 0, 0, 0x00, 0xc0,  // -2
    0, 0, 0, 0, 0, 0, 0x24, 0x40,  // 10
    0, 0, 0, 0, 0, 0, 0x3e, 0x40,  // 30
    0, 0, 0, 0, 0, 0, 0x14, 0xc0,  // -5
    0, 0, 0, 0, 0, 0, 0x00, 0x00,  // 0
};

std::vector<uint8_t> packet(const double v[6]) {
  std::vector<uint8_t> b(48);
  for (int i = 0; i < 6; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &v[i], 8);
    for (int k = 0; k < 8; ++k) b[8 * i + k] = static_cast<uint8_t>(bits >> (8 * k));  // little-endian
  }
  return b;
}

TEST(OpenTrackDecoder, DocumentedExampleGivesCentimetresAndDegrees) {
  test::CollectingSink sink;
  ASSERT_TRUE(decodeOpenTrackDatagram(EXAMPLE, sizeof EXAMPLE, 7.0, sink));
  const TrackerMeasurement m = sink.measurements().at(0);
  EXPECT_EQ(m.body, 0u);
  EXPECT_DOUBLE_EQ(m.trackerFromSensor.position.x, 0.015);
  EXPECT_DOUBLE_EQ(m.trackerFromSensor.position.y, -0.02);
  EXPECT_DOUBLE_EQ(m.trackerFromSensor.position.z, 0.1);
  EXPECT_EQ(m.hostTime, 7.0);
  EXPECT_TRUE(std::isnan(m.deviceTime));
  // Independent: yaw 30 then pitch -5 (roll 0): the forward axis -z goes to
  // Ry(30) * Rx(-5) * (0, 0, -1) = (-sin30 cos5, -sin5, -cos30 cos5).
  const double d = M_PI / 180.0;
  const Vec3d f = m.trackerFromSensor.orientation * Vec3d(0, 0, -1);
  EXPECT_NEAR(f.x, -std::sin(30 * d) * std::cos(5 * d), 1e-12);
  EXPECT_NEAR(f.y, -std::sin(5 * d), 1e-12);
  EXPECT_NEAR(f.z, -std::cos(30 * d) * std::cos(5 * d), 1e-12);
}

TEST(OpenTrackDecoder, RollTurnsAboutTheForwardAxisLast) {
  test::CollectingSink sink;
  const double v[6] = {0, 0, 0, 90, 0, 90};
  const auto b = packet(v);
  ASSERT_TRUE(decodeOpenTrackDatagram(b.data(), b.size(), 0.0, sink));
  // Ry(90) * Rz(90) * x = Ry(90) * y = y.
  const Vec3d x = sink.measurements()[0].trackerFromSensor.orientation * Vec3d(1, 0, 0);
  EXPECT_NEAR(x.y, 1.0, 1e-12);
}

TEST(OpenTrackDecoder, WrongSizesNaNAndRangesAreRejected) {
  for (std::size_t n = 0; n < 48; ++n) {
    test::CollectingSink sink;
    EXPECT_FALSE(decodeOpenTrackDatagram(EXAMPLE, n, 0.0, sink)) << n;
    EXPECT_EQ(sink.rejects().size(), 1u);
  }
  uint8_t longer[49] = {};
  test::CollectingSink sink;
  EXPECT_FALSE(decodeOpenTrackDatagram(longer, 49, 0.0, sink));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double bad[][6] = {{nan, 0, 0, 0, 0, 0}, {0, 0, 0, 0, inf, 0}, {0, 0, 0, 720, 0, 0}, {1e9, 0, 0, 0, 0, 0}};
  for (const auto& v : bad) {
    test::CollectingSink s;
    const auto b = packet(v);
    EXPECT_FALSE(decodeOpenTrackDatagram(b.data(), b.size(), 0.0, s));
    EXPECT_TRUE(s.measurements().empty());
  }
  EXPECT_EQ(sink.measurements().size(), 0u);
}

}  // namespace
}  // namespace cavern
