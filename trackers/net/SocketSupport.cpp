// Address parsing, timed poll and error text shared by the UDP and TCP wrappers.
#include "SocketSupport.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace cavern::net {

bool ipv4Address(const std::string& address, uint16_t port, sockaddr_in& out) noexcept {
  std::memset(&out, 0, sizeof out);
  out.sin_family = AF_INET;
  out.sin_port = htons(port);
  return inet_pton(AF_INET, address.c_str(), &out.sin_addr) == 1;
}

int waitFor(int fd, short events, double timeoutSeconds) noexcept {
  pollfd p{fd, events, 0};
  const int ms = !(timeoutSeconds > 0.0) ? 0 : timeoutSeconds > 3600.0 ? 3600000
                                              : static_cast<int>(std::ceil(timeoutSeconds * 1000.0));
  for (;;) {
    const int r = ::poll(&p, 1, ms);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return -1;
    if (r == 0) return 0;
    return 1;
  }
}

std::string socketError(const std::string& what, const std::string& address, uint16_t port) {
  return what + " " + address + ":" + std::to_string(port) + ": " + std::strerror(errno);
}

uint16_t boundPort(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (fd < 0 || ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

}  // namespace cavern::net
