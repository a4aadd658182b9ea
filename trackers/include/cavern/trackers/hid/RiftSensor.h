// Oculus Rift DK2/CV1 IMU reports: the 64-byte sensor message (21-bit packed accel/gyro) and the keep-alive.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "cavern/math/Types.h"

namespace cavern::hid {

constexpr uint8_t RIFT_SENSOR_REPORT_ID = 0x0B;      // DK2 and CV1 tracker message, 64 bytes
constexpr std::size_t RIFT_SENSOR_REPORT_BYTES = 64;
constexpr uint8_t RIFT_KEEPALIVE_REPORT_ID = 0x11;   // DK2/CV1 keep-alive feature report, 6 bytes
constexpr uint16_t RIFT_KEEPALIVE_TIMEOUT_MS = 10000;

// Three signed 21-bit fields packed big-endian into 8 bytes: X bits 63..43, Y 42..22, Z 21..1.
std::array<int32_t, 3> unpackRift21(std::span<const uint8_t, 8> bytes) noexcept;

struct RiftImuSample {
  Vec3d accel{0.0};  // m/s^2 in the IMU frame (raw counts x 1e-4)
  Vec3d gyro{0.0};   // rad/s in the IMU frame (raw counts x 1e-4)
};

struct RiftSensorReport {
  uint16_t lastCommandId = 0;
  int samples = 0;                 // samples carried (min(num_samples, 2)), >= 1
  int reportedSamples = 0;         // num_samples as sent (more than 2: the host fell behind)
  uint16_t sampleCount = 0;        // running sample counter
  double temperature = 0.0;        // degrees Celsius (raw x 0.01)
  uint32_t timestampUs = 0;        // device clock of the newest sample, microseconds, wraps
  std::array<RiftImuSample, 2> imu{};  // oldest first
  Vec3d magnetometer{0.0};         // gauss (raw x 1e-4)
};

// Decodes the 64-byte sensor message; empty with `why` set when it is not one or cannot be used.
std::optional<RiftSensorReport> decodeRiftSensorReport(std::span<const uint8_t> report, const char** why) noexcept;

// The DK2/CV1 keep-alive feature report: 11 cmdLo cmdHi 0B timeoutLo timeoutHi. The device streams
// sensor messages for timeoutMs after each one.
std::vector<uint8_t> encodeRiftKeepAlive(uint16_t commandId, uint16_t timeoutMs = RIFT_KEEPALIVE_TIMEOUT_MS);

}  // namespace cavern::hid
