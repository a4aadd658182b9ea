// VrpnDriver: connect, handshake (cookie, sender and type descriptions), read and decode, reconnect.
#include "VrpnDriver.h"

#include <chrono>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/trackers/net/TcpSocket.h"
#include "cavern/trackers/net/VrpnProtocol.h"

namespace cavern::net {

VrpnDriver::VrpnDriver(std::string device, std::string host, uint16_t port, std::optional<uint32_t> sensor,
                       double timeout, MeasurementSink& sink)
    : mDevice(std::move(device)), mHost(std::move(host)), mPort(port), mSensor(sensor), mTimeout(timeout),
      mSink(sink) {
  mThread = std::thread([this] { run(); });
}

VrpnDriver::~VrpnDriver() {
  mStop.store(true);
  if (mThread.joinable()) mThread.join();
}

std::string VrpnDriver::describe() const {
  std::string s = "vrpn " + mDevice + "@" + mHost + ":" + std::to_string(mPort);
  if (mSensor) s += " sensor " + std::to_string(*mSensor);
  return s;
}

TrackerDriverStats VrpnDriver::stats() const {
  TrackerDriverStats s;
  s.packetsReceived = mMessages.load();
  s.packetsRejected = mSink.rejected.load();
  s.measurements = mSink.measurements.load();
  s.connected = mConnected.load();
  s.connections = mConnections.load();
  std::lock_guard<std::mutex> lock(mProblemMutex);
  s.problem = mProblem;
  return s;
}

void VrpnDriver::setProblem(std::string p) {
  std::lock_guard<std::mutex> lock(mProblemMutex);
  mProblem = std::move(p);
}

void VrpnDriver::run() {
  std::vector<uint8_t> buffer(1 << 16);
  while (!mStop.load()) {
    TcpStream stream;
    try {
      stream = TcpStream::connect(mHost, mPort, 1.0);
    } catch (const Error& e) {
      setProblem(e.what());
      for (int i = 0; i < 5 && !mStop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    mLocalPort.store(stream.localPort());
    mConnections.fetch_add(1);
    // Our half of the handshake: cookie, then our sender and the types we use (ids are ours).
    std::string hello = vrpnCookie();
    hello += encodeVrpnDescription(VRPN_SENDER_DESCRIPTION, 0, mDevice);
    hello += encodeVrpnDescription(VRPN_TYPE_DESCRIPTION, 0, VRPN_TRACKER_POS_QUAT);
    if (!stream.writeAll(hello.data(), hello.size())) {
      setProblem("vrpn " + mHost + ":" + std::to_string(mPort) + ": connection closed during the handshake");
      continue;
    }
    VrpnStreamDecoder decoder(mDevice, mSensor);
    setProblem("");
    while (!mStop.load()) {
      const TcpStream::Read r = stream.read(buffer.data(), buffer.size(), mTimeout);
      if (r.status == TcpStream::ReadStatus::Timeout) continue;
      if (r.status != TcpStream::ReadStatus::Data) {
        setProblem("vrpn " + mHost + ":" + std::to_string(mPort) + ": server closed the connection");
        break;
      }
      const double arrival = hostSeconds();
      const uint64_t before = decoder.messages();
      const bool ok = decoder.feed(buffer.data(), r.size, arrival, mSink);
      mMessages.fetch_add(decoder.messages() - before);
      if (decoder.cookieSeen()) mConnected.store(true);
      if (!ok) {
        setProblem("vrpn " + mHost + ":" + std::to_string(mPort) + ": broken stream, reconnecting");
        break;
      }
    }
    mConnected.store(false);
    stream.close();
    for (int i = 0; i < 5 && !mStop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace cavern::net
