// Byte transports of the driver (POSIX, no ROS): a tty (serial adapter, /dev/rfcomm*, a
// pseudo-terminal), a direct Bluetooth RFCOMM socket, a Bluetooth Low Energy GATT characteristic's
// notifications (through BlueZ on the system D-Bus), a TCP connection, or a UDP port listened on
// (phone streaming apps).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct sd_bus;  // libsystemd's D-Bus client (BleGattTransport)
struct sd_bus_slot;

namespace pdr_driver {

// The notify characteristic of WitMotion's BLE modules (WT901BLECL, BWT901BLECL5.0, WT9011DCL...;
// service 0000ffe5-...), which carries their 20-byte 0x55 0x61 frames. Note the vendor's base
// ...-00805f9a34fb, not Bluetooth's ...-00805f9b34fb.
extern const char* const kWitmotionBleNotifyUuid;
// Their write characteristic (same service), which takes the module's 5-byte commands.
extern const char* const kWitmotionBleWriteUuid;

struct PortSpec {
  enum class Kind { kTty, kRfcomm, kBle, kTcp, kUdp };
  Kind kind = Kind::kTty;
  std::string path;                                   // tty: device path
  int baud = 115200;                                  // tty: line speed [bit/s]
  std::string address;                                // rfcomm, ble: AA:BB:CC:DD:EE:FF
  int channel = 1;                                    // rfcomm: 1..30
  std::string notify_uuid = kWitmotionBleNotifyUuid;  // ble: 128-bit UUID, lower case
  std::string write_uuid = kWitmotionBleWriteUuid;    // ble: 128-bit UUID, lower case
  std::string adapter;  // ble: BlueZ adapter (hci0, ...); empty = whichever knows the device
  std::string host;     // tcp: host to connect to; udp: local address to bind (empty = any)
  int tcp_port = 0;     // tcp, udp: 1..65535
  // udp: a datagram that does not end with a line end gets one (set for text protocols, so a
  // datagram always ends its last line; binary protocols get the bytes unchanged).
  bool datagram_line_end = false;
  std::string describe() const;
};

// Accepted forms: `/dev/ttyUSB0` (any absolute path), `serial:///dev/rfcomm0?baud=115200`,
// `rfcomm://AA:BB:CC:DD:EE:FF/1`, `ble://AA:BB:CC:DD:EE:FF` (options `?notify=<128-bit UUID>`,
// `&write=<128-bit UUID>`, `&adapter=hci0`), `tcp://host:port` (`tcp://[::1]:port` for IPv6),
// `udp://:port` (listen on every local address, IPv4 and IPv6), `udp://0.0.0.0:port`,
// `udp://[::]:port` or `udp://<local address>:port` (numeric addresses only).
// Returns false with a message naming the URL and what is wrong.
bool parsePortUrl(const std::string& url, PortSpec& spec, std::string& error);

// Baud rates the tty transport supports.
bool isSupportedBaud(int baud);

class Transport {
 public:
  virtual ~Transport() = default;
  // Opens (connects); false with the reason in error. Settings a device refuses that are not
  // needed to read (an rfcomm tty refusing the line speed) are reported in warnings(), not errors.
  virtual bool open(std::string& error) = 0;
  virtual void close();
  virtual bool isOpen() const { return fd_ >= 0; }
  // Waits up to timeout [s] for bytes. Returns the count read (> 0), 0 on timeout, or -1 when the
  // link failed or closed (the transport is then closed and error says why).
  virtual long read(uint8_t* buffer, std::size_t size, double timeout, std::string& error);
  // Writes all bytes (module commands, e.g. witmotion_commands.h); false with the reason.
  virtual bool write(const uint8_t* data, std::size_t size, std::string& error);
  const std::vector<std::string>& warnings() const { return warnings_; }
  virtual std::string describe() const = 0;

 protected:
  // Waits up to timeout [s] until fd_ is readable: 1 readable, 0 not (timeout, signal), -1 failed
  // or hung up (then closed, error says why).
  int waitReadable(double timeout, std::string& error);
  int fd_ = -1;
  std::vector<std::string> warnings_;
};

class TtyTransport : public Transport {
 public:
  TtyTransport(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}
  ~TtyTransport() override { close(); }
  bool open(std::string& error) override;
  std::string describe() const override { return "tty " + path_; }

 private:
  std::string path_;
  int baud_;
};

class RfcommTransport : public Transport {
 public:
  RfcommTransport(std::string address, int channel, double connect_timeout = 10.0)
      : address_(std::move(address)), channel_(channel), connect_timeout_(connect_timeout) {}
  ~RfcommTransport() override { close(); }
  bool open(std::string& error) override;
  std::string describe() const override;

