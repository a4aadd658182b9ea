// Rift DK2/CV1 sensor messages: the documented 21-bit examples, field layout, keep-alive and the driver.
#include <gtest/gtest.h>

#include <cmath>

#include "HidExamples.h"
#include "RecordingSink.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/RiftDriver.h"

namespace cavern::hid {
namespace {

using test::RecordingSink;

Vec3d rodrigues(const Vec3d& k, double a, const Vec3d& v) {
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1.0 - std::cos(a));
}

TEST(RiftSensor, DocumentedPackedExamples) {
  const uint8_t accel[8] = {0x00, 0x00, 0x00, 0x5f, 0xc4, 0x80, 0x00, 0x00};
  const uint8_t gyro[8] = {0x00, 0x00, 0x00, 0x00, 0x00, 0x3f, 0xd8, 0xf0};
  EXPECT_EQ(unpackRift21(std::span<const uint8_t, 8>(accel)), (std::array<int32_t, 3>{0, 98066, 0}));
  EXPECT_EQ(unpackRift21(std::span<const uint8_t, 8>(gyro)), (std::array<int32_t, 3>{0, 0, -5000}));
  // Extremes of the 21-bit range round-trip through the independent packer.
  for (int32_t v : {-1048576, -1, 0, 1, 1048575}) {
    uint8_t b[8];
    test::packRift21(b, v, -v - 1, v / 3);
    EXPECT_EQ(unpackRift21(std::span<const uint8_t, 8>(b)), (std::array<int32_t, 3>{v, -v - 1, v / 3}));
  }
}

TEST(RiftSensor, DecodesTheMessageLayout) {
  const int32_t a[3] = {0, 98066, 0}, g[3] = {0, 0, -5000};
  auto r = test::riftReport(0x01020304, 2, a, g, 777);
  r[1] = 0x34;
  r[2] = 0x12;
  r[44] = 0x10;  // magnetometer x = 0x2710 = 10000 -> 1 gauss
  r[45] = 0x27;
  const char* why = nullptr;
  const auto s = decodeRiftSensorReport(r, &why);
  ASSERT_TRUE(s) << why;
  EXPECT_EQ(s->lastCommandId, 0x1234);
  EXPECT_EQ(s->samples, 2);
  EXPECT_EQ(s->sampleCount, 777);
  EXPECT_DOUBLE_EQ(s->temperature, 25.0);
  EXPECT_EQ(s->timestampUs, 0x01020304u);
  EXPECT_NEAR(s->imu[1].accel.y, 9.8066, 1e-12);
  EXPECT_NEAR(s->imu[1].gyro.z, -0.5, 1e-12);
  EXPECT_NEAR(s->magnetometer.x, 1.0, 1e-12);
  // Three samples sent (host behind): only two are in the message.
  r[3] = 3;
  EXPECT_EQ(decodeRiftSensorReport(r, &why)->samples, 2);
  EXPECT_EQ(decodeRiftSensorReport(r, &why)->reportedSamples, 3);
  r[3] = 0;
  EXPECT_FALSE(decodeRiftSensorReport(r, &why));
  EXPECT_FALSE(decodeRiftSensorReport(std::span(r).first(63), &why));
}

TEST(RiftSensor, KeepAliveReport) {
  EXPECT_EQ(encodeRiftKeepAlive(0), (std::vector<uint8_t>{0x11, 0x00, 0x00, 0x0B, 0x10, 0x27}));  // 10000 ms
  EXPECT_EQ(encodeRiftKeepAlive(0x0102, 500), (std::vector<uint8_t>{0x11, 0x02, 0x01, 0x0B, 0xF4, 0x01}));
}

ScriptedDevice riftDevice(std::deque<ScriptedEvent> events) {
  ScriptedDevice d;
  d.info.path = "/dev/hidraw-fake-rift";
  d.info.vendorId = 0x2833;
  d.info.productId = 0x0021;
  d.info.interfaceNumber = 0;
  d.events = std::move(events);
  return d;
}

TEST(RiftDriver, ConstantRateRotationMatchesTheAnalyticRotation) {
  // -0.5 rad/s about the IMU's Z, 2 samples per message every 2 ms, for 1000 samples (1 s). The
  // accelerometer reads 1 g on +Y but the rate is above the still threshold: no tilt correction.
  const int32_t a[3] = {0, 98066, 0}, g[3] = {0, 0, -5000};
  std::deque<ScriptedEvent> ev;
  for (int i = 0; i < 500; ++i) ev.push_back(ScriptedEvent::report(test::riftReport(1000000u + 2000u * uint32_t(i), 2, a, g)));
  ScriptedHidBackend backend;
  const int dev = backend.plug(riftDevice(std::move(ev)));
  RecordingSink sink;
  HidSelector sel;
  sel.vendorId = 0x2833;
  HidTrackerSession session(backend, sel, std::make_unique<RiftDriver>(), sink, {});
  for (int i = 0; i < 500; ++i) session.poll(10.0 + 0.002 * i);
  ASSERT_EQ(sink.got.size(), 500u);
  EXPECT_TRUE(sink.rejected.empty());
  // Keep-alive at start; the 1 s of polling is inside the 3 s resend interval.
  ASSERT_EQ(backend.sentFeatureReports(dev).size(), 1u);
  EXPECT_EQ(backend.sentFeatureReports(dev)[0][0], 0x11);

  const TrackerMeasurement& m = sink.got.back();
  EXPECT_TRUE(m.hasOrientation);
  EXPECT_FALSE(m.hasPosition);
  EXPECT_NEAR(m.deviceTime, 1.0 + 2e-3 * 499, 1e-12);
  EXPECT_NEAR(m.angularVelocity.z, -0.5, 1e-12);
  const double angle = -0.5 * 1.0;  // 1000 samples of 1 ms
  for (const Vec3d& v : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0.2, 0.5, -0.7)}) {
    const Vec3d got = m.trackerFromSensor.orientation * v;
    const Vec3d want = rodrigues(Vec3d(0, 0, 1), angle, v);
    EXPECT_NEAR(got.x, want.x, 1e-9);
    EXPECT_NEAR(got.y, want.y, 1e-9);
    EXPECT_NEAR(got.z, want.z, 1e-9);
  }
}

