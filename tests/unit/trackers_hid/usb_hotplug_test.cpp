// USB hotplug and the raw interrupt transport, on scripted attach/detach: drivers open on attach and close on detach.
#include <gtest/gtest.h>

#include "HidExamples.h"
#include "RecordingSink.h"
#include "cavern/trackers/hid/RiftSensor.h"
#include "cavern/trackers/usb/HotplugMonitor.h"
#include "cavern/trackers/usb/ScriptedUsb.h"
#include "cavern/trackers/usb/TrackerDeviceList.h"
#include "cavern/trackers/usb/UsbInterruptHidDevice.h"

namespace cavern::usb {
namespace {

using hid::ScriptedEvent;
using hid::test::RecordingSink;

UsbDeviceInfo usbInfo(uint8_t address, uint16_t vid, uint16_t pid, uint8_t cls = 3) {
  UsbDeviceInfo d;
  d.bus = 1;
  d.address = address;
  d.vendorId = vid;
  d.productId = pid;
  UsbInterfaceInfo i;
  i.number = 0;
  i.interfaceClass = cls;
  i.interruptIn = 0x81;
  i.maxPacket = 64;
  d.interfaces.push_back(i);
  return d;
}

TEST(UsbHotplug, AttachOpensTheHidrawDriverAndDetachClosesIt) {
  ScriptedUsbBackend usb;
  hid::ScriptedHidBackend hidraw;
  RecordingSink sink;
  HotplugMonitor monitor(usb, hidraw, sink, {});
  monitor.start(0.0);
  EXPECT_TRUE(monitor.trackers().empty());

  hid::ScriptedDevice node;
  node.info.path = "/dev/hidraw-fake-sm";
  node.info.vendorId = 0x256f;
  node.info.productId = 0xc635;
  node.info.bus = "usb";
  node.events = {ScriptedEvent::report({0x02, 0x00, 0x00, 0xe2, 0xff, 0x00, 0x00})};
  const int idx = hidraw.plug(node);
  usb.attach({usbInfo(5, 0x256f, 0xc635), {}});
  monitor.poll(0.1, 0);
  ASSERT_EQ(monitor.trackers().size(), 1u);
  EXPECT_EQ(monitor.trackers()[0].driver, "spacemouse");
  EXPECT_EQ(monitor.trackers()[0].path, "hidraw /dev/hidraw-fake-sm");
  EXPECT_EQ(monitor.attaches(), 1u);
  ASSERT_EQ(sink.got.size(), 1u);
  EXPECT_FLOAT_EQ(sink.got[0].axes[4], float(-30.0 / 350.0));
  EXPECT_EQ(hidraw.openHandles(idx), 1);

  usb.detach(1, 5);
  hidraw.unplug(idx);
  monitor.poll(0.2, 0);
  EXPECT_TRUE(monitor.trackers().empty());
  EXPECT_EQ(monitor.detaches(), 1u);
  EXPECT_EQ(hidraw.openHandles(idx), 0);
}

TEST(UsbHotplug, RiftWithoutHidrawUsesRawInterruptTransfersAfterTheGracePeriod) {
  ScriptedUsbBackend usb;
  hid::ScriptedHidBackend hidraw;  // no node for it
  RecordingSink sink;
  HotplugMonitor::Options opt;
  opt.hidrawGraceSeconds = 2.0;
  HotplugMonitor monitor(usb, hidraw, sink, opt);
  monitor.start(0.0);
  const int32_t a[3] = {0, 98066, 0}, g[3] = {0, 0, -5000};
  ScriptedUsbDevice rift{usbInfo(7, 0x2833, 0x0021), {}};
  rift.interfaces[0].reads = {ScriptedEvent::report(hid::test::riftReport(1000, 2, a, g)),
                              ScriptedEvent::report(hid::test::riftReport(3000, 2, a, g))};
  usb.attach(rift);
  monitor.poll(0.0, 0);
  EXPECT_TRUE(monitor.trackers().empty());  // waiting for a hidraw node
  monitor.poll(1.0, 0);
  EXPECT_TRUE(monitor.trackers().empty());
  monitor.poll(2.5, 0);  // grace over: libusb path, opened and first report read
  ASSERT_EQ(monitor.trackers().size(), 1u);
  EXPECT_EQ(monitor.trackers()[0].driver, "rift-dk2-cv1");
  EXPECT_EQ(monitor.trackers()[0].path, "libusb 1-7 interface 0");
  monitor.poll(2.6, 0);
  EXPECT_EQ(sink.got.size(), 2u);
  // The keep-alive went out as a HID SET_REPORT(feature, id 0x11) class request on interface 0.
  ASSERT_FALSE(usb.controls().empty());
  const auto& c = usb.controls()[0];
  EXPECT_EQ(c.requestType, 0x21);
  EXPECT_EQ(c.request, UsbInterruptHidDevice::SET_REPORT);
  EXPECT_EQ(c.value, 0x0311);
  EXPECT_EQ(c.index, 0);
  EXPECT_EQ(c.data, hid::encodeRiftKeepAlive(0));
  EXPECT_EQ(usb.openInterfaces(), 1);
  usb.detach(1, 7);
  monitor.poll(2.7, 0);
  EXPECT_TRUE(monitor.trackers().empty());
  EXPECT_EQ(usb.openInterfaces(), 0);  // released
}

TEST(UsbHotplug, AndroidTrackerFoundByItsDescriptorOverTheWire) {
  ScriptedUsbBackend usb;
  hid::ScriptedHidBackend hidraw;
  RecordingSink sink;
  HotplugMonitor::Options opt;
  opt.hidrawGraceSeconds = 0.0;
  HotplugMonitor monitor(usb, hidraw, sink, opt);
  monitor.start(0.0);
  ScriptedUsbDevice ht{usbInfo(9, 0x1209, 0x0001), {}};
  const auto desc = hid::androidHeadTrackerReferenceDescriptor();
  ht.interfaces[0].reportDescriptor.assign(desc.begin(), desc.end());
  ht.interfaces[0].featureReports[2] = hid::test::androidDescriptionReport();
  ht.interfaces[0].reads = {ScriptedEvent::report(hid::test::androidExampleInput())};
  usb.attach(ht);
  monitor.poll(0.0, 0);
  ASSERT_EQ(monitor.trackers().size(), 1u);
  EXPECT_EQ(monitor.trackers()[0].driver, "android-head-tracker");
  ASSERT_EQ(sink.got.size(), 1u) << monitor.trackers()[0].session->lastError();
  EXPECT_NEAR(sink.got[0].angularVelocity.z, 1.000031, 1e-6);
  // Requests seen: descriptor (probe), descriptor (driver), GET_REPORT id 2, SET_REPORT 01 1F.
  bool sawEnable = false;
  for (const auto& c : usb.controls())
    if (c.requestType == 0x21 && c.value == 0x0301) {
      EXPECT_EQ(c.data, (std::vector<uint8_t>{0x01, 0x1F}));
      sawEnable = true;
    }
  EXPECT_TRUE(sawEnable);
}

TEST(UsbInterruptHidDevice, UnnumberedFeatureReportsCarryNoIdOnTheWire) {
  ScriptedUsbBackend usb;
  ScriptedUsbDevice d{usbInfo(3, 0x1234, 0x5678), {}};
  d.interfaces[0].featureReports[0] = {0xAA, 0xBB};
  d.interfaces[0].featureReports[4] = {0x04, 0x01, 0x02};
  usb.attach(d);
  UsbInterruptHidDevice dev(usb.openInterface(d.info, 0), {}, d.info.interfaces[0]);
  std::vector<uint8_t> buf(8, 0);
  auto r = dev.getFeatureReport(buf);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.bytes, 3u);  // id byte added in front
  EXPECT_EQ(buf[0], 0x00);
  EXPECT_EQ(buf[1], 0xAA);
  buf.assign(8, 0);
  buf[0] = 4;
  r = dev.getFeatureReport(buf);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.bytes, 3u);
  EXPECT_EQ(buf[2], 0x02);
  ASSERT_TRUE(dev.sendFeatureReport(std::vector<uint8_t>{0x00, 0x10, 0x20}).ok());
  EXPECT_EQ(usb.controls().back().data, (std::vector<uint8_t>{0x10, 0x20}));
  EXPECT_EQ(usb.controls().back().value, 0x0300);
  EXPECT_TRUE(dev.reportDescriptor().empty());  // the script has none: a STALL, not a crash
}

