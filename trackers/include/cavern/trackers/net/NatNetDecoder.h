// Decoder for OptiTrack NatNet 3.x frame-of-data datagrams (rigid bodies only) into TrackerMeasurements.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "cavern/trackers/Measurement.h"

namespace cavern {

inline constexpr uint16_t NATNET_FRAME_OF_DATA = 7;
inline constexpr std::size_t NATNET_MAX_PACKET = 65507;

// Layout (little-endian), as the NatNet SDK 3.1 PacketClient unpacks it for NatNet 3.x:
//   uint16 message id (7), uint16 payload bytes,
//   int32 frame number,
//   int32 marker-set count, each: NUL-terminated name, int32 n, n x float32[3],
//   int32 legacy unlabelled marker count, each float32[3],
//   int32 rigid-body count, each: int32 id, float32 x y z (metres), float32 qx qy qz qw,
//                                 float32 mean marker error, int16 params (bit 0: tracked),
//   ... skeletons, labelled markers, force plates, devices, time stamps (not read).
// NatNet 2.x (marker lists inline in each rigid body) and 4.1+ (byte counts before each section)
// differ and are not decoded. Other message ids are ignored (false, no rejection). Rigid bodies
// not tracked in the frame are skipped. hostTime = arrivalTime. A frame whose counts or strings
// run past the datagram, with a non-finite value or a zero quaternion: one sink.reject(why),
// nothing pushed, -1. Returns the number pushed; `body`: only that rigid-body id.
int decodeNatNetPacket(const uint8_t* data, std::size_t size, double arrivalTime, std::optional<uint32_t> body,
                       MeasurementSink& sink);

}  // namespace cavern
