// TcpStream (timed connect, timed read, write-all) and TcpListener (loopback peers) over POSIX sockets.
#include "cavern/trackers/net/TcpSocket.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "SocketSupport.h"
#include "cavern/base/Error.h"

namespace cavern {
namespace {

bool resolve(const std::string& host, uint16_t port, sockaddr_in& out) {
  if (net::ipv4Address(host, port, out)) return true;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res) return false;
  std::memcpy(&out, res->ai_addr, sizeof out);
  out.sin_port = htons(port);
  ::freeaddrinfo(res);
  return true;
}

}  // namespace

TcpStream TcpStream::connect(const std::string& host, uint16_t port, double timeoutSeconds) {
  sockaddr_in a{};
  if (!resolve(host, port, a))
    throw Error("tcp connect " + host + ":" + std::to_string(port) + ": unknown host");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw Error(net::socketError("tcp socket for", host, port));
  TcpStream s(fd);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    if (errno != EINPROGRESS) throw Error(net::socketError("tcp connect", host, port));
    const int w = net::waitFor(fd, POLLOUT, timeoutSeconds);
    if (w == 0) throw Error("tcp connect " + host + ":" + std::to_string(port) + ": timed out");
    int err = 0;
    socklen_t len = sizeof err;
    if (w < 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0 || err != 0) {
      errno = err ? err : errno;
      throw Error(net::socketError("tcp connect", host, port));
    }
  }
  const int flags = ::fcntl(fd, F_GETFL);
  ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

TcpStream& TcpStream::operator=(TcpStream&& o) noexcept {
  if (this != &o) {
    close();
    mFd = o.mFd;
    o.mFd = -1;
  }
  return *this;
}

TcpStream::~TcpStream() { close(); }

void TcpStream::close() noexcept {
  if (mFd >= 0) ::close(mFd);
  mFd = -1;
}

uint16_t TcpStream::localPort() const { return net::boundPort(mFd); }

TcpStream::Read TcpStream::read(void* buffer, std::size_t capacity, double timeoutSeconds) const noexcept {
  Read r;
  if (mFd < 0) {
    r.status = ReadStatus::Error;
    return r;
  }
  const int w = net::waitFor(mFd, POLLIN, timeoutSeconds);
  if (w <= 0) {
    r.status = w == 0 ? ReadStatus::Timeout : ReadStatus::Error;
    return r;
  }
  const ssize_t n = ::recv(mFd, buffer, capacity, MSG_DONTWAIT);
  if (n == 0) {
    r.status = ReadStatus::Closed;
  } else if (n < 0) {
    r.status = (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? ReadStatus::Timeout : ReadStatus::Error;
  } else {
    r.status = ReadStatus::Data;
    r.size = static_cast<std::size_t>(n);
  }
  return r;
}

bool TcpStream::writeAll(const void* data, std::size_t size) const noexcept {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    if (mFd < 0) return false;
    const ssize_t n = ::send(mFd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

TcpListener TcpListener::listen(const std::string& address, uint16_t port) {
  sockaddr_in a{};
  if (!net::ipv4Address(address, port, a))
    throw Error("tcp listen " + address + ":" + std::to_string(port) + ": not an IPv4 address");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error(net::socketError("tcp socket for", address, port));
  TcpListener l(fd);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0)
    throw Error(net::socketError("tcp listen", address, port));
  return l;
}

TcpListener::~TcpListener() {
  if (mFd >= 0) ::close(mFd);
}

uint16_t TcpListener::localPort() const { return net::boundPort(mFd); }

TcpStream TcpListener::accept(double timeoutSeconds) const noexcept {
  if (mFd < 0 || net::waitFor(mFd, POLLIN, timeoutSeconds) <= 0) return TcpStream();
  const int fd = ::accept4(mFd, nullptr, nullptr, SOCK_CLOEXEC);
  return fd >= 0 ? TcpStream(fd) : TcpStream();
}

}  // namespace cavern
