#include "ehsa/hil/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace ehsa::hil {

namespace {

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  a.sin_addr.s_addr = htonl(e.address);
  return a;
}

Endpoint from_sockaddr(const sockaddr_in& a) {
  Endpoint e;
  e.address = ntohl(a.sin_addr.s_addr);
  e.port = ntohs(a.sin_port);
  return e;
}

}  // namespace

UdpError::UdpError(const std::string& call, int err)
    : std::runtime_error(call + ": " + std::strerror(err) + " (errno " + std::to_string(err) + ")"),
      errno_(err) {}

std::string Endpoint::to_string() const {
  return std::to_string((address >> 24) & 0xFFu) + "." + std::to_string((address >> 16) & 0xFFu) +
         "." + std::to_string((address >> 8) & 0xFFu) + "." + std::to_string(address & 0xFFu) +
         ":" + std::to_string(port);
}

Endpoint parse_endpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  const auto bad = [&text]() { return UdpError("'" + text + "': bad endpoint, expected HOST:PORT"); };
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size()) throw bad();
  std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  if (host == "localhost") host = "127.0.0.1";
  in_addr addr{};
  if (inet_pton(AF_INET, host.c_str(), &addr) != 1) throw bad();
  unsigned long port = 0;
  for (char c : port_text) {
    if (c < '0' || c > '9') throw bad();
    port = port * 10 + static_cast<unsigned long>(c - '0');
    if (port > 65535) throw bad();
  }
  Endpoint e;
  e.address = ntohl(addr.s_addr);
  e.port = static_cast<std::uint16_t>(port);
  return e;
}

UdpSocket::UdpSocket(const Endpoint& local, int receive_buffer_bytes) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw UdpError("socket", errno);
  if (receive_buffer_bytes > 0) {
    // Best effort: the kernel caps it at net.core.rmem_max; a smaller queue is not an error.
    (void)::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes,
                       sizeof receive_buffer_bytes);
  }
  const sockaddr_in a = to_sockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw UdpError("bind " + local.to_string(), err);
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw UdpError("getsockname", err);
  }
  local_ = from_sockaddr(bound);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), local_(o.local_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    local_ = o.local_;
  }
  return *this;
}

bool UdpSocket::send_to(const std::uint8_t* data, std::size_t size, const Endpoint& to) {
  const sockaddr_in a = to_sockaddr(to);
  for (;;) {
    const ssize_t n =
        ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    if (n >= 0) return true;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return false;
    // A previous datagram to a closed port comes back as ECONNREFUSED on the next call on
    // Linux: the peer is not there (yet); the datagram is lost like on a real network.
    if (errno == ECONNREFUSED) return false;
    throw UdpError("sendto " + to.to_string(), errno);
  }
}

std::optional<Datagram> UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity,
                                           int timeout_ms) {
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    // MSG_TRUNC: recvfrom returns the datagram's real length even when it did not fit, so an
    // oversized datagram is seen as such instead of as a plausible-looking prefix.
    const ssize_t n = ::recvfrom(fd_, buffer, capacity, MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &len);
    if (n >= 0) {
      Datagram d;
      d.size = static_cast<std::size_t>(n);
      d.truncated = d.size > capacity;
      d.from = from_sockaddr(from);
      return d;
    }
    if (errno == EINTR) continue;
    if (errno == ECONNREFUSED) continue;  // ICMP error of an earlier send: not a datagram
    if (errno != EAGAIN && errno != EWOULDBLOCK) throw UdpError("recvfrom", errno);
    if (timeout_ms <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw UdpError("poll", errno);
    }
    if (r == 0) return std::nullopt;
    timeout_ms = 0;  // data is there: one more recvfrom, no second wait
  }
}

}  // namespace ehsa::hil
