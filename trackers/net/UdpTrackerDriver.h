// Private: the driver for datagram protocols (DTrack, opentrack, NatNet): a bound UDP socket and a receive thread.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "CountingSink.h"
#include "cavern/trackers/net/TrackerDriver.h"
#include "cavern/trackers/net/UdpSocket.h"

namespace cavern::net {

// decode(bytes, size, arrivalTime, sink): one datagram; pushes or rejects through the sink.
using DatagramDecoder = std::function<void(const uint8_t*, std::size_t, double, MeasurementSink&)>;

class UdpTrackerDriver final : public TrackerDriver {
public:
  // Binds (throws cavern::Error) and starts the thread. maxDatagram: larger ones are rejected.
  // "%PORT%" in name becomes address:port as bound.
  UdpTrackerDriver(std::string name, const std::string& bindAddress, uint16_t port, double timeout,
                   std::size_t maxDatagram, DatagramDecoder decode, MeasurementSink& sink,
                   const std::string& multicastGroup = "");
  ~UdpTrackerDriver() override;
  TrackerDriverStats stats() const override;
  std::string describe() const override { return mName; }
  uint16_t localPort() const override { return mPort; }

private:
  void run();

  std::string mName;
  UdpSocket mSocket;
  uint16_t mPort = 0;
  double mTimeout;
  std::vector<uint8_t> mBuffer;
  DatagramDecoder mDecode;
  CountingSink mSink;
  std::atomic<uint64_t> mPackets{0};
  std::atomic<uint64_t> mTransportRejects{0};
  std::atomic<bool> mStop{false};
  std::thread mThread;
};

}  // namespace cavern::net
