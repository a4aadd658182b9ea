// A connected IPv4 TCP stream (client side) and a loopback listener, with timed reads (POSIX sockets).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cavern {

class TcpStream {
public:
  enum class ReadStatus { Data, Timeout, Closed, Error };
  struct Read {
    ReadStatus status = ReadStatus::Timeout;
    std::size_t size = 0;
  };

  TcpStream() = default;
  // Connects to host:port (a name or a dotted address; IPv4), waiting at most timeoutSeconds.
  // Throws cavern::Error naming the host, port and the system's reason.
  static TcpStream connect(const std::string& host, uint16_t port, double timeoutSeconds);

  TcpStream(TcpStream&& o) noexcept : mFd(o.mFd) { o.mFd = -1; }
  TcpStream& operator=(TcpStream&& o) noexcept;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;
  ~TcpStream();

  bool open() const noexcept { return mFd >= 0; }
  void close() noexcept;
  uint16_t localPort() const;
  // Waits up to timeoutSeconds for bytes and reads what is there (at most capacity); never throws.
  Read read(void* buffer, std::size_t capacity, double timeoutSeconds) const noexcept;
  // Writes everything (blocking, no SIGPIPE); false when the peer is gone.
  bool writeAll(const void* data, std::size_t size) const noexcept;

private:
  friend class TcpListener;
  explicit TcpStream(int fd) : mFd(fd) {}
  int mFd = -1;
};

// A listening socket (for scripted peers in tests and loopback tools).
class TcpListener {
public:
  // Throws cavern::Error when the address cannot be bound.
  static TcpListener listen(const std::string& address, uint16_t port);
  TcpListener(TcpListener&& o) noexcept : mFd(o.mFd) { o.mFd = -1; }
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  ~TcpListener();
  uint16_t localPort() const;
  // Waits up to timeoutSeconds for a connection; a closed stream (open() false) on timeout.
  TcpStream accept(double timeoutSeconds) const noexcept;

private:
  explicit TcpListener(int fd) : mFd(fd) {}
  int mFd = -1;
};

}  // namespace cavern
