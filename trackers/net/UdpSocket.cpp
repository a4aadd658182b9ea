// UdpSocket: bind, timed receive with truncation detection (MSG_TRUNC), send.
#include "cavern/trackers/net/UdpSocket.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "SocketSupport.h"
#include "cavern/base/Error.h"

namespace cavern {

UdpSocket UdpSocket::bind(const std::string& address, uint16_t port) {
  sockaddr_in a{};
  if (!net::ipv4Address(address, port, a))
    throw Error("udp bind " + address + ":" + std::to_string(port) + ": not an IPv4 address (write e.g. 127.0.0.1)");
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error(net::socketError("udp socket for", address, port));
  UdpSocket s(fd);
  // No SO_REUSEADDR: on Linux it would let a second receiver share the port and split the stream.
  const int rcvbuf = 1 << 20;  // room for bursts while the thread is descheduled
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw Error(net::socketError("udp bind", address, port) + " (is another program using the port?)");
  return s;
}

UdpSocket UdpSocket::sender() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error(net::socketError("udp socket for", "sending", 0));
  return UdpSocket(fd);
}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (mFd >= 0) ::close(mFd);
    mFd = o.mFd;
    o.mFd = -1;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (mFd >= 0) ::close(mFd);
}

void UdpSocket::joinMulticast(const std::string& group, const std::string& interfaceAddress) {
  sockaddr_in g{}, i{};
  if (!net::ipv4Address(group, 0, g) || !net::ipv4Address(interfaceAddress, 0, i))
    throw Error("udp multicast " + group + ": not an IPv4 address");
  ip_mreq req{};
  req.imr_multiaddr = g.sin_addr;
  req.imr_interface = i.sin_addr;
  if (::setsockopt(mFd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &req, sizeof req) != 0)
    throw Error(net::socketError("udp join multicast group", group, 0));
}

uint16_t UdpSocket::localPort() const { return net::boundPort(mFd); }

UdpReceive UdpSocket::receive(void* buffer, std::size_t capacity, double timeoutSeconds) const noexcept {
  UdpReceive r;
  if (mFd < 0) {
    r.status = UdpReceive::Status::Error;
    return r;
  }
  const int w = net::waitFor(mFd, POLLIN, timeoutSeconds);
  if (w <= 0) {
    r.status = w == 0 ? UdpReceive::Status::Timeout : UdpReceive::Status::Error;
    return r;
  }
  // MSG_TRUNC (Linux): the return value is the datagram's real length even when it did not fit.
  const ssize_t n = ::recv(mFd, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    r.status = (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? UdpReceive::Status::Timeout
                                                                           : UdpReceive::Status::Error;
    return r;
  }
  r.status = UdpReceive::Status::Datagram;
  r.fullSize = static_cast<std::size_t>(n);
  r.size = r.fullSize < capacity ? r.fullSize : capacity;
  return r;
}

bool UdpSocket::sendTo(const std::string& address, uint16_t port, const void* data, std::size_t size) const noexcept {
  sockaddr_in a{};
  if (mFd < 0 || !net::ipv4Address(address, port, a)) return false;
  return ::sendto(mFd, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) == static_cast<ssize_t>(size);
}

}  // namespace cavern
