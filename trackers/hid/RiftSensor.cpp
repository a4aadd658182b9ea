// Rift DK2/CV1 sensor-message decoding (21-bit big-endian triples, 1 kHz samples) and the keep-alive report.
#include "cavern/trackers/hid/RiftSensor.h"

namespace cavern::hid {
namespace {

uint16_t le16(const uint8_t* p) { return uint16_t(p[0] | (p[1] << 8)); }
uint32_t le32(const uint8_t* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

Vec3d scaled(const std::array<int32_t, 3>& v) { return Vec3d(v[0], v[1], v[2]) * 1e-4; }

}  // namespace

std::array<int32_t, 3> unpackRift21(std::span<const uint8_t, 8> b) noexcept {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | b[std::size_t(i)];
  // Each field to the top of a 32-bit word, then an arithmetic shift right by 11 sign-extends it.
  auto field = [v](int lowBit) {
    const uint32_t top = uint32_t((v >> lowBit) & 0x1FFFFFu) << 11;
    return int32_t(top) >> 11;
  };
  return {field(43), field(22), field(1)};
}

std::optional<RiftSensorReport> decodeRiftSensorReport(std::span<const uint8_t> r, const char** why) noexcept {
  auto fail = [&](const char* w) -> std::optional<RiftSensorReport> {
    if (why) *why = w;
    return std::nullopt;
  };
  if (r.empty() || r[0] != RIFT_SENSOR_REPORT_ID) return fail("rift: not a sensor message");
  if (r.size() < RIFT_SENSOR_REPORT_BYTES) return fail("rift: short sensor message");
  RiftSensorReport s;
  s.lastCommandId = le16(&r[1]);
  s.reportedSamples = r[3];
  if (s.reportedSamples == 0) return fail("rift: sensor message without samples");
  s.samples = s.reportedSamples < 2 ? s.reportedSamples : 2;
  s.sampleCount = le16(&r[4]);
  s.temperature = int16_t(le16(&r[6])) * 0.01;
  s.timestampUs = le32(&r[8]);
  for (int i = 0; i < s.samples; ++i) {
    const std::size_t at = 12 + std::size_t(i) * 16;
    s.imu[std::size_t(i)].accel = scaled(unpackRift21(r.subspan(at).first<8>()));
    s.imu[std::size_t(i)].gyro = scaled(unpackRift21(r.subspan(at + 8).first<8>()));
  }
  s.magnetometer = Vec3d(int16_t(le16(&r[44])), int16_t(le16(&r[46])), int16_t(le16(&r[48]))) * 1e-4;
  return s;
}

std::vector<uint8_t> encodeRiftKeepAlive(uint16_t commandId, uint16_t timeoutMs) {
  return {RIFT_KEEPALIVE_REPORT_ID, uint8_t(commandId & 0xFF), uint8_t(commandId >> 8), 0x0B,
          uint8_t(timeoutMs & 0xFF), uint8_t(timeoutMs >> 8)};
}

}  // namespace cavern::hid
