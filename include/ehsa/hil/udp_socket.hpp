#pragma once
// RAII UDP socket for the HIL links (host only: POSIX, may throw). IPv4; the HIL tools bind to
// the loopback address unless told otherwise. Port 0 binds an ephemeral port; local_port()
// reports the one the kernel chose. Receives wait with poll() up to a timeout and never block
// beyond it; errors throw UdpError naming the call and errno.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace ehsa::hil {

class UdpError : public std::runtime_error {
 public:
  UdpError(const std::string& call, int err);
  explicit UdpError(const std::string& message) : std::runtime_error(message) {}
  int error_number() const noexcept { return errno_; }

 private:
  int errno_ = 0;
};

// IPv4 address (host byte order) and port.
struct Endpoint {
  std::uint32_t address = 0x7F000001u;  ///< 127.0.0.1
  std::uint16_t port = 0;
  std::string to_string() const;
  bool operator==(const Endpoint& o) const noexcept {
    return address == o.address && port == o.port;
  }
};

// "HOST:PORT" with HOST a dotted IPv4 address or "localhost"; throws UdpError("... : bad
// endpoint") on anything else (no name resolution: the HIL links are local by design).
Endpoint parse_endpoint(const std::string& text);

struct Datagram {
  std::size_t size = 0;    ///< bytes the datagram had (may exceed the buffer: see truncated)
  bool truncated = false;  ///< larger than the buffer; only the first capacity bytes stored
  Endpoint from;
};

class UdpSocket {
 public:
  // Binds to `local` (loopback, ephemeral port by default). receive_buffer_bytes: SO_RCVBUF
  // request, so a burst (or a flood of garbage) does not overflow the kernel queue.
  explicit UdpSocket(const Endpoint& local = Endpoint{},
                     int receive_buffer_bytes = 4 * 1024 * 1024);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;

  std::uint16_t local_port() const noexcept { return local_.port; }
  const Endpoint& local() const noexcept { return local_; }

  // Sends one datagram. Returns false if the kernel queue is full (EAGAIN/ENOBUFS: the
  // datagram is dropped, as the network would); throws UdpError on any other failure.
  bool send_to(const std::uint8_t* data, std::size_t size, const Endpoint& to);

  // Waits up to timeout_ms (0: poll only) for one datagram; nullopt on timeout.
  std::optional<Datagram> receive(std::uint8_t* buffer, std::size_t capacity, int timeout_ms);

 private:
  int fd_ = -1;
  Endpoint local_;
};

}  // namespace ehsa::hil
