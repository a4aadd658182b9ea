// Decoder for ART DTrack2/DTRACK3 ASCII UDP packets (fr, ts, ts2, 6d, 6df, 6df2, 3d) into TrackerMeasurements.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "cavern/trackers/Measurement.h"

namespace cavern {

// Body ids in measurements: a 6d body keeps its DTrack id (0, 1, ...); a Flystick (6df/6df2)
// is DTRACK_FLYSTICK_BODY + its id, a single marker (3d) DTRACK_MARKER_BODY + its id.
inline constexpr uint32_t DTRACK_FLYSTICK_BODY = 1000;
inline constexpr uint32_t DTRACK_MARKER_BODY = 2000;
// Datagrams larger than this are not DTrack frames (the SDK's receive buffer is 32 KiB).
inline constexpr std::size_t DTRACK_MAX_PACKET = 65507;

// Decodes one datagram (one frame; lines end in CR and/or LF; blocks in [...], extra values in a
// block ignored, unknown line tags ignored). Positions are millimetres, converted to metres; the
// rotation matrix b0..b8 is column-wise (R = [[b0 b3 b6],[b1 b4 b7],[b2 b5 b8]], sensor -> tracker).
// Bodies with quality < 0 (not tracked) are skipped. `ts` (seconds since midnight) or `ts2`
// (Unix seconds + microseconds) becomes deviceTime; ts2's latency (microseconds) becomes latency,
// and hostTime = arrivalTime - latency (arrivalTime when there is none).
// The whole packet is checked before anything is pushed: a malformed or truncated known line, a
// non-finite number, a matrix that is not a rotation or a packet with no DTrack line at all is
// one sink.reject(why) and nothing is pushed. Returns the number of measurements pushed, or -1
// when the packet was rejected. `body`: push only that body id (all when empty).
int decodeDTrackPacket(std::string_view packet, double arrivalTime, std::optional<uint32_t> body,
                       MeasurementSink& sink);

}  // namespace cavern
