// VRPN wire protocol: cookie, big-endian message framing with 8-byte padding, descriptions and tracker Pos_Quat decoding.
#include "cavern/trackers/net/VrpnProtocol.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

uint32_t be32(const char* p) noexcept {
  const auto* u = reinterpret_cast<const uint8_t*>(p);
  return (uint32_t(u[0]) << 24) | (uint32_t(u[1]) << 16) | (uint32_t(u[2]) << 8) | uint32_t(u[3]);
}
double beDouble(const char* p) noexcept {
  const uint64_t bits = (uint64_t(be32(p)) << 32) | be32(p + 4);
  return std::bit_cast<double>(bits);
}
void put32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}
void putDouble(std::string& s, double d) {
  const uint64_t bits = std::bit_cast<uint64_t>(d);
  put32(s, static_cast<uint32_t>(bits >> 32));
  put32(s, static_cast<uint32_t>(bits));
}
std::size_t padded(std::size_t n) { return (n + 7) & ~std::size_t(7); }

}  // namespace

std::string vrpnCookie() {
  std::string c = std::string(VRPN_MAGIC) + "  0";
  c.resize(VRPN_COOKIE_SIZE, '\0');
  return c;
}

bool vrpnCookieCompatible(std::string_view cookie) noexcept {
  // Everything through the magic's last '.' must match ("vrpn: ver. 07.").
  const std::string_view magic(VRPN_MAGIC);
  const std::size_t major = magic.rfind('.') + 1;
  return cookie.size() >= VRPN_COOKIE_SIZE && cookie.substr(0, major) == magic.substr(0, major);
}

std::string encodeVrpnMessage(int32_t type, int32_t sender, uint32_t seconds, uint32_t microseconds,
                              std::string_view payload, uint32_t sequence) {
  std::string s;
  s.reserve(VRPN_HEADER_SIZE + padded(payload.size()));
  put32(s, static_cast<uint32_t>(VRPN_HEADER_SIZE + payload.size()));
  put32(s, seconds);
  put32(s, microseconds);
  put32(s, static_cast<uint32_t>(sender));
  put32(s, static_cast<uint32_t>(type));
  put32(s, sequence);
  s.append(payload);
  s.resize(VRPN_HEADER_SIZE + padded(payload.size()), '\0');
  return s;
}

std::string encodeVrpnDescription(int32_t systemType, int32_t id, std::string_view name) {
  std::string payload;
  put32(payload, static_cast<uint32_t>(name.size() + 1));
  payload.append(name);
  payload.push_back('\0');
  return encodeVrpnMessage(systemType, id, 0, 0, payload);
}

std::string encodeVrpnPosQuat(int32_t sensor, const double position[3], const double quatXyzw[4]) {
  std::string p;
  put32(p, static_cast<uint32_t>(sensor));
  put32(p, static_cast<uint32_t>(sensor));  // padding: encode_to repeats the sensor
  for (int i = 0; i < 3; ++i) putDouble(p, position[i]);
  for (int i = 0; i < 4; ++i) putDouble(p, quatXyzw[i]);
  return p;
}

bool decodeVrpnPosQuat(std::string_view payload, int32_t& sensor, double position[3], double quatXyzw[4]) noexcept {
  if (payload.size() != VRPN_POS_QUAT_SIZE) return false;
  sensor = static_cast<int32_t>(be32(payload.data()));
  for (int i = 0; i < 3; ++i) position[i] = beDouble(payload.data() + 8 + 8 * i);
  for (int i = 0; i < 4; ++i) quatXyzw[i] = beDouble(payload.data() + 32 + 8 * i);
  return true;
}

bool VrpnStreamDecoder::fail(const char* why, MeasurementSink& sink) {
  if (!mFailed) sink.reject(why);
  mFailed = true;
  mBuffer.clear();
  return false;
}

