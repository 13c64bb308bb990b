// UdpTransport: a bound UDP socket whose datagrams are the byte stream.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "pdr_driver/transport.h"

namespace pdr_driver {
namespace {

constexpr std::size_t kMaxDatagram = 65536;  // larger than any UDP payload

std::string errnoText(int e) { return std::string(std::strerror(e)); }

// A socket bound to addr; -1 with the reason in error.
int bindTo(const sockaddr* addr, socklen_t len, bool dual_stack, std::string& error) {
  const int fd = ::socket(addr->sa_family, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    error = "socket: " + errnoText(errno);
    return -1;
  }
  if (addr->sa_family == AF_INET6) {
    const int v6only = dual_stack ? 0 : 1;
    ::setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &v6only, sizeof v6only);
  }
  if (::bind(fd, addr, len) != 0) {
    error = "bind: " + errnoText(errno);
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

std::string UdpTransport::describe() const {
  const std::string host = address_.empty()                          ? "*"
                           : address_.find(':') != std::string::npos ? "[" + address_ + "]"
                                                                     : address_;
  return "udp " + host + ":" + std::to_string(bound_port_ ? bound_port_ : port_);
}

bool UdpTransport::write(const uint8_t*, std::size_t, std::string& error) {
  error = describe() + " only receives: nothing can be written to the module over it";
  return false;
}

void UdpTransport::close() {
  Transport::close();
  size_ = 0;
  handed_ = 0;
}

bool UdpTransport::open(std::string& error) {
  close();
  warnings_.clear();
  std::string why;
  sockaddr_in v4{};
  v4.sin_family = AF_INET;
  v4.sin_port = htons(static_cast<uint16_t>(port_));
  sockaddr_in6 v6{};
  v6.sin6_family = AF_INET6;
  v6.sin6_port = htons(static_cast<uint16_t>(port_));
  int fd = -1;
  if (address_.empty()) {
    // Every local address: an IPv6 socket that takes IPv4 too, or IPv4 alone without IPv6.
    v6.sin6_addr = in6addr_any;
    fd = bindTo(reinterpret_cast<sockaddr*>(&v6), sizeof v6, true, why);
    if (fd < 0) {
      v4.sin_addr.s_addr = htonl(INADDR_ANY);
      fd = bindTo(reinterpret_cast<sockaddr*>(&v4), sizeof v4, false, why);
    }
  } else if (::inet_pton(AF_INET, address_.c_str(), &v4.sin_addr) == 1) {
    fd = bindTo(reinterpret_cast<sockaddr*>(&v4), sizeof v4, false, why);
  } else if (::inet_pton(AF_INET6, address_.c_str(), &v6.sin6_addr) == 1) {
    fd = bindTo(reinterpret_cast<sockaddr*>(&v6), sizeof v6, true, why);
  } else {
    why = "not an IP address";
  }
  if (fd < 0) {
    error = describe() + ": " + why;
    return false;
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  bound_port_ = port_;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len) == 0) {
    bound_port_ =
        ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                          : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  }
  datagram_.resize(kMaxDatagram + 1);  // once: resizing per datagram would zero-fill 64 KiB
  fd_ = fd;
  return true;
}

long UdpTransport::read(uint8_t* buffer, std::size_t size, double timeout, std::string& error) {
  if (fd_ < 0) {
    error = "not open";
    return -1;
  }
  if (handed_ >= size_) {
    const int ready = waitReadable(timeout, error);
    if (ready <= 0) return ready;
    const ssize_t n = ::recv(fd_, datagram_.data(), kMaxDatagram, 0);
    if (n < 0) {
      size_ = 0;
      // ICMP errors reported on the socket (ECONNREFUSED) and no data: nothing to read.
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNREFUSED)
        return 0;
      error = "recv: " + errnoText(errno);
      close();
      return -1;
    }
    size_ = static_cast<std::size_t>(n);
    handed_ = 0;
    if (n == 0) return 0;  // an empty datagram: no bytes, not the end of anything
    ++datagrams_;
    const uint8_t last = datagram_[size_ - 1];
    if (line_end_ && last != '\n' && last != '\r') datagram_[size_++] = '\n';
  }
  const std::size_t n = std::min(size, size_ - handed_);
  std::memcpy(buffer, datagram_.data() + handed_, n);
  handed_ += n;
  return static_cast<long>(n);
}

}  // namespace pdr_driver
