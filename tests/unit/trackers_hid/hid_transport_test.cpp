// The HID transport seam: enumeration by ids and usage page, selectors, opening by path or serial, the scripted fake.
#include <gtest/gtest.h>

#include "cavern/trackers/hid/ScriptedHid.h"

namespace cavern::hid {
namespace {

ScriptedDevice device(const std::string& path, uint16_t vid, uint16_t pid, const std::string& serial, uint16_t page,
                      uint16_t usage, int iface = 0) {
  ScriptedDevice d;
  d.info.path = path;
  d.info.vendorId = vid;
  d.info.productId = pid;
  d.info.serial = serial;
  d.info.usagePage = page;
  d.info.usage = usage;
  d.info.interfaceNumber = iface;
  return d;
}

TEST(HidTransport, EnumerateByIdsAndUsagePage) {
  ScriptedHidBackend b;
  b.plug(device("/dev/a", 0x2833, 0x0031, "R1", 0xff00, 0x01, 0));
  b.plug(device("/dev/b", 0x2833, 0x0031, "R1", 0xff01, 0x01, 1));
  b.plug(device("/dev/c", 0x256f, 0xc635, "", 0x01, 0x08));
  b.plug(device("/dev/d", 0x05c6, 0x9801, "HT", 0x20, 0xE1));
  EXPECT_EQ(b.enumerate().size(), 4u);
  EXPECT_EQ(b.enumerate(0x2833).size(), 2u);
  EXPECT_EQ(b.enumerate(0x2833, 0x0031).size(), 2u);
  EXPECT_EQ(b.enumerate(0x256f, 0x0031).size(), 0u);
  const auto sensors = filterByUsage(b.enumerate(), 0x20);
  ASSERT_EQ(sensors.size(), 1u);
  EXPECT_EQ(sensors[0].path, "/dev/d");
  EXPECT_EQ(filterByUsage(b.enumerate(), 0x01, 0x08).size(), 1u);
  EXPECT_EQ(filterByUsage(b.enumerate(), 0x01, 0x05).size(), 0u);
}

TEST(HidTransport, SelectorsParseAndOpen) {
  auto p = parseHidSelector("path:/dev/hidraw3");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.selector.path, "/dev/hidraw3");
  p = parseHidSelector("serial:ABC123");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.selector.serial, "ABC123");
  p = parseHidSelector("2833:0031");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.selector.vendorId, 0x2833);
  EXPECT_EQ(p.selector.productId, 0x0031);
  p = parseHidSelector("256F:C635:XYZ");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.selector.vendorId, 0x256f);
  EXPECT_EQ(p.selector.serial, "XYZ");
  for (const char* bad : {"", "path:", "serial:", "2833", "2833:", "12345:0001", "zz:0001", "2833:0031:"}) {
    EXPECT_FALSE(parseHidSelector(bad).ok) << bad;
    EXPECT_FALSE(parseHidSelector(bad).error.empty());
  }

  ScriptedHidBackend b;
  b.plug(device("/dev/a", 0x2833, 0x0031, "R1", 0xff00, 0x01, 0));
  b.plug(device("/dev/b", 0x2833, 0x0031, "R2", 0xff00, 0x01, 0));
  HidSelector s;
  s.serial = "R2";
  auto dev = openHidDevice(b, s);
  ASSERT_TRUE(dev);
  EXPECT_EQ(dev->info().path, "/dev/b");
  s = HidSelector{};
  s.path = "/dev/a";
  EXPECT_EQ(openHidDevice(b, s)->info().serial, "R1");
  s.path = "/dev/none";
  EXPECT_FALSE(openHidDevice(b, s));
  EXPECT_FALSE(b.lastError().empty());
  // sameDevice ignores the path: it finds the device again under a new node.
  const HidSelector again = HidSelector::sameDevice(dev->info());
  HidDeviceInfo moved = dev->info();
  moved.path = "/dev/b#1";
  EXPECT_TRUE(again.matches(moved));
  moved.serial = "R1";
  EXPECT_FALSE(again.matches(moved));
}

TEST(HidTransport, ScriptedDevicePlaysReportsThenGoesAwayAndComesBack) {
  ScriptedHidBackend b;
  ScriptedDevice d = device("/dev/x", 1, 2, "S", 0, 0);
  d.events = {ScriptedEvent::report({1, 2, 3}), ScriptedEvent::timeout(), ScriptedEvent::gone()};
  d.replugAfterEnumerations = 1;
  d.eventsAfterReplug = {ScriptedEvent::report({9})};
  d.featureReports[5] = {5, 0xAB};
  const int idx = b.plug(d);
  auto h = b.openPath("/dev/x");
  ASSERT_TRUE(h);
  std::vector<uint8_t> buf(2);
  HidIo r = h->read(buf, 10);
  EXPECT_EQ(r.status, HidStatus::Ok);
  EXPECT_EQ(r.bytes, 2u);  // truncated to the buffer, as hid_read does
  std::vector<uint8_t> f = {5, 0, 0};
  r = h->getFeatureReport(f);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(f[1], 0xAB);
  f[0] = 6;
  EXPECT_EQ(h->getFeatureReport(f).status, HidStatus::Error);
  EXPECT_EQ(h->read(buf, 10).status, HidStatus::Timeout);
  EXPECT_EQ(h->read(buf, 10).status, HidStatus::DeviceGone);
  EXPECT_EQ(h->read(buf, 10).status, HidStatus::DeviceGone);  // stays gone
  EXPECT_EQ(h->sendFeatureReport(std::vector<uint8_t>{1}).status, HidStatus::DeviceGone);
  EXPECT_FALSE(b.present(idx));
  EXPECT_TRUE(b.enumerate().empty());   // missing once
  ASSERT_EQ(b.enumerate().size(), 1u);  // back
  EXPECT_EQ(b.currentPath(idx), "/dev/x#1");
  EXPECT_FALSE(b.openPath("/dev/x"));
  auto h2 = b.openPath("/dev/x#1");
  ASSERT_TRUE(h2);
  EXPECT_EQ(h->read(buf, 10).status, HidStatus::DeviceGone);  // the old handle never revives
  r = h2->read(buf, 10);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(buf[0], 9);
  h.reset();
  EXPECT_EQ(b.openHandles(idx), 1);
}

}  // namespace
}  // namespace cavern::hid
