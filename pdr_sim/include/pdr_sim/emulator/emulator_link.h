// Where the emulated module's bytes go: a pseudo-terminal (what /dev/rfcomm0 looks like to the
// driver) or a TCP server (a Wi-Fi serial bridge). POSIX, ROS-free.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace pdr_sim {

class EmulatorLink {
 public:
  virtual ~EmulatorLink() = default;
  // Brings the link up; returns a description ("/dev/pts/5", "tcp://127.0.0.1:5760") or throws
  // std::runtime_error with the reason.
  virtual std::string open() = 0;
  virtual void close() = 0;
  // Sends what the peer can take; bytes it cannot take now are lost (as a UART overruns) and
  // counted. Never blocks.
  virtual void write(const uint8_t* data, std::size_t size) = 0;
  // What the peer (the driver) wrote and is waiting, up to `size` bytes; 0 when nothing is.
  // Never blocks.
  virtual std::size_t read(uint8_t* data, std::size_t size) = 0;
  virtual bool isOpen() const = 0;
  uint64_t bytesLost() const { return bytes_lost_; }

 protected:
  uint64_t bytes_lost_ = 0;
};

// A pseudo-terminal in raw mode. With a non-empty `link_path`, a symbolic link at that path
// points at the slave device (replaced atomically on every open), so a driver can be started
// with a fixed port name. The emulator keeps the slave open itself, so the terminal stays raw
// and alive while the driver reconnects.
class PtyLink : public EmulatorLink {
 public:
  explicit PtyLink(std::string link_path) : link_path_(std::move(link_path)) {}
  ~PtyLink() override;
  std::string open() override;
  void close() override;
  void write(const uint8_t* data, std::size_t size) override;
  std::size_t read(uint8_t* data, std::size_t size) override;
  bool isOpen() const override { return master_ >= 0; }

 private:
  std::string link_path_;
  int master_ = -1;
  int slave_ = -1;
};

// A TCP server on `host:port` that streams to one client at a time.
class TcpLink : public EmulatorLink {
 public:
  TcpLink(std::string host, int port) : host_(std::move(host)), port_(port) {}
  ~TcpLink() override;
  std::string open() override;
  void close() override;
  void write(const uint8_t* data, std::size_t size) override;
  std::size_t read(uint8_t* data, std::size_t size) override;
  bool isOpen() const override { return listener_ >= 0; }

 private:
  void acceptPending();
  std::string host_;
  int port_;
  int listener_ = -1;
  int client_ = -1;
};

}  // namespace pdr_sim