TEST(RiftDriver, KeepAliveIsResentAndBadMessagesAreRejected) {
  const int32_t a[3] = {0, 98066, 0}, g[3] = {0, 0, 0};
  auto noSamples = test::riftReport(2000, 0, a, g);
  auto radio = std::vector<uint8_t>(64, 0);
  radio[0] = 0x0C;  // CV1 radio message: not an error, not used
  ScriptedHidBackend backend;
  const int dev = backend.plug(riftDevice({ScriptedEvent::report(test::riftReport(1000, 1, a, g)),
                                           ScriptedEvent::report(noSamples), ScriptedEvent::report(radio),
                                           ScriptedEvent::report(std::vector<uint8_t>(20, 0x0B)),
                                           ScriptedEvent::report(test::riftReport(3000, 2, a, g))}));
  RecordingSink sink;
  HidSelector sel;
  sel.path = "/dev/hidraw-fake-rift";
  HidTrackerSession session(backend, sel, std::make_unique<RiftDriver>(), sink, {});
  session.poll(0.0);
  session.poll(1.0);
  session.poll(3.5);  // keep-alive due (every 3 s)
  session.poll(4.0);
  session.poll(7.0);  // due again
  EXPECT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.rejected.size(), 2u);  // no samples, short
  EXPECT_EQ(backend.sentFeatureReports(dev).size(), 3u);
  for (const auto& m : sink.got) EXPECT_TRUE(std::isfinite(m.trackerFromSensor.orientation.w));
}

}  // namespace
}  // namespace cavern::hid
