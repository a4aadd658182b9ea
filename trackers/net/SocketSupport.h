// Private helpers shared by the socket wrappers: address parsing, poll with a timeout, errors.
#pragma once

#include <netinet/in.h>

#include <string>

namespace cavern::net {

// Fills `out` for a dotted IPv4 address; false if it is not one.
bool ipv4Address(const std::string& address, uint16_t port, sockaddr_in& out) noexcept;
// Waits for `events` on fd for at most timeoutSeconds (>= 0): 1 ready, 0 timeout, -1 error.
int waitFor(int fd, short events, double timeoutSeconds) noexcept;
// "what address:port: strerror(errno)".
std::string socketError(const std::string& what, const std::string& address, uint16_t port);
uint16_t boundPort(int fd);

}  // namespace cavern::net
