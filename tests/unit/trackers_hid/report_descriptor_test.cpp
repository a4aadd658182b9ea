// The report-descriptor parser on the Android head tracker's reference descriptor, checked field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/ReportDescriptor.h"

namespace cavern::hid {
namespace {

HidReportDescriptor reference() {
  const auto p = parseHidReportDescriptor(androidHeadTrackerReferenceDescriptor());
  EXPECT_TRUE(p.ok) << p.error;
  return p.descriptor;
}

TEST(ReportDescriptor, ReferenceDescriptorFieldsAndOffsets) {
  const HidReportDescriptor d = reference();
  EXPECT_TRUE(d.usesReportIds);
  EXPECT_EQ(d.applicationUsage(), extendedUsage(0x20, 0xE1));
  ASSERT_EQ(d.fields.size(), 8u);  // description, unique id, 3 control fields, 3 input fields
  // Feature report 2: 23 description bytes, then 16 id bytes: 39 payload bytes + the id.
  EXPECT_EQ(d.reportBytes(ReportKind::Feature, 2), 40u);
  // Feature report 1: 1 + 1 + 6 bits = one byte; input report 1: 3*16 + 3*16 + 8 bits = 13 bytes.
  EXPECT_EQ(d.reportBytes(ReportKind::Feature, 1), 2u);
  EXPECT_EQ(d.reportBytes(ReportKind::Input, 1), 14u);
  EXPECT_EQ(d.reportBytes(ReportKind::Output, 1), 0u);

  const HidField* rep = d.find(ReportKind::Feature, android_usage::REPORTING_STATE);
  const HidField* pow = d.find(ReportKind::Feature, android_usage::POWER_STATE);
  const HidField* itv = d.find(ReportKind::Feature, android_usage::REPORT_INTERVAL);
  ASSERT_TRUE(rep && pow && itv);
  EXPECT_FALSE(rep->isVariable());  // selectors are arrays over their two usages
  EXPECT_EQ(rep->usages, (std::vector<uint32_t>{android_usage::REPORTING_NO_EVENTS, android_usage::REPORTING_ALL_EVENTS}));
  EXPECT_EQ(pow->usages, (std::vector<uint32_t>{android_usage::POWER_D4_OFF, android_usage::POWER_D0_FULL}));
  EXPECT_EQ(rep->bitOffset, 0u);
  EXPECT_EQ(pow->bitOffset, 1u);
  EXPECT_EQ(itv->bitOffset, 2u);
  EXPECT_EQ(itv->bitSize, 6u);
  EXPECT_EQ(itv->logicalMin, 0);
  EXPECT_EQ(itv->logicalMax, 63);
  EXPECT_EQ(itv->physicalMin, 10);
  EXPECT_EQ(itv->physicalMax, 100);
  EXPECT_EQ(itv->unit, 0x1001u);
  EXPECT_EQ(itv->unitExponent, -3);

  const HidField* rot = d.find(ReportKind::Input, android_usage::ROTATION_VECTOR);
  const HidField* vel = d.find(ReportKind::Input, android_usage::ANGULAR_VELOCITY);
  const HidField* ctr = d.find(ReportKind::Input, android_usage::DISCONTINUITY);
  ASSERT_TRUE(rot && vel && ctr);
  EXPECT_EQ(rot->bitOffset, 0u);
  EXPECT_EQ(vel->bitOffset, 48u);
  EXPECT_EQ(ctr->bitOffset, 96u);
  EXPECT_EQ(rot->count, 3u);
  EXPECT_EQ(rot->logicalMin, -32767);
  EXPECT_EQ(rot->logicalMax, 32767);
  EXPECT_EQ(rot->physicalMin, -314159264);  // as the firmware writes it (0xED464F60)
  EXPECT_EQ(rot->physicalMax, 314159265);
  EXPECT_EQ(rot->unitExponent, -8);
  EXPECT_EQ(vel->physicalMin, -32);
  EXPECT_EQ(vel->physicalMax, 32);
  EXPECT_EQ(ctr->logicalMax, 255);  // 0x25 0xFF after a non-negative minimum is 255, not -1
  EXPECT_FALSE(ctr->isSigned());
}

TEST(ReportDescriptor, ScalesComeFromTheRanges) {
  const HidReportDescriptor d = reference();
  const HidField* rot = d.find(ReportKind::Input, android_usage::ROTATION_VECTOR);
  const HidField* vel = d.find(ReportKind::Input, android_usage::ANGULAR_VELOCITY);
  const HidField* itv = d.find(ReportKind::Feature, android_usage::REPORT_INTERVAL);
  // Documented: pi/32767 rad and 32/32767 rad/s per count; interval ms = 10 + L*90/63.
  EXPECT_NEAR(rot->toPhysical(16384), 16384 * std::numbers::pi / 32767, 1e-7);
  EXPECT_NEAR(rot->toPhysical(32767), std::numbers::pi, 1e-8);
  EXPECT_NEAR(vel->toPhysical(1024), 1024 * 32.0 / 32767, 1e-12);
  EXPECT_NEAR(vel->toPhysical(-32767), -32.0, 1e-12);
  for (int L = 0; L <= 63; ++L) EXPECT_NEAR(itv->toPhysical(L), (10.0 + L * 90.0 / 63.0) * 1e-3, 1e-15);
  EXPECT_EQ(itv->fromPhysical(0.020), 7);
  EXPECT_EQ(itv->fromPhysical(0.001), 0);  // clamped
  EXPECT_EQ(itv->fromPhysical(1.0), 63);
}

TEST(ReportDescriptor, ReadsAndWritesBitFields) {
  const HidReportDescriptor d = reference();
  const HidField* rot = d.find(ReportKind::Input, android_usage::ROTATION_VECTOR);
  const HidField* ctr = d.find(ReportKind::Input, android_usage::DISCONTINUITY);
  const std::vector<uint8_t> example = {0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00,
                                        0x00, 0x00, 0x00, 0x00, 0x04, 0x05};
  EXPECT_EQ(readField(example, *rot, 2, true), 16384);
  EXPECT_EQ(readField(example, *ctr, 0, true), 5);
  EXPECT_FALSE(readField(example, *rot, 3, true));  // past the count
  EXPECT_FALSE(readField(std::span(example).first(13), *ctr, 0, true));  // truncated
  std::vector<uint8_t> neg = example;
  neg[5] = 0x01;
  neg[6] = 0x80;  // 0x8001 = -32767
  EXPECT_EQ(readField(neg, *rot, 2, true), -32767);

  std::vector<uint8_t> buf(14, 0);
  ASSERT_TRUE(writeField(buf, *rot, 1, -2, true));
  EXPECT_EQ(buf[3], 0xFE);
  EXPECT_EQ(buf[4], 0xFF);
  EXPECT_EQ(readField(buf, *rot, 1, true), -2);
}

TEST(ReportDescriptor, GlobalPushPopAndUsageRanges) {
  // Generic desktop mouse-like: push/pop around a logical range, a usage range of buttons.
  const std::vector<uint8_t> desc = {
      0x05, 0x01, 0x09, 0x02, 0xA1, 0x01,  // generic desktop, mouse, application
      0x05, 0x09, 0x19, 0x01, 0x29, 0x03,  // buttons 1..3
      0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x03, 0x81, 0x02,
      0x75, 0x05, 0x95, 0x01, 0x81, 0x03,  // 5 constant padding bits
      0xA4,                                // push
      0x05, 0x01, 0x09, 0x30, 0x09, 0x31,  // x, y
      0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x95, 0x02, 0x81, 0x06,
      0xB4,                                // pop: logical 0..1 again
      0x09, 0x38, 0x75, 0x08, 0x95, 0x01, 0x81, 0x06,  // wheel, same (popped) range
      0xC0};
  const auto p = parseHidReportDescriptor(desc);
  ASSERT_TRUE(p.ok) << p.error;
  const auto& f = p.descriptor.fields;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_FALSE(p.descriptor.usesReportIds);
  EXPECT_EQ(f[0].usageAt(2), extendedUsage(0x09, 3));
  EXPECT_TRUE(f[0].hasUsage(extendedUsage(0x09, 2)));
  EXPECT_TRUE(f[1].isConstant());
  EXPECT_EQ(f[2].bitOffset, 8u);
  EXPECT_EQ(f[2].usageAt(1), extendedUsage(0x01, 0x31));
  EXPECT_EQ(f[2].logicalMin, -127);
  EXPECT_EQ(f[3].logicalMax, 1);
  EXPECT_EQ(f[3].bitOffset, 24u);
  EXPECT_EQ(p.descriptor.reportBytes(ReportKind::Input, 0), 4u);
  const std::vector<uint8_t> report = {0x05, 0xFF, 0x10, 0x00};
  EXPECT_EQ(readField(report, f[0], 0, false), 1);
  EXPECT_EQ(readField(report, f[0], 1, false), 0);
  EXPECT_EQ(readField(report, f[0], 2, false), 1);
  EXPECT_EQ(readField(report, f[2], 0, false), -1);
  EXPECT_EQ(readField(report, f[2], 1, false), 16);
}

TEST(ReportDescriptor, RejectsMalformedDescriptors) {
  auto bad = [](std::vector<uint8_t> d) { return !parseHidReportDescriptor(d).ok; };
  EXPECT_TRUE(bad({0xA1, 0x01}));                    // collection never closed
  EXPECT_TRUE(bad({0xC0}));                          // end without a collection
  EXPECT_TRUE(bad({0x26, 0xFF}));                    // truncated item data
  EXPECT_TRUE(bad({0x85, 0x00}));                    // report id 0
  EXPECT_TRUE(bad({0x75, 0x21, 0x95, 0x01, 0x81, 0x02}));  // 33-bit values
  EXPECT_TRUE(bad({0x75, 0x08, 0x97, 0x00, 0x00, 0x01, 0x00, 0x81, 0x02}));  // 65536 values
  EXPECT_TRUE(bad({0xB4}));                          // pop without push
  EXPECT_TRUE(bad({0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01, 0x81, 0x02}));  // item before the first id
  std::vector<uint8_t> deep(2 * 33, 0xA1);
  for (std::size_t i = 1; i < deep.size(); i += 2) deep[i] = 0x00;
  EXPECT_TRUE(bad(deep));                            // 33 nested collections
  EXPECT_TRUE(parseHidReportDescriptor(std::vector<uint8_t>{}).ok);  // empty is valid (no fields)
  // A long item is skipped whole.
  const auto longItem = parseHidReportDescriptor(std::vector<uint8_t>{0xFE, 0x02, 0x10, 0xAA, 0xBB});
  EXPECT_TRUE(longItem.ok) << longItem.error;
}

TEST(ReportDescriptor, UnitExponentNibbles) {
  for (int nib = 0; nib < 16; ++nib) {
    const std::vector<uint8_t> d = {0x55, uint8_t(nib), 0x15, 0x00, 0x25, 0x0A, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02};
    const auto p = parseHidReportDescriptor(d);
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(p.descriptor.fields[0].unitExponent, nib < 8 ? nib : nib - 16);
  }
}

}  // namespace
}  // namespace cavern::hid