TEST(TrackerDeviceList, NoneFoundWithoutUsbFileSystem) {
  ScriptedUsbBackend usb(false);
  hid::ScriptedHidBackend hidraw;
  const auto list = listTrackerDevices(hidraw, usb);
  EXPECT_TRUE(list.rows.empty());
  EXPECT_EQ(formatTrackerDeviceList(list), "No tracker devices found (0 HID interfaces, no USB file system).\n");
}

TEST(TrackerDeviceList, ShowsWhichDriverTakesEachDeviceAndWhichPath) {
  ScriptedUsbBackend usb;
  hid::ScriptedHidBackend hidraw;
  hid::ScriptedDevice node = hid::test::androidDevice({});
  hidraw.plug(node);
  hid::ScriptedDevice mouse;
  mouse.info.path = "/dev/hidraw-fake-mouse";
  mouse.info.vendorId = 0x046d;
  mouse.info.productId = 0xc077;  // an ordinary mouse: not listed
  hidraw.plug(mouse);
  usb.attach({usbInfo(2, 0x2833, 0x0031), {}});        // CV1 without hidraw node
  usb.attach({usbInfo(3, 0x2833, 0x0211, 0xff), {}});  // CV1 sensor camera
  usb.attach({usbInfo(4, 0x8087, 0x0026, 0xe0), {}});  // something else: not listed
  const auto list = listTrackerDevices(hidraw, usb);
  ASSERT_EQ(list.rows.size(), 3u);
  EXPECT_EQ(list.rows[0].driver, "android-head-tracker");
  EXPECT_EQ(list.rows[0].ids, "05c6:9801");
  EXPECT_EQ(list.rows[1].driver, "rift-dk2-cv1");
  EXPECT_EQ(list.rows[1].via, "libusb 1-2 interface 0");
  EXPECT_EQ(list.rows[2].driver, "-");
  EXPECT_NE(list.rows[2].note.find("not supported"), std::string::npos);
  EXPECT_EQ(listTrackerDevices(hidraw, usb, true).rows.size(), 5u);
  const std::string text = formatTrackerDeviceList(list);
  EXPECT_NE(text.find("rift-dk2-cv1"), std::string::npos);
}

}  // namespace
}  // namespace cavern::usb
