#include "pdr_sim/emulator/emulator_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace pdr_sim {
namespace {

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

PtyLink::~PtyLink() {
  PtyLink::close();  // no virtual dispatch in a destructor: this class's
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
}

std::string PtyLink::open() {
  close();
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0) throw std::runtime_error(errnoText("posix_openpt"));
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    const std::string e = errnoText("grantpt/unlockpt");
    close();
    throw std::runtime_error(e);
  }
  const char* name = ::ptsname(master_);
  if (name == nullptr) {
    close();
    throw std::runtime_error(errnoText("ptsname"));
  }
  std::string slave_name = name;
  // Raw from the start: bytes written before the driver configures the port must not pass
  // through a cooked line discipline (CR/LF translation, echo).
  slave_ = ::open(slave_name.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (slave_ < 0) {
    const std::string e = errnoText("open " + slave_name);
    close();
    throw std::runtime_error(e);
  }
  termios tio{};
  if (::tcgetattr(slave_, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(slave_, TCSANOW, &tio);
  }
  if (!link_path_.empty()) {
    const std::string tmp = link_path_ + ".tmp";
    ::unlink(tmp.c_str());
    if (::symlink(slave_name.c_str(), tmp.c_str()) != 0 ||
        ::rename(tmp.c_str(), link_path_.c_str()) != 0) {
      const std::string e = errnoText("link " + link_path_ + " -> " + slave_name);
      close();
      throw std::runtime_error(e);
    }
  }
  return slave_name;
}

void PtyLink::close() {
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  slave_ = master_ = -1;
}

void PtyLink::write(const uint8_t* data, std::size_t size) {
  if (master_ < 0) {
    bytes_lost_ += size;
    return;
  }
  const ssize_t n = ::write(master_, data, size);
  if (n < 0) {
    bytes_lost_ += size;  // EAGAIN: nobody reads and the terminal buffer is full
  } else if (static_cast<std::size_t>(n) < size) {
    bytes_lost_ += size - static_cast<std::size_t>(n);
  }
}

std::size_t PtyLink::read(uint8_t* data, std::size_t size) {
  if (master_ < 0) return 0;
  const ssize_t n = ::read(master_, data, size);  // the driver's writes to the slave side
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

TcpLink::~TcpLink() { TcpLink::close(); }  // no virtual dispatch in a destructor

std::string TcpLink::open() {
  close();
  listener_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  if (listener_ < 0) throw std::runtime_error(errnoText("socket"));
  const int yes = 1;
  ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port_));
  if (::inet_pton(AF_INET, host_.c_str(), &addr.sin_addr) != 1) {
    close();
    throw std::runtime_error("tcp: '" + host_ + "' is not an IPv4 address");
  }
  if (::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listener_, 1) != 0) {
    const std::string e = errnoText("tcp: bind/listen on " + host_ + ":" + std::to_string(port_));
    close();
    throw std::runtime_error(e);
  }
  return "tcp://" + host_ + ":" + std::to_string(port_);
}

void TcpLink::close() {
  if (client_ >= 0) ::close(client_);
  if (listener_ >= 0) ::close(listener_);
  client_ = listener_ = -1;
}

void TcpLink::acceptPending() {
  if (listener_ < 0 || client_ >= 0) return;
  client_ = ::accept4(listener_, nullptr, nullptr, SOCK_NONBLOCK);
}

void TcpLink::write(const uint8_t* data, std::size_t size) {
  acceptPending();
  if (client_ < 0) {
    bytes_lost_ += size;
    return;
  }
  const ssize_t n = ::send(client_, data, size, MSG_NOSIGNAL);
  if (n < 0) {
    bytes_lost_ += size;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {  // the client went away: wait for another
      ::close(client_);
      client_ = -1;
    }
  } else if (static_cast<std::size_t>(n) < size) {
    bytes_lost_ += size - static_cast<std::size_t>(n);
  }
}

std::size_t TcpLink::read(uint8_t* data, std::size_t size) {
  acceptPending();
  if (client_ < 0) return 0;
  const ssize_t n = ::recv(client_, data, size, MSG_DONTWAIT);
  if (n > 0) return static_cast<std::size_t>(n);
  if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) {  // the client went away
    ::close(client_);
    client_ = -1;
  }
  return 0;
}

}  // namespace pdr_sim
