// Private: the VRPN tracker client driver: TCP connection, handshake, Pos_Quat stream, reconnects, on its own thread.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "CountingSink.h"
#include "cavern/trackers/net/TrackerDriver.h"

namespace cavern::net {

// The client side of a VRPN connection over TCP (the "tcp://" way of vrpn_Connection, no UDP
// lob): connect to host:port, write the cookie, read the server's, describe our sender (the
// device name) and the types we use, then decode the server's descriptions and tracker messages.
// When the server goes away or sends a broken stream, the driver reconnects (every 0.25 s).
class VrpnDriver final : public TrackerDriver {
public:
  VrpnDriver(std::string device, std::string host, uint16_t port, std::optional<uint32_t> sensor, double timeout,
             MeasurementSink& sink);
  ~VrpnDriver() override;
  TrackerDriverStats stats() const override;
  std::string describe() const override;
  uint16_t localPort() const override { return mLocalPort.load(); }

private:
  void run();
  void setProblem(std::string p);

  std::string mDevice, mHost;
  uint16_t mPort;
  std::optional<uint32_t> mSensor;
  double mTimeout;
  CountingSink mSink;
  std::atomic<uint64_t> mMessages{0}, mConnections{0};
  std::atomic<bool> mConnected{false}, mStop{false};
  std::atomic<uint16_t> mLocalPort{0};
  mutable std::mutex mProblemMutex;
  std::string mProblem;
  std::thread mThread;
};

}  // namespace cavern::net
