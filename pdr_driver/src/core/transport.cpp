#include "pdr_driver/transport.h"

#include <arpa/inet.h>
#include <bluetooth/bluetooth.h>
#include <bluetooth/rfcomm.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace pdr_driver {
namespace {

std::string errnoText(int e) { return std::string(std::strerror(e)); }

int pollMs(double seconds) {
  if (seconds <= 0) return 0;
  return static_cast<int>(std::ceil(seconds * 1000.0));
}

speed_t speedOf(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    default:
      return B0;
  }
}

// Waits for a non-blocking connect() to finish.
bool finishConnect(int fd, double timeout, std::string& error) {
  pollfd p{fd, POLLOUT, 0};
  const int r = ::poll(&p, 1, pollMs(timeout));
  if (r == 0) {
    error = "connect timed out";
    return false;
  }
  if (r < 0) {
    error = "poll: " + errnoText(errno);
    return false;
  }
  int so_error = 0;
  socklen_t len = sizeof so_error;
  if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len) < 0) so_error = errno;
  if (so_error != 0) {
    error = "connect: " + errnoText(so_error);
    return false;
  }
  return true;
}

}  // namespace

void Transport::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int Transport::waitReadable(double timeout, std::string& error) {
  if (fd_ < 0) {
    error = "not open";
    return -1;
  }
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, pollMs(timeout));
  if (r < 0) {
    if (errno == EINTR) return 0;
    error = "poll: " + errnoText(errno);
    close();
    return -1;
  }
  if (r == 0) return 0;
  if ((p.revents & POLLIN) == 0) {
    error = (p.revents & POLLHUP) ? "hang-up (the other end closed)" : "device error";
    close();
    return -1;
  }
  return 1;
}

long Transport::read(uint8_t* buffer, std::size_t size, double timeout, std::string& error) {
  const int ready = waitReadable(timeout, error);
  if (ready <= 0) return ready;
  const ssize_t n = ::read(fd_, buffer, size);
  if (n > 0) return static_cast<long>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  error = n == 0 ? "end of stream (the other end closed)" : "read: " + errnoText(errno);
  close();
  return -1;
}

bool Transport::write(const uint8_t* data, std::size_t size, std::string& error) {
  std::size_t done = 0;
  while (done < size) {
    if (fd_ < 0) {
      error = "not open";
      return false;
    }
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0) {
        error = "write timed out";
        return false;
      }
    } else {
      error = "write: " + errnoText(errno);
      return false;
    }
  }
  return true;
}

bool TtyTransport::open(std::string& error) {
  close();
  warnings_.clear();
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "open " + path_ + ": " + errnoText(errno);
    return false;
  }
  fd_ = fd;
  // Raw 8N1 at the requested speed. An rfcomm tty (and some USB bridges) refuse or ignore part
  // of this; the bytes flow anyway, so a refusal is a warning, not a failure.
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    warnings_.push_back(path_ + ": not a terminal (" + errnoText(errno) +
                        "); reading it without line settings");
    return true;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = speedOf(baud_);
  if (speed == B0 || ::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) {
    warnings_.push_back(path_ + ": line speed " + std::to_string(baud_) + " not settable");
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    warnings_.push_back(path_ + ": tcsetattr refused (" + errnoText(errno) +
                        "), using the device's own settings");
  }
  ::tcflush(fd, TCIFLUSH);
  return true;
}

std::string RfcommTransport::describe() const {
  return "rfcomm " + address_ + " channel " + std::to_string(channel_);
}

bool RfcommTransport::open(std::string& error) {
  close();
  warnings_.clear();
  const int fd = ::socket(AF_BLUETOOTH, SOCK_STREAM | SOCK_CLOEXEC, BTPROTO_RFCOMM);
  if (fd < 0) {
    error = "rfcomm socket: " + errnoText(errno) + " (is Bluetooth available?)";
    return false;
  }
  sockaddr_rc addr{};
  addr.rc_family = AF_BLUETOOTH;
  addr.rc_channel = static_cast<uint8_t>(channel_);
  if (::str2ba(address_.c_str(), &addr.rc_bdaddr) != 0) {
    ::close(fd);
    error = "bad Bluetooth address " + address_;
    return false;
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 && errno != EINPROGRESS &&
      errno != EAGAIN) {
    error = "rfcomm connect " + address_ + ": " + errnoText(errno);
    ::close(fd);
    return false;
  }
  std::string why;
  if (!finishConnect(fd, connect_timeout_, why)) {
    error = "rfcomm " + address_ + "/" + std::to_string(channel_) + ": " + why;
    ::close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

std::string TcpTransport::describe() const { return "tcp " + host_ + ":" + std::to_string(port_); }

bool TcpTransport::open(std::string& error) {
  close();
  warnings_.clear();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  const std::string port = std::to_string(port_);
  const int rc = ::getaddrinfo(host_.c_str(), port.c_str(), &hints, &list);
  if (rc != 0) {
    error = "tcp " + host_ + ": " + ::gai_strerror(rc);
    return false;
  }
  std::string last = "no address";
  for (addrinfo* a = list; a != nullptr; a = a->ai_next) {
    const int fd =
        ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) {
      last = errnoText(errno);
      continue;
    }
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0 && errno != EINPROGRESS) {
      last = "connect: " + errnoText(errno);
      ::close(fd);
      continue;
    }
    if (!finishConnect(fd, connect_timeout_, last)) {
      ::close(fd);
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
    break;
  }
  ::freeaddrinfo(list);
  if (fd_ < 0) {
    error = "tcp " + host_ + ":" + port + ": " + last;
    return false;
  }
  return true;
}

std::unique_ptr<Transport> makeTransport(const PortSpec& spec) {
  switch (spec.kind) {
    case PortSpec::Kind::kTty:
      return std::make_unique<TtyTransport>(spec.path, spec.baud);
    case PortSpec::Kind::kRfcomm:
      return std::make_unique<RfcommTransport>(spec.address, spec.channel);
    case PortSpec::Kind::kBle:
      return std::make_unique<BleGattTransport>(spec.address, spec.notify_uuid, spec.adapter,
                                                spec.write_uuid);
    case PortSpec::Kind::kTcp:
      return std::make_unique<TcpTransport>(spec.host, spec.tcp_port);
    case PortSpec::Kind::kUdp:
      return std::make_unique<UdpTransport>(spec.host, spec.tcp_port, spec.datagram_line_end);
  }
  return nullptr;
}

}  // namespace pdr_driver
