// BleGattTransport against BlueZ's D-Bus API as fake_bluez.py serves it on a private bus (no
// Bluetooth controller here, so the real bluetoothd has no device to show): connecting, the
// WitMotion frames it notifies decoded as sent (through the notify socket and through
// PropertiesChanged signals), a hang-up and the reconnection, and the errors that name what is
// missing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pdr_driver/transport.h"
#include "pdr_driver/witmotion.h"

namespace pdr_driver {
namespace {

constexpr const char* kAddress = "C8:2E:47:10:20:30";

// fake_bluez.py with its private bus, stopped at the end of the test.
class FakeBluez {
 public:
  explicit FakeBluez(const std::string& options) {
    dir_ = std::filesystem::temp_directory_path() /
           ("pdr_ble_" + std::to_string(::getpid()) + "_" + std::to_string(++count_));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    const std::string bus = (dir_ / "bus").string();
    log_ = (dir_ / "log").string();
    const std::string ready = (dir_ / "ready").string();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const std::string cmd = std::string("exec /usr/bin/python3 ") + PDR_FAKE_BLUEZ + " --bus " +
                              bus + " --log " + log_ + " " + options + " > " + ready + " 2> " +
                              (dir_ / "stderr").string();
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Up to 20 s for "ready" (python and a dbus-daemon starting on a loaded machine).
    for (int i = 0; i < 200 && !isReady(ready); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ready_ = isReady(ready);
    ::setenv("DBUS_SYSTEM_BUS_ADDRESS", ("unix:path=" + bus).c_str(), 1);
  }
  ~FakeBluez() {
    if (pid_ > 0) {
      ::kill(-pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    ::unsetenv("DBUS_SYSTEM_BUS_ADDRESS");
    // The fake waits for its bus daemon, which removes its socket file on the way out; should
    // the fake have died before it could (a signal before its handler was set), that removal
    // races this one, and a destructor must not throw.
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  bool ready() const { return ready_; }
  std::string stderrText() const { return slurp((dir_ / "stderr").string()); }
  // The fake's log: "connect", "frame,<9 raw values>", "hangup" lines.
  std::vector<std::string> logLines() const {
    std::vector<std::string> lines;
    std::istringstream in(slurp(log_));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }

 private:
  static bool isReady(const std::string& path) {
    return slurp(path).find("ready") != std::string::npos;
  }
  static std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  static inline int count_ = 0;
  std::filesystem::path dir_;
  std::string log_;
  pid_t pid_ = -1;
  bool ready_ = false;
};

// Reads until `frames` samples are decoded or the link fails (then *failed holds the error).
std::vector<ImuSample> readSamples(Transport& t, std::size_t frames, std::string* failed,
                                   std::vector<long>* packet_sizes = nullptr) {
  WitmotionParser parser;
  std::vector<ImuSample> samples;
  std::vector<Message> out;
  uint8_t buf[4096];
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (samples.size() < frames && std::chrono::steady_clock::now() < give_up) {
    std::string error;
    const long n = t.read(buf, sizeof buf, 0.1, error);
    if (n < 0) {
      *failed = error;
      break;
    }
    if (n == 0) continue;
    if (packet_sizes) packet_sizes->push_back(n);
    out.clear();
    parser.feed(buf, static_cast<std::size_t>(n), out);
    for (const auto& m : out)
      if (const auto* s = std::get_if<ImuSample>(&m)) samples.push_back(*s);
  }
  return samples;
}

// The raw values the fake sent, in order.
std::vector<std::vector<int>> sentFrames(const FakeBluez& fake) {
  std::vector<std::vector<int>> frames;
  for (const auto& line : fake.logLines()) {
    if (line.rfind("frame,", 0) != 0) continue;
    std::vector<int> raw;
    std::istringstream in(line.substr(6));
    for (std::string v; std::getline(in, v, ',');) raw.push_back(std::stoi(v));
    frames.push_back(raw);
  }
  return frames;
}

// WitMotion's BLE data frame, as its protocol document defines it: int16 / 32768 x 16 g,
// x 2000 deg/s (written out here, not taken from the parser).
void expectDecodedAsSent(const std::vector<ImuSample>& got,
                         const std::vector<std::vector<int>>& sent, std::size_t first_sent) {
  ASSERT_LE(first_sent + got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    const auto& raw = sent[first_sent + i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(got[i].accel[k], raw[k] / 32768.0 * 16.0 * 9.80665, 1e-9) << "sample " << i;
      EXPECT_NEAR(got[i].gyro[k], raw[3 + k] / 32768.0 * 2000.0 * M_PI / 180.0, 1e-9)
          << "sample " << i;
    }
  }
}

TEST(BleGattTransport, ConnectsReadsEveryNotificationAndReconnectsAfterAHangUp) {
  FakeBluez fake("--frames 40 --rate 200");
  ASSERT_TRUE(fake.ready()) << fake.stderrText();
  PortSpec spec;
  std::string error;
  ASSERT_TRUE(parsePortUrl(std::string("ble://") + kAddress, spec, error)) << error;
  const auto transport = makeTransport(spec);
  ASSERT_TRUE(transport->open(error)) << error;
  EXPECT_EQ(fake.logLines().front(), "connect");  // it was not connected: Connect was called
  std::string failed;
  std::vector<long> sizes;
  const auto first = readSamples(*transport, 40, &failed, &sizes);
  ASSERT_EQ(first.size(), 40u) << failed;
  for (long n : sizes) EXPECT_EQ(n, 20) << "one notification, one 20-byte frame, per read";
  expectDecodedAsSent(first, sentFrames(fake), 0);
  // The fake hangs up after its 40 frames: the link is reported lost, not silence.
  readSamples(*transport, 1, &failed);
  EXPECT_FALSE(failed.empty());
  EXPECT_FALSE(transport->isOpen());
  // The driver's reconnect: open again, and the stream goes on where it was.
  ASSERT_TRUE(transport->open(error)) << error;
  const auto second = readSamples(*transport, 40, &failed);
  ASSERT_EQ(second.size(), 40u) << failed;
  expectDecodedAsSent(second, sentFrames(fake), 40);
}

TEST(BleGattTransport, SeveralFramesInOneNotificationAndAnAlreadyConnectedDevice) {
  FakeBluez fake("--connected 1 --frames-per-notification 3 --frames 30");
  ASSERT_TRUE(fake.ready()) << fake.stderrText();
  BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
  std::string error;
  ASSERT_TRUE(t.open(error)) << error;
  std::string failed;
  const auto samples = readSamples(t, 30, &failed);
  ASSERT_EQ(samples.size(), 30u) << failed;
  expectDecodedAsSent(samples, sentFrames(fake), 0);
  for (const auto& line : fake.logLines()) EXPECT_NE(line, "connect") << "connected already";
}

// Where BlueZ will not hand out the notify socket (an indicating characteristic; one another
// client holds), the values come as PropertiesChanged signals: the same frames, the same
// hang-up, the same reconnection.
void readThroughSignals(const std::string& options, const std::string& refusal) {
  FakeBluez fake(options + " --frames 40 --rate 200");
  ASSERT_TRUE(fake.ready()) << fake.stderrText();
  BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
  std::string error;
  ASSERT_TRUE(t.open(error)) << error;
  EXPECT_TRUE(t.readsSignals());
  ASSERT_EQ(t.warnings().size(), 1u);
  EXPECT_NE(t.warnings()[0].find("AcquireNotify refused (" + refusal), std::string::npos)
      << t.warnings()[0];
  std::string failed;
  const auto first = readSamples(t, 40, &failed);
  ASSERT_EQ(first.size(), 40u) << failed;
  expectDecodedAsSent(first, sentFrames(fake), 0);
  readSamples(t, 1, &failed);
  EXPECT_NE(failed.find("the device disconnected"), std::string::npos) << failed;
  EXPECT_FALSE(t.isOpen());
  ASSERT_TRUE(t.open(error)) << error;
  const auto second = readSamples(t, 40, &failed);
  ASSERT_EQ(second.size(), 40u) << failed;
  expectDecodedAsSent(second, sentFrames(fake), 40);
}

TEST(BleGattTransport, AnIndicatingCharacteristicIsReadFromSignals) {
  readThroughSignals("--flags read,indicate", "org.bluez.Error.NotSupported");
}

TEST(BleGattTransport, ANotifySocketHeldElsewhereIsReadFromSignals) {
  readThroughSignals("--refuse-acquire", "org.bluez.Error.NotPermitted");
}

TEST(BleGattTransport, ErrorsNameTheDeviceTheCharacteristicAndTheBus) {
  std::string error;
  {
    FakeBluez fake("");
    ASSERT_TRUE(fake.ready()) << fake.stderrText();
    BleGattTransport unknown("AA:BB:CC:DD:EE:FF", kWitmotionBleNotifyUuid, "");
    EXPECT_FALSE(unknown.open(error));
    EXPECT_NE(error.find("AA:BB:CC:DD:EE:FF"), std::string::npos) << error;
    EXPECT_NE(error.find("BlueZ knows no such device"), std::string::npos) << error;
    EXPECT_NE(error.find(kAddress), std::string::npos) << "lists the known devices: " << error;
    BleGattTransport other_adapter(kAddress, kWitmotionBleNotifyUuid, "hci1");
    EXPECT_FALSE(other_adapter.open(error));
    EXPECT_NE(error.find("on hci1"), std::string::npos) << error;
    const std::string wrong = "6e400003-b5a3-f393-e0a9-e50e24dcca9e";
    BleGattTransport no_such(kAddress, wrong, "");
    EXPECT_FALSE(no_such.open(error));
    EXPECT_NE(error.find("no characteristic " + wrong), std::string::npos) << error;
    EXPECT_NE(error.find(kWitmotionBleNotifyUuid), std::string::npos)
        << "lists the device's characteristics: " << error;
  }
  {
    FakeBluez fake("--flags read,write");
    ASSERT_TRUE(fake.ready()) << fake.stderrText();
    BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
    EXPECT_FALSE(t.open(error));
    EXPECT_NE(error.find("neither notifies nor indicates"), std::string::npos) << error;
  }
  {
    FakeBluez fake("--no-bluez");
    ASSERT_TRUE(fake.ready()) << fake.stderrText();
    BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
    EXPECT_FALSE(t.open(error));
    EXPECT_NE(error.find("is bluetoothd running?"), std::string::npos) << error;
  }
  ::setenv("DBUS_SYSTEM_BUS_ADDRESS", "unix:path=/nonexistent/pdr_bus", 1);
  BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
  EXPECT_FALSE(t.open(error));
  EXPECT_NE(error.find("cannot reach the system D-Bus"), std::string::npos) << error;
  ::unsetenv("DBUS_SYSTEM_BUS_ADDRESS");
}

// The fake's log without the frames: connect, acquire, write,<hex>,<type>, hangup...
std::vector<std::string> events(const FakeBluez& fake) {
  std::vector<std::string> out;
  for (const auto& line : fake.logLines())
    if (line.rfind("frame,", 0) != 0) out.push_back(line);
  return out;
}

// A WitMotion module's unlock and output-rate commands (its protocol: FF AA 69 88 B5, then RRATE
// 0x03 = 0x09, 100 Hz), written out here.
const std::vector<std::vector<uint8_t>> kCommands = {{0xFF, 0xAA, 0x69, 0x88, 0xB5},
                                                     {0xFF, 0xAA, 0x03, 0x09, 0x00}};

TEST(BleGattTransport, CommandsReachTheWriteCharacteristicInOrderOnEveryConnection) {
  FakeBluez fake("--frames 20 --rate 200");
  ASSERT_TRUE(fake.ready()) << fake.stderrText();
  BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
  std::string error, failed;
  for (int connection = 0; connection < 2; ++connection) {
    ASSERT_TRUE(t.open(error)) << error;
    for (const auto& c : kCommands) ASSERT_TRUE(t.write(c.data(), c.size(), error)) << error;
    ASSERT_EQ(readSamples(t, 20, &failed).size(), 20u) << failed;
    failed.clear();
    readSamples(t, 1, &failed);  // the hang-up
    EXPECT_FALSE(failed.empty());
  }
  // The characteristic has the write flag: acknowledged writes ("request"). (Where the fake's
  // hang-up falls among the writes depends on the machine's load: left out of the order.)
  std::vector<std::string> got = events(fake);
  const auto hangups = std::count(got.begin(), got.end(), "hangup");
  got.erase(std::remove(got.begin(), got.end(), "hangup"), got.end());
  const std::vector<std::string> expected = {
      "connect", "acquire", "write,ffaa6988b5,request", "write,ffaa030900,request",
      "connect", "acquire", "write,ffaa6988b5,request", "write,ffaa030900,request"};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(hangups, 2);
}

TEST(BleGattTransport, WriteWithoutResponseAndWriteErrorsNameTheCharacteristic) {
  std::string error;
  {
    FakeBluez fake("--write-flags write-without-response");
    ASSERT_TRUE(fake.ready()) << fake.stderrText();
    BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
    ASSERT_TRUE(t.open(error)) << error;
    ASSERT_TRUE(t.write(kCommands[1].data(), kCommands[1].size(), error)) << error;
    const auto e = events(fake);
    EXPECT_NE(std::find(e.begin(), e.end(), "write,ffaa030900,command"), e.end());
  }
  {
    FakeBluez fake("--write-flags read");
    ASSERT_TRUE(fake.ready()) << fake.stderrText();
    BleGattTransport t(kAddress, kWitmotionBleNotifyUuid, "");
    ASSERT_TRUE(t.open(error)) << "reading needs no write characteristic: " << error;
    EXPECT_FALSE(t.write(kCommands[1].data(), kCommands[1].size(), error));
    EXPECT_NE(error.find(std::string("characteristic ") + kWitmotionBleWriteUuid),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("is not writable (flags: read)"), std::string::npos) << error;
    const std::string other = "6e400002-b5a3-f393-e0a9-e50e24dcca9e";
    BleGattTransport missing(kAddress, kWitmotionBleNotifyUuid, "", other);
    ASSERT_TRUE(missing.open(error)) << error;
    EXPECT_FALSE(missing.write(kCommands[1].data(), kCommands[1].size(), error));
    EXPECT_NE(error.find("no characteristic " + other + " to write to"), std::string::npos)
        << error;
    EXPECT_NE(error.find("?write=UUID"), std::string::npos) << error;
    for (const auto& line : fake.logLines()) EXPECT_EQ(line.rfind("write,", 0), std::string::npos);
  }
}

TEST(BleGattTransport, PortUrls) {
  PortSpec s;
  std::string e;
  ASSERT_TRUE(parsePortUrl("ble://c8:2e:47:10:20:30", s, e)) << e;
  EXPECT_EQ(s.kind, PortSpec::Kind::kBle);
  EXPECT_EQ(s.notify_uuid, kWitmotionBleNotifyUuid);
  EXPECT_EQ(s.describe(), std::string("ble://c8:2e:47:10:20:30?notify=") + kWitmotionBleNotifyUuid);
  ASSERT_TRUE(parsePortUrl(
      "ble://C8:2E:47:10:20:30?notify=6E400003-B5A3-F393-E0A9-E50E24DCCA9E&adapter=hci1", s, e))
      << e;
  EXPECT_EQ(s.notify_uuid, "6e400003-b5a3-f393-e0a9-e50e24dcca9e");
  EXPECT_EQ(s.adapter, "hci1");
  EXPECT_EQ(s.write_uuid, kWitmotionBleWriteUuid);
  ASSERT_TRUE(
      parsePortUrl("ble://C8:2E:47:10:20:30?write=6E400002-B5A3-F393-E0A9-E50E24DCCA9E", s, e))
      << e;
  EXPECT_EQ(s.write_uuid, "6e400002-b5a3-f393-e0a9-e50e24dcca9e");
  EXPECT_EQ(s.describe(), std::string("ble://C8:2E:47:10:20:30?notify=") + kWitmotionBleNotifyUuid +
                              "&write=6e400002-b5a3-f393-e0a9-e50e24dcca9e");
  EXPECT_FALSE(parsePortUrl("ble://C8:2E:47:10:20:30?write=ffe9", s, e));
  EXPECT_NE(e.find("write 'ffe9' is not a 128-bit UUID"), std::string::npos) << e;
  EXPECT_FALSE(parsePortUrl("ble://C8:2E:47:10:20", s, e));
  EXPECT_NE(e.find("is not a Bluetooth address"), std::string::npos) << e;
  EXPECT_FALSE(parsePortUrl("ble://C8:2E:47:10:20:30?notify=ffe4", s, e));
  EXPECT_NE(e.find("notify 'ffe4' is not a 128-bit UUID"), std::string::npos) << e;
  EXPECT_FALSE(parsePortUrl("ble://C8:2E:47:10:20:30?mtu=23", s, e));
  EXPECT_NE(e.find("unknown option 'mtu'"), std::string::npos) << e;
  EXPECT_FALSE(parsePortUrl("ble://C8:2E:47:10:20:30?adapter=", s, e));
  EXPECT_NE(e.find("adapter ''"), std::string::npos) << e;
  // The query loop is shared with serial://: its options still read.
  ASSERT_TRUE(parsePortUrl("serial:///dev/ttyUSB0?baud=921600", s, e)) << e;
  EXPECT_EQ(s.baud, 921600);
  EXPECT_FALSE(parsePortUrl("serial:///dev/ttyUSB0?baud=921600&parity=odd", s, e));
  EXPECT_NE(e.find("unknown option 'parity'"), std::string::npos) << e;
}

}  // namespace
}  // namespace pdr_driver
