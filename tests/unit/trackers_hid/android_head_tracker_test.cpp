// The Android head-tracker driver on the documented descriptor and example report, through the scripted transport.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "HidExamples.h"
#include "RecordingSink.h"
#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/HidTrackerSession.h"

namespace cavern::hid {
namespace {

using test::RecordingSink;

HidSelector byPath(const std::string& p) {
  HidSelector s;
  s.path = p;
  return s;
}
HidSelector byIds(uint16_t vid, uint16_t pid) {
  HidSelector s;
  s.vendorId = vid;
  s.productId = pid;
  return s;
}
HidSelector bySerial(const std::string& serial) {
  HidSelector s;
  s.serial = serial;
  return s;
}

AndroidHeadTrackerLayout referenceLayout() {
  const auto p = parseHidReportDescriptor(androidHeadTrackerReferenceDescriptor());
  const auto l = findAndroidHeadTrackerLayout(p.descriptor);
  EXPECT_TRUE(l.ok) << l.error;
  return l.layout;
}

// Rodrigues' formula, written out: the reference for rotating a vector about a unit axis.
Vec3d rodrigues(const Vec3d& k, double a, const Vec3d& v) {
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1.0 - std::cos(a));
}

TEST(AndroidHeadTracker, ControlReportMatchesTheDocumentedExample) {
  // Host writes 01 1F: All Events + Full Power, L = 7 -> 20 ms (50 Hz).
  EXPECT_EQ(encodeAndroidControl(referenceLayout(), true, true, 0.020), (std::vector<uint8_t>{0x01, 0x1F}));
  EXPECT_EQ(encodeAndroidControl(referenceLayout(), false, false, 0.020), (std::vector<uint8_t>{0x01, 0x1C}));
  EXPECT_EQ(encodeAndroidControl(referenceLayout(), true, true, 0.010), (std::vector<uint8_t>{0x01, 0x03}));
  EXPECT_EQ(encodeAndroidControl(referenceLayout(), true, true, 0.100), (std::vector<uint8_t>{0x01, 0xFF}));
}

TEST(AndroidHeadTracker, SensorDescriptionVersions) {
  auto parse = [](const std::string& s) {
    return parseAndroidSensorDescription(std::vector<uint8_t>(s.begin(), s.end()));
  };
  EXPECT_TRUE(parse("#AndroidHeadTracker#1.0").ok);
  EXPECT_EQ(parse("#AndroidHeadTracker#1.0").major, 1);
  const auto v2 = parse("#AndroidHeadTracker#2.0#3");
  EXPECT_TRUE(v2.ok);
  EXPECT_EQ(v2.major, 2);
  EXPECT_EQ(v2.transport, 3);
  EXPECT_FALSE(parse("#AndroidHeadTracker#2.0#4").ok);
  EXPECT_FALSE(parse("#AndroidHeadTraker#1.0").ok);  // the typo in one firmware's comment
  EXPECT_FALSE(parse("#AndroidHeadTracker#1.1").ok);
  EXPECT_FALSE(parse("").ok);
  const auto fromReport = readAndroidSensorDescription(referenceLayout(), test::androidDescriptionReport());
  EXPECT_TRUE(fromReport.ok) << fromReport.text;
}

TEST(AndroidHeadTracker, DecodesTheDocumentedExampleReport) {
  ScriptedHidBackend backend;
  const int dev = backend.plug(test::androidDevice({ScriptedEvent::report(test::androidExampleInput())}));
  RecordingSink sink;
  HidTrackerSession session(backend, byPath("/dev/hidraw-fake-android"),
                            std::make_unique<AndroidHeadTrackerDriver>(0.020), sink, {});
  EXPECT_TRUE(session.poll(1.0));
  ASSERT_EQ(session.state(), HidTrackerSession::State::Running) << session.lastError();
  ASSERT_EQ(backend.sentFeatureReports(dev).size(), 1u);
  EXPECT_EQ(backend.sentFeatureReports(dev)[0], (std::vector<uint8_t>{0x01, 0x1F}));
  ASSERT_EQ(sink.got.size(), 1u);
  EXPECT_TRUE(sink.rejected.empty());
  const TrackerMeasurement& m = sink.got[0];
  EXPECT_TRUE(m.hasOrientation);
  EXPECT_FALSE(m.hasPosition);
  EXPECT_EQ(m.hostTime, 1.0);
  // Documented: (0, 0, 1.570844) rad = 90.003 degrees about +Z; (0, 0, 1.000031) rad/s.
  const double angle = 1.570844;
  const Vec3d z(0, 0, 1);
  for (const Vec3d& v : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0.3, -0.2, 0.9)}) {
    const Vec3d got = m.trackerFromSensor.orientation * v;
    const Vec3d want = rodrigues(z, angle, v);
    EXPECT_NEAR(got.x, want.x, 2e-6);
    EXPECT_NEAR(got.y, want.y, 2e-6);
    EXPECT_NEAR(got.z, want.z, 2e-6);
  }
  // The nose (+Y) turns to -X: the head turned left.
  EXPECT_NEAR((m.trackerFromSensor.orientation * Vec3d(0, 1, 0)).x, -1.0, 1e-5);
  EXPECT_TRUE(m.hasAngularVelocity);
  EXPECT_NEAR(m.angularVelocity.z, 1.000031, 1e-6);
  EXPECT_EQ(m.angularVelocity.x, 0.0);
  // Stopping switches reporting and power off, interval kept.
  session.close();
  ASSERT_EQ(backend.sentFeatureReports(dev).size(), 2u);
  EXPECT_EQ(backend.sentFeatureReports(dev)[1], (std::vector<uint8_t>{0x01, 0x1C}));
}

