// The driver interface: a running receiver (socket + thread) that decodes a tracker's reports into a MeasurementSink.
#pragma once

#include <cstdint>
#include <string>

namespace cavern {

struct TrackerDriverStats {
  uint64_t packetsReceived = 0;   // datagrams / messages read from the transport
  uint64_t packetsRejected = 0;   // malformed, truncated or unusable ones (each also a sink.reject)
  uint64_t measurements = 0;      // measurements pushed into the sink
  bool connected = false;         // stream-based transports (VRPN): handshake done, peer still there
  uint64_t connections = 0;       // stream-based transports: connections made (reconnects count)
  std::string problem;            // the transport's last error ("" when none), for messages
};

// A driver owns its transport and one receive thread. It starts receiving in its constructor
// (which throws cavern::Error when the socket cannot be opened or bound) and stops and joins the
// thread in its destructor. The sink must outlive the driver. Nothing is thrown on the thread:
// bad input is counted and handed to sink.reject(why); transport errors are retried.
class TrackerDriver {
public:
  virtual ~TrackerDriver() = default;
  virtual TrackerDriverStats stats() const = 0;
  virtual std::string describe() const = 0;  // e.g. "dtrack udp 127.0.0.1:5000 body 1"
  // The local port actually bound / connected from (useful when the spec asked for port 0).
  virtual uint16_t localPort() const = 0;
};

}  // namespace cavern