 private:
  std::string address_;
  int channel_;
  double connect_timeout_;
};

// A BLE device's GATT characteristic through BlueZ (bluetoothd) on the system D-Bus
// (DBUS_SYSTEM_BUS_ADDRESS when set): open() finds the device by address among BlueZ's objects
// (it must be known to BlueZ: paired or seen in a scan, e.g. `bluetoothctl scan le`), connects it
// if it is not connected, waits until its services are resolved, and acquires the notify
// characteristic (org.bluez.GattCharacteristic1.AcquireNotify): each read is then one
// notification's bytes, as a serial link would have delivered them. Where BlueZ refuses that
// (a characteristic that indicates instead of notifying, or one another client already holds),
// it subscribes with StartNotify and reads the values from the bus's PropertiesChanged signals
// instead. The link is lost when the device disconnects (the notify socket hangs up, or the
// device's Connected turns false). write() sends the bytes as one value to the write
// characteristic (GattCharacteristic1.WriteValue; type "request", acknowledged by the device,
// where the characteristic has the write flag, else "command" for write-without-response); a
// device without it, or one not writable, fails write() only, not open(). Errors name the
// address, the characteristic and what BlueZ said.
class BleGattTransport : public Transport {
 public:
  BleGattTransport(std::string address, std::string notify_uuid, std::string adapter,
                   std::string write_uuid = kWitmotionBleWriteUuid, double connect_timeout = 20.0);
  ~BleGattTransport() override;
  bool open(std::string& error) override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0 || subscribed_; }
  long read(uint8_t* buffer, std::size_t size, double timeout, std::string& error) override;
  bool write(const uint8_t* data, std::size_t size, std::string& error) override;
  std::string describe() const override;
  // True when open() fell back to StartNotify (values from PropertiesChanged signals).
  bool readsSignals() const { return subscribed_; }

 private:
  // open()'s steps; each says what failed in error, open() adds the address and closes.
  bool connectDevice(std::string& device, std::string& error);
  bool findCharacteristic(const std::string& device, std::string& characteristic,
                          std::string& error);
  bool startNotifications(const std::string& characteristic, const std::string& device,
                          std::string& error);
  bool subscribe(const std::string& characteristic, const std::string& device, std::string& error);
  // Notes the write characteristic among the device's (path and WriteValue type, or why not).
  void noteWriteCharacteristic(const std::string& path, const std::vector<std::string>& flags);
  std::string address_, notify_uuid_, adapter_, write_uuid_;
  double connect_timeout_;
  std::string write_path_;     // the write characteristic's object ("" when none)
  std::string write_type_;     // "request" or "command"
  std::string write_problem_;  // why there is none to write to (set by open())
  ::sd_bus* bus_ = nullptr;    // kept open while notifying: BlueZ ties the session to this client
  ::sd_bus_slot* value_slot_ = nullptr;
  ::sd_bus_slot* device_slot_ = nullptr;
  bool subscribed_ = false;      // StartNotify: the values come as signals
  bool disconnected_ = false;    // the device's Connected went false while subscribed
  std::vector<uint8_t> values_;  // signalled bytes not yet read
  std::size_t values_read_ = 0;  // of values_, handed out already
};

class TcpTransport : public Transport {
 public:
  TcpTransport(std::string host, int port, double connect_timeout = 5.0)
      : host_(std::move(host)), port_(port), connect_timeout_(connect_timeout) {}
  ~TcpTransport() override { close(); }
  bool open(std::string& error) override;
  std::string describe() const override;

 private:
  std::string host_;
  int port_;
  double connect_timeout_;
};

// Listens on a local UDP port; the datagrams of any sender, in order of arrival, are the byte
// stream. "Open" is bound: nothing tells whether a sender exists, so silence is the node's
// ~timeout as for the other links. A datagram larger than the caller's buffer is handed over in
// several reads (nothing is cut off); an empty datagram is ignored.
class UdpTransport : public Transport {
 public:
  UdpTransport(std::string local_address, int port, bool datagram_line_end)
      : address_(std::move(local_address)), port_(port), line_end_(datagram_line_end) {}
  ~UdpTransport() override { close(); }
  bool open(std::string& error) override;
  void close() override;
  long read(uint8_t* buffer, std::size_t size, double timeout, std::string& error) override;
  // Refused: the port only listens (nothing tells where a sender is).
  bool write(const uint8_t* data, std::size_t size, std::string& error) override;
  std::string describe() const override;
  // The port actually bound (differs from the requested one only when that was 0).
  int boundPort() const { return bound_port_; }
  uint64_t datagrams() const { return datagrams_; }

 private:
  std::string address_;
  int port_;
  bool line_end_;
  int bound_port_ = 0;
  uint64_t datagrams_ = 0;
  std::vector<uint8_t> datagram_;  // receive buffer, allocated once at open (+ 1 for a line end)
  std::size_t size_ = 0;           // bytes of the current datagram in it (+ line end)
  std::size_t handed_ = 0;         // bytes of it already returned
};

std::unique_ptr<Transport> makeTransport(const PortSpec& spec);

}  // namespace pdr_driver
