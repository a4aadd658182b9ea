// UdpTrackerDriver: receives datagrams on its own thread, size-checks them and hands them to the protocol's decoder.
#include "UdpTrackerDriver.h"

namespace cavern::net {

UdpTrackerDriver::UdpTrackerDriver(std::string name, const std::string& bindAddress, uint16_t port, double timeout,
                                   std::size_t maxDatagram, DatagramDecoder decode, MeasurementSink& sink,
                                   const std::string& multicastGroup)
    : mName(std::move(name)), mSocket(UdpSocket::bind(bindAddress, port)), mTimeout(timeout),
      mBuffer(maxDatagram + 1), mDecode(std::move(decode)), mSink(sink) {
  mPort = mSocket.localPort();
  if (!multicastGroup.empty()) {
    mSocket.joinMulticast(multicastGroup, bindAddress);
    mName += " multicast " + multicastGroup;
  }
  // "dtrack udp 127.0.0.1:5000 body 1": the port actually bound (the spec may say 0).
  if (const std::size_t at = mName.find("%PORT%"); at != std::string::npos)
    mName.replace(at, 6, bindAddress + ":" + std::to_string(mPort));
  mThread = std::thread([this] { run(); });
}

UdpTrackerDriver::~UdpTrackerDriver() {
  mStop.store(true);
  if (mThread.joinable()) mThread.join();
}

TrackerDriverStats UdpTrackerDriver::stats() const {
  TrackerDriverStats s;
  s.packetsReceived = mPackets.load();
  s.packetsRejected = mSink.rejected.load();
  s.measurements = mSink.measurements.load();
  s.connected = true;
  return s;
}

void UdpTrackerDriver::run() {
  const std::size_t maxDatagram = mBuffer.size() - 1;
  while (!mStop.load(std::memory_order_relaxed)) {
    const UdpReceive r = mSocket.receive(mBuffer.data(), mBuffer.size(), mTimeout);
    if (r.status != UdpReceive::Status::Datagram) continue;  // timeout, or an error retried next turn
    const double arrival = hostSeconds();
    mPackets.fetch_add(1, std::memory_order_relaxed);
    if (r.truncated() || r.size > maxDatagram) {
      mSink.reject("udp: datagram larger than the protocol allows");
      continue;
    }
    mDecode(mBuffer.data(), r.size, arrival, mSink);
  }
}

}  // namespace cavern::net
