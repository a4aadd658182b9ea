// Decoder for opentrack's "UDP over network" datagrams (six little-endian doubles) into a TrackerMeasurement.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cavern/trackers/Measurement.h"

namespace cavern {

inline constexpr std::size_t OPENTRACK_PACKET_SIZE = 48;  // double[6]

// A datagram is exactly 48 bytes: x, y, z (centimetres), yaw, pitch, roll (degrees), each an
// IEEE double in the sender's byte order, little-endian on every platform opentrack ships for
// (decoded as little-endian here on any host). No header, no sequence number, no time stamp.
// Measurement (body 0): position in metres (x, y, z / 100), orientation
// Ry(yaw) * Rx(pitch) * Rz(roll) (yaw about +y, pitch about +x, roll about +z, the order opentrack
// applies them); opentrack's signs are its own, so map them with the calibration's axis remap.
// hostTime = arrivalTime (no device clock). Any other size, a NaN/Inf value, an angle beyond
// +-360 degrees or a position beyond 100 m: sink.reject(why), false.
bool decodeOpenTrackDatagram(const uint8_t* data, std::size_t size, double arrivalTime, MeasurementSink& sink);

}  // namespace cavern