bool VrpnStreamDecoder::feed(const uint8_t* data, std::size_t size, double arrivalTime, MeasurementSink& sink) {
  if (mFailed) return false;
  mBuffer.append(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0;
  if (!mCookieSeen) {
    if (mBuffer.size() < VRPN_COOKIE_SIZE) return true;
    if (!vrpnCookieCompatible(std::string_view(mBuffer).substr(0, VRPN_COOKIE_SIZE)))
      return fail("vrpn: peer is not a VRPN 07 server (bad cookie)", sink);
    mCookieSeen = true;
    pos = VRPN_COOKIE_SIZE;
  }
  while (mBuffer.size() - pos >= VRPN_HEADER_SIZE) {
    const char* p = mBuffer.data() + pos;
    VrpnHeader h;
    h.length = be32(p);
    h.seconds = be32(p + 4);
    h.microseconds = be32(p + 8);
    h.sender = static_cast<int32_t>(be32(p + 12));
    h.type = static_cast<int32_t>(be32(p + 16));
    h.sequence = be32(p + 20);
    if (h.length < VRPN_HEADER_SIZE || h.length - VRPN_HEADER_SIZE > VRPN_MAX_PAYLOAD)
      return fail("vrpn: impossible message length", sink);
    const std::size_t payloadSize = h.length - VRPN_HEADER_SIZE;
    const std::size_t total = VRPN_HEADER_SIZE + padded(payloadSize);
    if (mBuffer.size() - pos < total) break;  // wait for the rest
    ++mMessages;
    if (!handle(h, std::string_view(p + VRPN_HEADER_SIZE, payloadSize), arrivalTime, sink)) return false;
    pos += total;
  }
  mBuffer.erase(0, pos);
  return true;
}

bool VrpnStreamDecoder::handle(const VrpnHeader& h, std::string_view payload, double arrivalTime, MeasurementSink& sink) {
  if (h.type == VRPN_SENDER_DESCRIPTION || h.type == VRPN_TYPE_DESCRIPTION) {
    if (h.sender < 0 || h.sender >= VRPN_MAX_ID || payload.size() < 4) return fail("vrpn: bad description", sink);
    const uint32_t len = be32(payload.data());
    if (len < 1 || len > payload.size() - 4 || len > 1000) return fail("vrpn: bad description length", sink);
    std::string_view name = payload.substr(4, len);
    if (const std::size_t nul = name.find('\0'); nul != std::string_view::npos) name = name.substr(0, nul);
    (h.type == VRPN_SENDER_DESCRIPTION ? mSenders : mTypes)[h.sender] = std::string(name);
    return true;
  }
  if (h.type < 0) return true;  // UDP, log, disconnect and other system messages: not needed over TCP
  const auto sender = mSenders.find(h.sender);
  const auto type = mTypes.find(h.type);
  if (sender == mSenders.end() || type == mTypes.end()) return true;  // not described (yet): skipped, as VRPN does
  if (sender->second != mDevice || type->second != VRPN_TRACKER_POS_QUAT) return true;
  int32_t sensor = 0;
  double pos[3], q[4];
  if (!decodeVrpnPosQuat(payload, sensor, pos, q)) {
    sink.reject("vrpn: Pos_Quat payload is not 64 bytes");
    return true;
  }
  if (sensor < 0) {
    sink.reject("vrpn: negative sensor");
    return true;
  }
  for (double v : pos)
    if (!(std::fabs(v) < 1e4)) {
      sink.reject("vrpn: position not finite or beyond 10 km");
      return true;
    }
  const std::optional<Quatd> orientation = normalizedRotation(Quatd(q[3], q[0], q[1], q[2]));
  if (!orientation) {
    sink.reject("vrpn: quaternion not finite or zero");
    return true;
  }
  if (h.microseconds >= 1000000u) {
    sink.reject("vrpn: time stamp microseconds out of range");
    return true;
  }
  if (mSensor && static_cast<uint32_t>(sensor) != *mSensor) return true;
  TrackerMeasurement m;
  m.hostTime = m.arrivalTime = arrivalTime;
  m.deviceTime = static_cast<double>(h.seconds) + static_cast<double>(h.microseconds) * 1e-6;
  m.body = static_cast<uint32_t>(sensor);
  m.hasPosition = m.hasOrientation = true;
  m.trackerFromSensor.position = Vec3d(pos[0], pos[1], pos[2]);
  m.trackerFromSensor.orientation = *orientation;
  sink.push(m);
  return true;
}

}  // namespace cavern
