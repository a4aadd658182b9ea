// SpaceMouse reports (separate and combined formats, buttons), the driver table, and scene navigation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "HidExamples.h"
#include "RecordingSink.h"
#include "cavern/trackers/hid/HidDriverTable.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/SixDofNavigation.h"
#include "cavern/trackers/hid/SpaceMouse.h"

namespace cavern::hid {
namespace {

using test::RecordingSink;

TEST(SpaceMouse, DocumentedRotationExample) {
  SpaceMouseDecoder d;
  const char* why = nullptr;
  ASSERT_EQ(d.feed(std::vector<uint8_t>{0x02, 0x00, 0x00, 0xe2, 0xff, 0x00, 0x00}, &why), SpaceMouseDecoder::Result::Updated);
  EXPECT_EQ(d.state().rotation, (std::array<int16_t, 3>{0, -30, 0}));
  EXPECT_EQ(d.state().translation, (std::array<int16_t, 3>{0, 0, 0}));
}

TEST(SpaceMouse, SeparateAndCombinedFormatsAndButtons) {
  ScriptedDevice dev;
  dev.info.path = "/dev/hidraw-fake-spacemouse";
  dev.info.vendorId = SPACEMOUSE_VID_LOGITECH;
  dev.info.productId = 0xc626;  // SpaceNavigator: separate reports
  dev.events = {
      ScriptedEvent::report({0x01, 0x5e, 0x01, 0xa2, 0xfe, 0x0a, 0x00}),  // translation (350, -350, 10)
      ScriptedEvent::report({0x02, 0x00, 0x00, 0xe2, 0xff, 0x00, 0x00}),  // rotation (0, -30, 0)
      ScriptedEvent::report({0x03, 0x05, 0x00}),                          // buttons 0 and 2
      ScriptedEvent::report({0x17, 0x64}),                                // battery: ignored
      ScriptedEvent::report({0x01, 0x00, 0x00}),                          // short: rejected
      // Combined (13 bytes): translation (1, 2, 3), rotation (700, -4, 5): rotation x clamps to 1.
      ScriptedEvent::report({0x01, 0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0xbc, 0x02, 0xfc, 0xff, 0x05, 0x00}),
  };
  ScriptedHidBackend backend;
  backend.plug(dev);
  RecordingSink sink;
  HidSelector sel;
  sel.vendorId = SPACEMOUSE_VID_LOGITECH;
  const HidDriverEntry* entry = matchHidDriver(dev.info);
  ASSERT_TRUE(entry && entry->make);
  HidTrackerSession session(backend, sel, entry->make(), sink, {});
  for (int i = 0; i < 6; ++i) session.poll(double(i));
  ASSERT_EQ(sink.got.size(), 4u);
  ASSERT_EQ(sink.rejected.size(), 1u);
  const auto& t = sink.got[0];
  EXPECT_EQ(t.axisCount, 6);
  EXPECT_FALSE(t.hasOrientation);
  EXPECT_FALSE(t.hasPosition);
  EXPECT_FLOAT_EQ(t.axes[0], 1.0f);
  EXPECT_FLOAT_EQ(t.axes[1], -1.0f);
  EXPECT_FLOAT_EQ(t.axes[2], float(10.0 / 350.0));
  const auto& r = sink.got[1];  // rotation joins the held translation
  EXPECT_FLOAT_EQ(r.axes[0], 1.0f);
  EXPECT_FLOAT_EQ(r.axes[4], float(-30.0 / 350.0));
  EXPECT_EQ(sink.got[2].buttons, 0x5u);
  const auto& c = sink.got[3];
  EXPECT_FLOAT_EQ(c.axes[0], float(1.0 / 350.0));
  EXPECT_FLOAT_EQ(c.axes[2], float(3.0 / 350.0));
  EXPECT_FLOAT_EQ(c.axes[3], 1.0f);
  EXPECT_FLOAT_EQ(c.axes[4], float(-4.0 / 350.0));
  EXPECT_FLOAT_EQ(c.axes[5], float(5.0 / 350.0));
  EXPECT_EQ(c.buttons, 0x5u);
}

TEST(HidDriverTable, MatchesByIdsInterfaceAndUsagePage) {
  HidDeviceInfo d;
  for (uint16_t vid : {SPACEMOUSE_VID_LOGITECH, SPACEMOUSE_VID_3DCONNEXION}) {
    d.vendorId = vid;
    d.productId = vid == SPACEMOUSE_VID_LOGITECH ? 0xc62b : 0xc652;
    const auto* e = matchHidDriver(d);
    ASSERT_TRUE(e);
    EXPECT_STREQ(e->driver, "spacemouse");
  }
  d.vendorId = 0x2833;
  d.productId = 0x0031;
  d.interfaceNumber = 0;
  ASSERT_TRUE(matchHidDriver(d));
  EXPECT_STREQ(matchHidDriver(d)->driver, "rift-dk2-cv1");
  d.interfaceNumber = 1;  // the CV1 radio interface
  ASSERT_TRUE(matchHidDriver(d));
  EXPECT_EQ(matchHidDriver(d)->make, nullptr);
  d.productId = 0x0021;
  d.interfaceNumber = 0;
  EXPECT_STREQ(matchHidDriver(d)->driver, "rift-dk2-cv1");
  // Android trackers: any ids, by the sensor collection.
  HidDeviceInfo a;
  a.vendorId = 0x1234;
  a.productId = 0x5678;
  EXPECT_EQ(matchHidDriver(a), nullptr);
  a.usagePage = 0x20;
  a.usage = 0xE1;
  ASSERT_TRUE(matchHidDriver(a));
  EXPECT_STREQ(matchHidDriver(a)->driver, "android-head-tracker");
  EXPECT_TRUE(matchHidDriverByIds(0x256f, 0xc635));
  EXPECT_FALSE(matchHidDriverByIds(0x2833, 0x0001));  // DK1: recognised, no driver
  for (const auto& e : hidDriverTable()) EXPECT_TRUE(e.make == nullptr || e.driver[0] != '\0');
}

TEST(SixDofNavigation, FullDeflectionMovesTheSceneTheOtherWay) {
  SixDofNavigation::Options o;
  o.metresPerSecond = 0.5;
  o.radiansPerSecond = std::numbers::pi / 2;
  SixDofNavigation nav(o);
  TrackerMeasurement m;
  m.axisCount = 6;
  m.axes[0] = 1.0f;  // push right: the viewer goes right, the scene moves left
  for (int i = 0; i < 100; ++i) nav.apply(m, 0.01);
  EXPECT_NEAR(nav.roomFromScene().position.x, -0.5, 1e-12);
  EXPECT_NEAR(nav.roomFromScene().position.y, 0.0, 1e-12);
  m.axes[0] = 0.0f;
  m.axes[2] = 1.0f;  // HID z is down: the viewer sinks, the scene rises
  nav.apply(m, 1.0);
  EXPECT_NEAR(nav.roomFromScene().position.y, 0.5, 1e-12);
  // Twist about HID z (down) for 1 s at pi/2 rad/s: the viewer turns -90 degrees about room +Y
  // (clockwise seen from above), so the scene turns +90 degrees about +Y around the room origin.
  SixDofNavigation turn(o);
  TrackerMeasurement t;
  t.axisCount = 6;
  t.axes[5] = 1.0f;
  for (int i = 0; i < 1000; ++i) turn.apply(t, 1e-3);
  const Vec3d p = turn.roomFromScene().transformPoint(Vec3d(0, 0, -1));
  EXPECT_NEAR(p.x, -1.0, 1e-9);
  EXPECT_NEAR(p.z, 0.0, 1e-9);
  // Dead zone and malformed input.
  SixDofNavigation still(o);
  TrackerMeasurement small;
  small.axisCount = 6;
  small.axes[1] = 0.01f;
  small.axes[3] = std::numeric_limits<float>::quiet_NaN();
  still.apply(small, 1.0);
  EXPECT_EQ(still.roomFromScene().position, Vec3d(0.0));
}

}  // namespace
}  // namespace cavern::hid
