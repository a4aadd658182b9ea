// opentrack UDP datagram decoding: size check, explicit little-endian doubles, range checks, Euler to quaternion.
#include "cavern/trackers/net/OpenTrackDecoder.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

double littleEndianDouble(const uint8_t* p) noexcept {
  uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
  return std::bit_cast<double>(bits);
}

constexpr double DEG = 3.14159265358979323846 / 180.0;

}  // namespace

bool decodeOpenTrackDatagram(const uint8_t* data, std::size_t size, double arrivalTime, MeasurementSink& sink) {
  if (size != OPENTRACK_PACKET_SIZE) {
    sink.reject(size < OPENTRACK_PACKET_SIZE ? "opentrack: datagram too short" : "opentrack: datagram too long");
    return false;
  }
  double v[6];
  for (int i = 0; i < 6; ++i) {
    v[i] = littleEndianDouble(data + 8 * i);
    if (!std::isfinite(v[i])) {
      sink.reject("opentrack: non-finite value");
      return false;
    }
  }
  for (int i = 0; i < 3; ++i)
    if (std::fabs(v[i]) > 10000.0 || std::fabs(v[3 + i]) > 360.0) {
      sink.reject("opentrack: value out of range");
      return false;
    }
  if (!std::isfinite(arrivalTime)) {
    sink.reject("opentrack: no arrival time");
    return false;
  }
  TrackerMeasurement m;
  m.hostTime = m.arrivalTime = arrivalTime;
  m.body = 0;
  m.hasPosition = m.hasOrientation = true;
  m.trackerFromSensor.position = Vec3d(v[0], v[1], v[2]) * 0.01;
  const Quatd yaw = quatFromAxisAngle(Vec3d(0, 1, 0), v[3] * DEG);
  const Quatd pitch = quatFromAxisAngle(Vec3d(1, 0, 0), v[4] * DEG);
  const Quatd roll = quatFromAxisAngle(Vec3d(0, 0, 1), v[5] * DEG);
  m.trackerFromSensor.orientation = glm::normalize(yaw * pitch * roll);
  sink.push(m);
  return true;
}

}  // namespace cavern
