// A bound IPv4 UDP socket with a timed receive that reports truncated datagrams (POSIX sockets).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cavern {

struct UdpReceive {
  enum class Status { Datagram, Timeout, Error };
  Status status = Status::Timeout;
  std::size_t size = 0;        // bytes stored in the buffer (<= capacity)
  std::size_t fullSize = 0;    // the datagram's real size (> size when it was truncated)
  bool truncated() const noexcept { return fullSize > size; }
};

class UdpSocket {
public:
  UdpSocket() = default;
  // Binds to address:port (dotted IPv4, "127.0.0.1" for loopback; port 0: any free port).
  // Throws cavern::Error naming the address, port and the system's reason.
  static UdpSocket bind(const std::string& address, uint16_t port);
  // An unbound socket for sending (tests, senders).
  static UdpSocket sender();

  UdpSocket(UdpSocket&& o) noexcept : mFd(o.mFd) { o.mFd = -1; }
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  bool open() const noexcept { return mFd >= 0; }
  uint16_t localPort() const;
  // Joins an IPv4 multicast group on the bound interface (dtrack/natnet multicast streams).
  // Throws cavern::Error naming the group.
  void joinMulticast(const std::string& group, const std::string& interfaceAddress);
  // Waits up to timeoutSeconds for one datagram; never throws.
  UdpReceive receive(void* buffer, std::size_t capacity, double timeoutSeconds) const noexcept;
  // Sends one datagram to address:port; false on failure.
  bool sendTo(const std::string& address, uint16_t port, const void* data, std::size_t size) const noexcept;

private:
  explicit UdpSocket(int fd) : mFd(fd) {}
  int mFd = -1;
};

}  // namespace cavern
