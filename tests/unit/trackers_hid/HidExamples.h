// Documented example reports (trackers.md sections 1-3) and scripted devices built from them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/ScriptedHid.h"

namespace cavern::hid::test {

// Android: rotation (0, 0, 16384), angular velocity (0, 0, 1024), discontinuity counter 5.
inline std::vector<uint8_t> androidExampleInput() {
  return {0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x05};
}

// Feature report 2: "#AndroidHeadTracker#1.0" (23 bytes, no terminator) and a 16-byte zero id.
inline std::vector<uint8_t> androidDescriptionReport(const std::string& text = "#AndroidHeadTracker#1.0") {
  std::vector<uint8_t> r(40, 0);
  r[0] = 0x02;
  for (std::size_t i = 0; i < text.size() && i + 1 < r.size(); ++i) r[i + 1] = uint8_t(text[i]);
  return r;
}

inline ScriptedDevice androidDevice(std::deque<ScriptedEvent> events) {
  ScriptedDevice d;
  d.info.path = "/dev/hidraw-fake-android";
  d.info.vendorId = 0x05c6;
  d.info.productId = 0x9801;
  d.info.serial = "HT-0001";
  d.info.product = "Headset";
  d.info.usagePage = 0x20;
  d.info.usage = 0xE1;
  d.info.bus = "bluetooth";
  const auto desc = androidHeadTrackerReferenceDescriptor();
  d.descriptor.assign(desc.begin(), desc.end());
  d.featureReports[2] = androidDescriptionReport();
  d.events = std::move(events);
  return d;
}

// Rift 21-bit packing, written from the layout (X bits 63..43, Y 42..22, Z 21..1, big-endian).
inline void packRift21(uint8_t* out, int32_t x, int32_t y, int32_t z) {
  const uint64_t v = (uint64_t(uint32_t(x) & 0x1FFFFFu) << 43) | (uint64_t(uint32_t(y) & 0x1FFFFFu) << 22) |
                     (uint64_t(uint32_t(z) & 0x1FFFFFu) << 1);
  for (int i = 0; i < 8; ++i) out[i] = uint8_t(v >> (56 - 8 * i));
}

// A 64-byte DK2/CV1 sensor message with `n` samples of the given raw counts (1e-4 units).
inline std::vector<uint8_t> riftReport(uint32_t timestampUs, int n, const int32_t accel[3], const int32_t gyro[3],
                                       uint16_t sampleCount = 0) {
  std::vector<uint8_t> r(64, 0);
  r[0] = 0x0B;
  r[3] = uint8_t(n);
  r[4] = uint8_t(sampleCount);
  r[5] = uint8_t(sampleCount >> 8);
  r[6] = 0xC4;  // 2500 = 25.00 degrees C
  r[7] = 0x09;
  for (int i = 0; i < 4; ++i) r[8 + std::size_t(i)] = uint8_t(timestampUs >> (8 * i));
  for (int s = 0; s < 2 && s < n; ++s) {
    packRift21(&r[12 + 16 * std::size_t(s)], accel[0], accel[1], accel[2]);
    packRift21(&r[20 + 16 * std::size_t(s)], gyro[0], gyro[1], gyro[2]);
  }
  return r;
}

}  // namespace cavern::hid::test
