// The VRPN wire protocol as far as a tracker client needs it: cookie, message framing, descriptions, Pos_Quat.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "cavern/trackers/Measurement.h"

namespace cavern {

// From vrpn_Connection.C (VRPN 07.35): both peers first write a 24-byte cookie, the 16-byte magic
// "vrpn: ver. 07.35", two spaces and the remote-log mode digit ('0': none), NUL-padded. A peer
// accepts any cookie that matches the magic through its last '.' (minor versions interoperate).
inline constexpr const char* VRPN_MAGIC = "vrpn: ver. 07.35";
inline constexpr std::size_t VRPN_COOKIE_SIZE = 24;
// Every message after the cookie: a 24-byte header of big-endian 32-bit words (total length =
// 24 + payload length, unpadded; time seconds; time microseconds; sender id; type id; sequence
// number, padding to 8) and the payload, padded with zeros to a multiple of 8 bytes.
inline constexpr std::size_t VRPN_HEADER_SIZE = 24;
inline constexpr std::size_t VRPN_MAX_PAYLOAD = 64000;  // vrpn_CONNECTION_TCP_BUFLEN
// System message types (negative). A description's header sender field is the id being
// described; its payload is a big-endian int32 length (name length + 1) and the NUL-terminated name.
inline constexpr int32_t VRPN_SENDER_DESCRIPTION = -1;
inline constexpr int32_t VRPN_TYPE_DESCRIPTION = -2;
inline constexpr int32_t VRPN_UDP_DESCRIPTION = -3;
inline constexpr int32_t VRPN_LOG_DESCRIPTION = -4;
inline constexpr int32_t VRPN_DISCONNECT_MESSAGE = -5;
inline constexpr int32_t VRPN_MAX_ID = 2000;  // vrpn_CONNECTION_MAX_XLATION_TABLE_SIZE
// vrpn_Tracker::encode_to: int32 sensor, int32 padding, float64 pos[3] (metres), float64 quat[4]
// (x, y, z, w), all big-endian: 64 bytes. The time is the message header's.
inline constexpr const char* VRPN_TRACKER_POS_QUAT = "vrpn_Tracker Pos_Quat";
inline constexpr std::size_t VRPN_POS_QUAT_SIZE = 64;

std::string vrpnCookie();  // the 24 bytes this client writes
// True when `cookie` (24 bytes) is a VRPN 07.x cookie.
bool vrpnCookieCompatible(std::string_view cookie) noexcept;

struct VrpnHeader {
  uint32_t length = 0;  // 24 + payload length
  uint32_t seconds = 0, microseconds = 0;
  int32_t sender = 0, type = 0;
  uint32_t sequence = 0;
};

std::string encodeVrpnMessage(int32_t type, int32_t sender, uint32_t seconds, uint32_t microseconds,
                              std::string_view payload, uint32_t sequence = 0);
std::string encodeVrpnDescription(int32_t systemType, int32_t id, std::string_view name);
std::string encodeVrpnPosQuat(int32_t sensor, const double position[3], const double quatXyzw[4]);

// Decodes a 64-byte Pos_Quat payload; false if the size is wrong.
bool decodeVrpnPosQuat(std::string_view payload, int32_t& sensor, double position[3], double quatXyzw[4]) noexcept;

// The receiving half of a VRPN connection as a byte-stream state machine: the peer's cookie,
// then messages. Learns the peer's sender and type names from its descriptions and turns
// "vrpn_Tracker Pos_Quat" messages from `device` into measurements (body = sensor; deviceTime =
// the header time, seconds; hostTime = arrivalTime). Other senders, types and system messages are
// skipped. A broken stream (bad cookie, impossible length, bad description) cannot be resynchronised:
// feed() rejects once and returns false from then on (the caller reconnects with a fresh decoder).
// A bad tracker payload (size, NaN, zero quaternion, out of range) is one reject and is skipped.
class VrpnStreamDecoder {
public:
  VrpnStreamDecoder(std::string device, std::optional<uint32_t> sensor) : mDevice(std::move(device)), mSensor(sensor) {}
  bool feed(const uint8_t* data, std::size_t size, double arrivalTime, MeasurementSink& sink);
  bool failed() const noexcept { return mFailed; }
  bool cookieSeen() const noexcept { return mCookieSeen; }
  uint64_t messages() const noexcept { return mMessages; }

private:
  bool fail(const char* why, MeasurementSink& sink);
  bool handle(const VrpnHeader& h, std::string_view payload, double arrivalTime, MeasurementSink& sink);

  std::string mDevice;
  std::optional<uint32_t> mSensor;
  std::string mBuffer;  // bytes not yet consumed
  bool mCookieSeen = false;
  bool mFailed = false;
  uint64_t mMessages = 0;
  std::map<int32_t, std::string> mSenders, mTypes;  // the peer's ids
};

}  // namespace cavern
