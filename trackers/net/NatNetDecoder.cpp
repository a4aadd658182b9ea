// NatNet 3.x frame-of-data decoding: a bounds-checked little-endian reader walking to the rigid bodies.
#include "cavern/trackers/net/NatNetDecoder.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

class Reader {
public:
  Reader(const uint8_t* p, std::size_t n) : mP(p), mN(n) {}
  bool ok = true;
  uint32_t u32() {
    if (!need(4)) return 0;
    const uint32_t v = uint32_t(mP[mPos]) | (uint32_t(mP[mPos + 1]) << 8) | (uint32_t(mP[mPos + 2]) << 16) |
                       (uint32_t(mP[mPos + 3]) << 24);
    mPos += 4;
    return v;
  }
  uint16_t u16() {
    if (!need(2)) return 0;
    const uint16_t v = static_cast<uint16_t>(mP[mPos] | (mP[mPos + 1] << 8));
    mPos += 2;
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  // A count that must fit in what is left, `each` bytes per item at least.
  uint32_t count(std::size_t each) {
    const uint32_t n = u32();
    if (ok && (n > 100000 || static_cast<std::size_t>(n) * each > mN - mPos)) ok = false;
    return ok ? n : 0;
  }
  void skip(std::size_t n) {
    if (need(n)) mPos += n;
  }
  void skipString() {
    if (!ok) return;
    const void* nul = std::memchr(mP + mPos, 0, mN - mPos);
    if (!nul) {
      ok = false;
      return;
    }
    mPos = static_cast<std::size_t>(static_cast<const uint8_t*>(nul) - mP) + 1;
  }

private:
  bool need(std::size_t n) {
    if (ok && n > mN - mPos) ok = false;
    return ok;
  }
  const uint8_t* mP;
  std::size_t mN;
  std::size_t mPos = 0;
};

}  // namespace

int decodeNatNetPacket(const uint8_t* data, std::size_t size, double arrivalTime, std::optional<uint32_t> body,
                       MeasurementSink& sink) {
  if (!std::isfinite(arrivalTime)) {
    sink.reject("natnet: no arrival time");
    return -1;
  }
  if (size < 4) {
    sink.reject("natnet: datagram shorter than its header");
    return -1;
  }
  Reader head(data, size);
  const uint16_t id = head.u16();
  const uint16_t bytes = head.u16();
  if (id != NATNET_FRAME_OF_DATA) return 0;  // server info, responses, ...: not poses
  if (static_cast<std::size_t>(bytes) + 4 > size) {
    sink.reject("natnet: frame shorter than its byte count");
    return -1;
  }
  Reader r(data + 4, bytes);
  (void)r.u32();  // frame number
  const uint32_t sets = r.count(5);
  for (uint32_t i = 0; i < sets && r.ok; ++i) {
    r.skipString();
    r.skip(12 * static_cast<std::size_t>(r.count(12)));
  }
  r.skip(12 * static_cast<std::size_t>(r.count(12)));  // legacy unlabelled markers
  const uint32_t bodies = r.count(38);
  std::vector<TrackerMeasurement> out;
  for (uint32_t i = 0; i < bodies && r.ok; ++i) {
    const uint32_t rid = r.u32();
    float v[7];
    for (float& f : v) f = r.f32();
    const float error = r.f32();
    const uint16_t params = r.u16();
    if (!r.ok) break;
    for (float f : v)
      if (!std::isfinite(f) || std::fabs(f) > 1e4f) {
        sink.reject("natnet: rigid body value not finite or out of range");
        return -1;
      }
    if (!std::isfinite(error)) {
      sink.reject("natnet: rigid body error not finite");
      return -1;
    }
    if (!(params & 1u)) continue;  // not tracked in this frame
    const std::optional<Quatd> q = normalizedRotation(Quatd(v[6], v[3], v[4], v[5]));
    if (!q) {
      sink.reject("natnet: zero quaternion");
      return -1;
    }
    TrackerMeasurement m;
    m.body = rid;
    m.hostTime = m.arrivalTime = arrivalTime;
    m.hasPosition = m.hasOrientation = true;
    m.trackerFromSensor.position = Vec3d(v[0], v[1], v[2]);
    m.trackerFromSensor.orientation = *q;
    out.push_back(m);
  }
  if (!r.ok) {
    sink.reject("natnet: truncated or malformed frame");
    return -1;
  }
  int pushed = 0;
  for (const TrackerMeasurement& m : out) {
    if (body && m.body != *body) continue;
    sink.push(m);
    ++pushed;
  }
  return pushed;
}

}  // namespace cavern