TEST(AndroidHeadTracker, DiscontinuityCounterChangesTheEpoch) {
  auto withCounter = [](uint8_t c) {
    auto r = test::androidExampleInput();
    r[13] = c;
    return ScriptedEvent::report(r);
  };
  ScriptedHidBackend backend;
  backend.plug(test::androidDevice({withCounter(5), withCounter(5), withCounter(6), withCounter(6), withCounter(0)}));
  RecordingSink sink;
  HidTrackerSession session(backend, byIds(0x05c6, 0x9801),
                            std::make_unique<AndroidHeadTrackerDriver>(), sink, {});
  for (int i = 0; i < 5; ++i) session.poll(double(i));
  ASSERT_EQ(sink.got.size(), 5u);
  const uint32_t e = sink.got[0].discontinuity;
  EXPECT_EQ(sink.got[1].discontinuity, e);
  EXPECT_NE(sink.got[2].discontinuity, e);
  EXPECT_EQ(sink.got[3].discontinuity, sink.got[2].discontinuity);
  EXPECT_NE(sink.got[4].discontinuity, sink.got[3].discontinuity);  // wrap-around or reset: still a change
}

TEST(AndroidHeadTracker, BadReportsAreRejectedNeverDecoded) {
  auto example = test::androidExampleInput();
  auto nullValue = example;
  nullValue[1] = 0x00;
  nullValue[2] = 0x80;  // -32768: outside -32767..32767, HID's "no data"
  auto wrongId = example;
  wrongId[0] = 0x02;
  auto tooLong = example;  // |(pi, pi, 0)| > pi
  tooLong[1] = 0xFF; tooLong[2] = 0x7F; tooLong[3] = 0xFF; tooLong[4] = 0x7F;
  ScriptedHidBackend backend;
  backend.plug(test::androidDevice({ScriptedEvent::report(std::vector<uint8_t>(example.begin(), example.begin() + 13)),
                                    ScriptedEvent::report(nullValue), ScriptedEvent::report(wrongId),
                                    ScriptedEvent::report(tooLong), ScriptedEvent::report({0x01}),
                                    ScriptedEvent::report(example)}));
  RecordingSink sink;
  HidTrackerSession session(backend, bySerial("HT-0001"), std::make_unique<AndroidHeadTrackerDriver>(),
                            sink, {});
  for (int i = 0; i < 6; ++i) session.poll(double(i));
  EXPECT_EQ(sink.rejected.size(), 5u);
  ASSERT_EQ(sink.got.size(), 1u);
  for (const auto& m : sink.got) EXPECT_TRUE(std::isfinite(m.trackerFromSensor.orientation.w));
}

TEST(AndroidHeadTracker, RefusesDevicesThatAreNotHeadTrackers) {
  ScriptedHidBackend backend;
  auto wrongText = test::androidDevice({});
  wrongText.featureReports[2] = test::androidDescriptionReport("#AndroidHeadTraker#1.0");
  backend.plug(wrongText);
  RecordingSink sink;
  HidTrackerSession session(backend, byIds(0x05c6, 0), std::make_unique<AndroidHeadTrackerDriver>(),
                            sink, {});
  session.poll(0.0);
  EXPECT_EQ(session.state(), HidTrackerSession::State::Waiting);
  EXPECT_NE(session.lastError().find("sensor description"), std::string::npos) << session.lastError();
  EXPECT_EQ(backend.openHandles(0), 0);  // refused devices are closed again
  EXPECT_TRUE(backend.sentFeatureReports(0).empty());
}

TEST(AndroidHeadTracker, ReconnectsAfterUnplugAndReEnumeration) {
  auto ex = test::androidExampleInput();
  ScriptedDevice d = test::androidDevice({ScriptedEvent::report(ex), ScriptedEvent::timeout(),
                                          ScriptedEvent::report(ex), ScriptedEvent::gone()});
  d.replugAfterEnumerations = 2;  // missing from two enumerations, then back under a new node
  d.eventsAfterReplug = {ScriptedEvent::report(ex), ScriptedEvent::report(ex)};
  ScriptedHidBackend backend;
  const int dev = backend.plug(d);
  RecordingSink sink;
  HidTrackerSession::Options opt;
  opt.reconnectIntervalSeconds = 0.5;
  HidTrackerSession session(backend, byPath("/dev/hidraw-fake-android"),
                            std::make_unique<AndroidHeadTrackerDriver>(), sink, opt);
  double t = 0.0;
  for (int i = 0; i < 4; ++i, t += 0.01) session.poll(t);  // 2 reports, a timeout, then gone
  EXPECT_EQ(session.state(), HidTrackerSession::State::Waiting);
  EXPECT_EQ(session.stats().disconnects, 1u);
  EXPECT_EQ(backend.openHandles(dev), 0);
  EXPECT_EQ(sink.got.size(), 2u);
  const uint32_t before = sink.got.back().discontinuity;
  session.poll(t);  // immediate re-enumeration: still missing (1)
  session.poll(t + 0.1);  // within the retry interval: no attempt
  session.poll(t + 0.6);  // missing (2)
  EXPECT_EQ(session.state(), HidTrackerSession::State::Waiting);
  session.poll(t + 1.2);  // back: reopened, restarted, and its first report read
  ASSERT_EQ(session.state(), HidTrackerSession::State::Running) << session.lastError();
  session.poll(t + 1.21);
  EXPECT_EQ(sink.got.size(), 4u);
  EXPECT_EQ(session.stats().opens, 2u);
  EXPECT_EQ(session.stats().reports, 4u);
  EXPECT_EQ(session.stats().timeouts, 1u);
  EXPECT_EQ(backend.openCount(dev), 2);
  EXPECT_EQ(backend.openHandles(dev), 1);
  EXPECT_EQ(session.device()->path, "/dev/hidraw-fake-android#1");
  // Reporting was enabled again on the new node, and the filter is told to re-anchor.
  ASSERT_EQ(backend.sentFeatureReports(dev).size(), 2u);
  EXPECT_EQ(backend.sentFeatureReports(dev)[1], (std::vector<uint8_t>{0x01, 0x1F}));
  EXPECT_NE(sink.got[2].discontinuity, before);
  EXPECT_TRUE(sink.rejected.empty());
}

}  // namespace
}  // namespace cavern::hid

namespace cavern::hid {
namespace {

TEST(AndroidHeadTracker, PersistentUniqueIdForms) {
  std::array<uint8_t, 16> b{};
  EXPECT_EQ(parseAndroidUniqueId(b).kind, AndroidUniqueId::Kind::Standalone);
  b[8] = 'B';
  b[9] = 'T';
  const uint8_t mac[6] = {0x00, 0x1A, 0x7D, 0xDA, 0x71, 0x13};
  for (int i = 0; i < 6; ++i) b[std::size_t(10 + i)] = mac[i];
  const auto bt = parseAndroidUniqueId(b);
  EXPECT_EQ(bt.kind, AndroidUniqueId::Kind::Bluetooth);
  EXPECT_EQ(bt.bluetoothAddress[1], 0x1A);
  EXPECT_EQ(bt.bluetoothAddress[5], 0x13);
  std::array<uint8_t, 16> uuid{};
  uuid[0] = 0x12;
  uuid[8] = 0x80;
  EXPECT_EQ(parseAndroidUniqueId(uuid).kind, AndroidUniqueId::Kind::Uuid);
  uuid[8] = 0x40;
  EXPECT_EQ(parseAndroidUniqueId(uuid).kind, AndroidUniqueId::Kind::Other);
  EXPECT_EQ(parseAndroidUniqueId(std::span<const uint8_t>(uuid).first(15)).kind, AndroidUniqueId::Kind::Absent);

  // Read from feature report 2 after the description (bytes 24..39).
  const auto p = parseHidReportDescriptor(androidHeadTrackerReferenceDescriptor());
  const auto l = findAndroidHeadTrackerLayout(p.descriptor);
  ASSERT_TRUE(l.ok);
  EXPECT_TRUE(l.layout.hasUniqueId);
  auto report = test::androidDescriptionReport();
  EXPECT_EQ(readAndroidUniqueId(l.layout, report).kind, AndroidUniqueId::Kind::Standalone);
  for (std::size_t i = 0; i < 16; ++i) report[24 + i] = b[i];
  const auto fromReport = readAndroidUniqueId(l.layout, report);
  EXPECT_EQ(fromReport.kind, AndroidUniqueId::Kind::Bluetooth);
  EXPECT_EQ(fromReport.bluetoothAddress[2], 0x7D);
}

}  // namespace
}  // namespace cavern::hid
