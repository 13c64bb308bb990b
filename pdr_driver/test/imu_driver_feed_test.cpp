// rostest: this program plays a device on a real pseudo-terminal (symlinked at ~port_link), or a
// phone sending datagrams to the node's UDP port, and checks what the imu_driver node publishes.
// ~scenario: witmotion | pdr | link_cut | corrupt | udp_csv | csv. For udp_csv the program starts
// the node itself, on a UDP port the kernel has just handed out as free (no fixed port: two runs at
// once do not collide).
#include <arpa/inet.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "pdr_driver/pdr_protocol_encode.h"
#include "pdr_driver/witmotion.h"

using namespace pdr_driver;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double g = 9.80665;
const double kAccelLsb = 16.0 * g / 32768.0;
const double kGyroLsb = 2000.0 * M_PI / 180.0 / 32768.0;

// The device end of a pseudo-terminal, reachable by the node at a fixed symlink.
class PtyDevice {
 public:
  explicit PtyDevice(std::string link) : link_(std::move(link)) {}
  ~PtyDevice() { cut(); }
  bool plugIn() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return false;
    const std::string slave = ptsname(master_);
    // Raw from the start so nothing is echoed or translated before the node opens it.
    const int s = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
    if (s >= 0) {
      termios t{};
      tcgetattr(s, &t);
      cfmakeraw(&t);
      tcsetattr(s, TCSANOW, &t);
      ::close(s);
    }
    const std::string tmp = link_ + ".tmp";
    ::unlink(tmp.c_str());
    if (::symlink(slave.c_str(), tmp.c_str()) != 0) return false;
    return ::rename(tmp.c_str(), link_.c_str()) == 0;
  }
  // The link cut: the device vanishes (master closed, link removed).
  void cut() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
    ::unlink(link_.c_str());
  }
  void write(const uint8_t* data, std::size_t n) {
    if (master_ < 0) return;
    uint8_t drain[256];
    while (::read(master_, drain, sizeof drain) > 0) {
    }
    std::size_t done = 0;
    for (int tries = 0; done < n && tries < 100; ++tries) {
      const ssize_t w = ::write(master_, data + done, n - done);
      if (w > 0) {
        done += static_cast<std::size_t>(w);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
  }
  void write(const std::vector<uint8_t>& b) { write(b.data(), b.size()); }

 private:
  std::string link_;
  int master_ = -1;
};

// A UDP port free on every local address right now (as the node binds: IPv6 taking IPv4 too, or
// IPv4 alone); 0 when none could be had. Another program could take it in the moment before the
// node binds it, only by binding that very port (the kernel draws free ports at random).
int freeUdpPort() {
  int fd = ::socket(AF_INET6, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  int port = 0;
  if (fd >= 0) {
    const int v6only = 0;
    ::setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &v6only, sizeof v6only);
    sockaddr_in6 a{};
    a.sin6_family = AF_INET6;
    a.sin6_addr = in6addr_any;
    socklen_t len = sizeof a;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
      port = ntohs(a.sin6_port);
    }
    ::close(fd);
    if (port > 0) return port;
  }
  fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(fd);
  return port;
}

// A node run as a child process (`rosrun <args>`, the master of this test's environment);
// stopped with SIGINT (then SIGKILL after 5 s) when the object goes.
class ChildNode {
 public:
  explicit ChildNode(std::vector<std::string> args) {
    args.insert(args.begin(), "rosrun");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, "rosrun", nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~ChildNode() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGINT);
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

struct Received {
  std::mutex mutex;
  std::vector<sensor_msgs::Imu> imu;
  std::vector<double> imu_wall;  // steady-clock seconds at reception
  std::vector<sensor_msgs::MagneticField> mag;
  std::vector<sensor_msgs::FluidPressure> pressure;
  std::vector<pdr_msgs::StepEvent> steps;
  std::map<std::string, std::string> diag;
  std::string diag_message;
  int diag_level = -1;
  int diag_count = 0;
};

double wallNow() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

class DriverFeedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    pnh.getParam("port_link", link_);
    pnh.getParam("scenario", scenario_);
    imu_sub_ = nh_.subscribe<sensor_msgs::Imu>("imu/data_raw", 1000, [this](const auto& m) {
      std::lock_guard<std::mutex> l(r_.mutex);
      r_.imu.push_back(*m);
      r_.imu_wall.push_back(wallNow());
    });
    mag_sub_ = nh_.subscribe<sensor_msgs::MagneticField>("imu/mag", 1000, [this](const auto& m) {
      std::lock_guard<std::mutex> l(r_.mutex);
      r_.mag.push_back(*m);
    });
    pressure_sub_ =
        nh_.subscribe<sensor_msgs::FluidPressure>("imu/pressure", 1000, [this](const auto& m) {
          std::lock_guard<std::mutex> l(r_.mutex);
          r_.pressure.push_back(*m);
        });
    step_sub_ = nh_.subscribe<pdr_msgs::StepEvent>("pdr/step_events", 100, [this](const auto& m) {
      std::lock_guard<std::mutex> l(r_.mutex);
      r_.steps.push_back(*m);
    });
    diag_sub_ =
        nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10, [this](const auto& m) {
          for (const auto& s : m->status) {
            if (s.name.find("imu_driver") == std::string::npos) continue;
            std::lock_guard<std::mutex> l(r_.mutex);
            r_.diag.clear();
            for (const auto& kv : s.values) r_.diag[kv.key] = kv.value;
            r_.diag_message = s.message;
            r_.diag_level = s.level;
            ++r_.diag_count;
          }
        });
    spinner_.start();
  }

  // Writes `frames(i)` for i in [begin, end) at `rate` Hz in real time.
  template <typename F>
  void stream(PtyDevice& dev, int begin, int end, double rate, F frames) {
    auto next = Clock::now();
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    for (int i = begin; i < end; ++i) {
      const auto bytes = frames(i);
      written_at_[i] = wallNow();
      dev.write(bytes);
      next += period;
      std::this_thread::sleep_until(next);
    }
  }

  // Waits until the node reports itself connected (or the timeout passes).
  bool waitConnected(double timeout) {
    const double until = wallNow() + timeout;
    while (wallNow() < until) {
      {
        std::lock_guard<std::mutex> l(r_.mutex);
        if (r_.diag["connection state"] == "connected") return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  uint64_t diagCount(const std::string& key) {
    std::lock_guard<std::mutex> l(r_.mutex);
    return std::strtoull(r_.diag[key].c_str(), nullptr, 10);
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Subscriber imu_sub_, mag_sub_, pressure_sub_, step_sub_, diag_sub_;
  void udpCsv();
  std::string link_, scenario_;
  int udp_port_ = 0;
  Received r_;
  std::map<int, double> written_at_;  // steady-clock time each period was written
};

constexpr int32_t kPressureAtZero = 101325;  // [Pa] period 0's pressure in witmotionPeriod

std::vector<uint8_t> witmotionPeriod(int i) {
  std::vector<uint8_t> b;
  const auto a = encodeWitmotionFrame(0x51, static_cast<int16_t>(i % 30000), 0, 2048, 2500);
  const auto w = encodeWitmotionFrame(0x52, static_cast<int16_t>(-(i % 30000)), 100, 0, 0);
  const auto m = encodeWitmotionFrame(0x54, 100, 200, 300, 0);
  // 0x56 last (ascending type order): the pressure falls by 1 Pa a period, so it names its period.
  const auto p = encodeWitmotionPressure(kPressureAtZero - i, 1234);
  b.insert(b.end(), a.begin(), a.end());
  b.insert(b.end(), w.begin(), w.end());
  b.insert(b.end(), m.begin(), m.end());
  b.insert(b.end(), p.begin(), p.end());
  return b;
}

std::vector<uint8_t> pdrFrames(int i) {
  uint8_t buf[3 * PDR_MAX_FRAME_SIZE];
  std::size_t n = 0;
  const uint32_t ts = static_cast<uint32_t>(i) * 10000u;  // 100 Hz device clock [us]
  // The frame counter counts every frame; here each period has one raw frame and, every 50th,
  // a step event, so the counter is 2 per step period.
  const uint16_t seq = static_cast<uint16_t>(i + i / 50 + (i % 50 == 0 ? 0 : 1));
  pdr_raw_sample_t s;
  std::memset(&s, 0, sizeof s);
  s.flags = PDR_FLAG_GYRO | PDR_FLAG_MAG;
  s.accel_fs_g = 16;
  s.gyro_fs_dps = 2000;
  s.mag_fs_ut = 4900;
  s.accel[0] = static_cast<int16_t>(i % 30000);
  s.accel[2] = 2048;
  s.gyro[0] = static_cast<int16_t>(-(i % 30000));
  s.mag[0] = 1000;
  n += pdr_encode_raw_sample(buf + n, sizeof buf - n, seq, ts, &s);
  if (i % 50 == 0) {
    pdr_step_event_t e{static_cast<uint32_t>(i / 50), 700, 7854, 1000};
    n += pdr_encode_step_event(buf + n, sizeof buf - n, static_cast<uint16_t>(seq + 1), ts, &e);
  }
  return std::vector<uint8_t>(buf, buf + n);
}

// Line i of the csv scenario (launch: t,ax,ay,az,gx,gy,gz,p, p in kPa): t = i / 100 s,
// ax = i / 1000 m/s^2; every 4th line a barometer reading of 100000 + i Pa, the others an empty
// p; every 100th line from the 50th a reading that is no barometer's in kPa (1013.25 kPa:
// the unit of a hPa app), a malformed line.
constexpr int kCsvPressureEvery = 4;
bool csvLineMalformed(int i) { return i % 100 == 50; }

std::vector<uint8_t> csvLine(int i) {
  char b[128];
  char p[32] = "";
  if (csvLineMalformed(i)) {
    std::snprintf(p, sizeof p, "1013.25");
  } else if (i % kCsvPressureEvery == 0) {
    std::snprintf(p, sizeof p, "%.3f", (100000 + i) / 1000.0);
  }
  const int n =
      std::snprintf(b, sizeof b, "%.2f,%.3f,0,9.8,0,0,0.1,%s\n", i / 100.0, i / 1000.0, p);
  return std::vector<uint8_t>(b, b + n);
}

int indexOf(const sensor_msgs::Imu& m) {
  return static_cast<int>(std::lround(m.linear_acceleration.x / kAccelLsb));
}

}  // namespace

// A phone app's stream (launch: ~csv_columns -,t,ax,ay,az,gx,gy,gz,mx,my,mz, ';', ms, g, deg/s,
// uT): line i has t = 5000 + 10 i ms, ax = i / 1000 g, az = 1 g, gx = i / 100 deg/s, gz = -90
// deg/s, mx = 20 uT; two lines per datagram, the second without a newline; every 50th line
// malformed. 3 s of data, 2 s of silence (the ~timeout of 1 s passes), 1 s of data.
void DriverFeedTest::udpCsv() {
  ASSERT_GT(udp_port_, 0);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(udp_port_));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // The phone's clock runs on through the silence: lines after it are 2 s later.
  auto line = [](int i) {
    char b[160];
    const int t = 5000 + 10 * i + (i >= 300 ? 2000 : 0);
    if (i % 50 == 25) {
      std::snprintf(b, sizeof b, "ACC;%d;%.3f;0;1;oops;0;-90;20;0;-40", t, i / 1000.0);
    } else {
      std::snprintf(b, sizeof b, "ACC;%d;%.3f;0;1;%.2f;0;-90;20;0;-40", t, i / 1000.0, i / 100.0);
    }
    return std::string(b);
  };
  int malformed_sent = 0;
  auto send = [&](int begin, int end) {
    auto next = Clock::now();
    const auto period = std::chrono::milliseconds(20);  // two 100 Hz lines per datagram
    for (int i = begin; i < end; i += 2) {
      const std::string d = line(i) + "\n" + line(i + 1);
      malformed_sent += (i % 50 == 25 || (i + 1) % 50 == 25) ? 1 : 0;
      ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
      next += period;
      std::this_thread::sleep_until(next);
    }
  };
  send(0, 300);
  const uint64_t losses_streaming = diagCount("link losses");
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  const uint64_t losses_silent = diagCount("link losses");
  std::size_t before;
  {
    std::lock_guard<std::mutex> l(r_.mutex);
    before = r_.imu.size();
  }
  send(300, 400);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  ::close(fd);
  std::lock_guard<std::mutex> l(r_.mutex);
  ASSERT_GT(before, 200u);
  ASSERT_GT(r_.imu.size(), before + 50);
  int last = -1;
  for (std::size_t k = 0; k < r_.imu.size(); ++k) {
    const auto& m = r_.imu[k];
    const int i = static_cast<int>(std::lround(m.linear_acceleration.x / (g / 1000.0)));
    ASSERT_GT(i, last) << "reordered at " << k;
    EXPECT_NE(i % 50, 25) << "a malformed line was published";
    // Within phase 1 (and within phase 2) nothing is lost on loopback.
    if (last >= 0 && i != 300) {
      EXPECT_EQ(i, last + (last % 50 == 24 ? 2 : 1)) << "sample lost after " << last;
    }
    last = i;
    EXPECT_NEAR(m.linear_acceleration.x, i / 1000.0 * g, 1e-9);
    EXPECT_NEAR(m.linear_acceleration.z, g, 1e-12);
    EXPECT_NEAR(m.angular_velocity.x, i / 100.0 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR(m.angular_velocity.z, -M_PI / 2, 1e-12);
    EXPECT_EQ(m.header.frame_id, "phone");
    if (k > 0) {
      EXPECT_GT(m.header.stamp, r_.imu[k - 1].header.stamp);
    }
  }
  EXPECT_EQ(last, 399) << "tail not published";
  // Phase 2 comes after the rebind: its first sample is line 300.
  EXPECT_EQ(std::lround(r_.imu[before].linear_acceleration.x / (g / 1000.0)), 300);
  // Device time in ms keeps the 10 ms spacing within phase 1.
  const double span = (r_.imu[before - 1].header.stamp - r_.imu.front().header.stamp).toSec();
  const int first = static_cast<int>(std::lround(r_.imu.front().linear_acceleration.x / (g / 1e3)));
  EXPECT_NEAR(span, (299 - first) * 0.01, 0.02);
  EXPECT_NEAR((r_.imu[before].header.stamp - r_.imu[before - 1].header.stamp).toSec(), 2.01, 0.1);
  EXPECT_GE(std::strtoull(r_.diag["time gaps"].c_str(), nullptr, 10), 1u);
  ASSERT_FALSE(r_.mag.empty());
  EXPECT_NEAR(r_.mag.back().magnetic_field.x, 20e-6, 1e-15);
  EXPECT_NEAR(r_.mag.back().magnetic_field.z, -40e-6, 1e-15);
  const uint64_t errors = std::strtoull(r_.diag["checksum errors"].c_str(), nullptr, 10);
  EXPECT_EQ(errors, static_cast<uint64_t>(malformed_sent)) << "malformed lines not counted";
  EXPECT_EQ(r_.diag["last malformed line"], "field 6 (gx) 'oops' is not a finite number");
  EXPECT_GE(losses_silent, losses_streaming + 1) << "2 s of silence did not time out";
  std::printf(
      "[ FIGURE ] udp csv 100 Hz: %zu samples published, %d malformed lines sent, %lu counted, "
      "link losses while streaming %lu, after the silence %lu, stamp span of phase 1 %.3f s for %d "
      "device periods\n",
      r_.imu.size(), malformed_sent, static_cast<unsigned long>(errors),
      static_cast<unsigned long>(losses_streaming), static_cast<unsigned long>(losses_silent), span,
      299 - first);
}

TEST_F(DriverFeedTest, Scenario) {
  if (scenario_ == "udp_csv") {
    udp_port_ = freeUdpPort();
    ASSERT_GT(udp_port_, 0) << "no free UDP port";
    const ChildNode node({"pdr_driver", "imu_driver", "__name:=imu_driver",
                          "_port:=udp://:" + std::to_string(udp_port_)});
    ASSERT_TRUE(node.started()) << "rosrun pdr_driver imu_driver did not start";
    ASSERT_TRUE(waitConnected(15.0)) << "the node never reported listening on " << udp_port_;
    udpCsv();
    return;
  }
  ASSERT_FALSE(link_.empty());
  PtyDevice dev(link_);
  ASSERT_TRUE(dev.plugIn());
  ASSERT_TRUE(waitConnected(15.0)) << "the node never reported a connection on " << link_;

  if (scenario_ == "witmotion") {
    stream(dev, 0, 1200, 200.0, witmotionPeriod);  // 6 s at 200 Hz
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    std::lock_guard<std::mutex> l(r_.mutex);
    ASSERT_GT(r_.imu.size(), 1000u);
    const int first = indexOf(r_.imu.front());
    for (std::size_t k = 0; k < r_.imu.size(); ++k) {
      const auto& m = r_.imu[k];
      ASSERT_EQ(indexOf(m), first + static_cast<int>(k)) << "sample lost or reordered at " << k;
      EXPECT_NEAR(m.angular_velocity.x, -indexOf(m) * kGyroLsb, 1e-9);
      EXPECT_NEAR(m.angular_velocity.y, 100 * kGyroLsb, 1e-9);
      EXPECT_NEAR(m.linear_acceleration.z, g, 1e-9);
      EXPECT_EQ(m.orientation_covariance[0], -1.0);
      EXPECT_NEAR(m.linear_acceleration_covariance[0], 0.01, 1e-12);  // stddev 0.1 in the launch
      EXPECT_EQ(m.header.frame_id, "test_imu");
      if (k > 0) {
        EXPECT_GT(m.header.stamp, r_.imu[k - 1].header.stamp);
      }
    }
    EXPECT_EQ(first + static_cast<int>(r_.imu.size()), 1200) << "tail not published";
    ASSERT_FALSE(r_.mag.empty());
    EXPECT_NEAR(r_.mag.back().magnetic_field.z, 300e-7, 1e-12);
    // No counter in WitMotion frames: the node's byte clock keeps the 5 ms spacing once learned
    // (offsets from the median offset, after the first 2 s).
    std::vector<double> offsets;
    for (std::size_t k = 0; k < r_.imu.size(); ++k)
      offsets.push_back(r_.imu[k].header.stamp.toSec() - k * 0.005);
    std::vector<double> sorted(offsets.begin() + 400, offsets.end());
    std::sort(sorted.begin(), sorted.end());
    double worst = 0.0;
    for (std::size_t k = 400; k < offsets.size(); ++k)
      worst = std::max(worst, std::fabs(offsets[k] - sorted[sorted.size() / 2]));
    EXPECT_LT(worst, 0.015);
    EXPECT_EQ(r_.diag["bytes per period"], "44");
    // imu/pressure: one per period, stamped as the sample of its period (the same mapping).
    std::map<int, ros::Time> imu_stamp;
    for (const auto& m : r_.imu) imu_stamp[indexOf(m)] = m.header.stamp;
    std::size_t matched = 0;
    for (const auto& p : r_.pressure) {
      const int i = kPressureAtZero - static_cast<int>(std::lround(p.fluid_pressure));
      EXPECT_EQ(p.fluid_pressure, static_cast<double>(kPressureAtZero - i));
      EXPECT_EQ(p.header.frame_id, "test_imu");
      EXPECT_NEAR(p.variance, 4.0, 1e-12);  // fluid_pressure_stddev 2 Pa in the launch
      const auto it = imu_stamp.find(i);
      if (it == imu_stamp.end()) continue;  // its period's sample came before the connection
      ++matched;
      EXPECT_EQ(p.header.stamp, it->second) << "pressure of period " << i;
    }
    EXPECT_EQ(matched, r_.imu.size()) << "a period's pressure was not published";
    EXPECT_LE(r_.pressure.size(), r_.imu.size() + 1);
    EXPECT_EQ(r_.diag["clock mapping resets"], "0");
    const double span = (r_.imu.back().header.stamp - r_.imu.front().header.stamp).toSec();
    // Measured, not asserted (tests do not check timing): bytes written -> message received by
    // this subscriber, through the pty, the node and ROS transport.
    std::vector<double> latency;
    for (std::size_t k = 0; k < r_.imu.size(); ++k)
      latency.push_back(r_.imu_wall[k] - written_at_[indexOf(r_.imu[k])]);
    std::sort(latency.begin(), latency.end());
    std::printf(
        "[ FIGURE ] witmotion 200 Hz via pty: %zu samples, stamp rate %.1f Hz, write-to-"
        "subscriber latency median %.2f ms, 95th percentile %.2f ms, worst stamp deviation "
        "from a 5 ms grid %.2f ms\n",
        r_.imu.size(), (r_.imu.size() - 1) / span, latency[latency.size() / 2] * 1e3,
        latency[latency.size() * 95 / 100] * 1e3, worst * 1e3);
  } else if (scenario_ == "pdr") {
    stream(dev, 0, 500, 100.0, pdrFrames);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::lock_guard<std::mutex> l(r_.mutex);
    ASSERT_GT(r_.imu.size(), 400u);
    const int first = indexOf(r_.imu.front());
    for (std::size_t k = 0; k < r_.imu.size(); ++k) {
      const auto& m = r_.imu[k];
      ASSERT_EQ(indexOf(m), first + static_cast<int>(k));
      EXPECT_NEAR(m.angular_velocity.x, -indexOf(m) * kGyroLsb, 1e-9);
      if (k > 0) {
        EXPECT_GT(m.header.stamp, r_.imu[k - 1].header.stamp);
      }
    }
    // Device clock spacing 10 ms: once the mapping has seen 1 s of data, the stamps follow it
    // despite pty and scheduler jitter (offsets from the median offset).
    std::vector<double> offsets;
    for (std::size_t k = 0; k < r_.imu.size(); ++k)
      offsets.push_back(r_.imu[k].header.stamp.toSec() - k * 0.01);
    std::vector<double> sorted(offsets.begin() + 100, offsets.end());
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    double worst = 0.0;
    for (std::size_t k = 100; k < offsets.size(); ++k)
      worst = std::max(worst, std::fabs(offsets[k] - median));
    EXPECT_LT(worst, 0.015);
    EXPECT_NEAR(r_.mag.back().magnetic_field.x, 1000 / 32768.0 * 4900e-6, 1e-12);
    ASSERT_GE(r_.steps.size(), 8u);
    EXPECT_NEAR(r_.steps.back().length_onboard, 0.7, 1e-12);
    EXPECT_NEAR(r_.steps.back().heading, 0.7854, 1e-12);
    EXPECT_NEAR(r_.steps.back().period, 1.0, 1e-12);
    EXPECT_EQ(r_.steps.back().index, 9u);
    // Steps share the device clock with the samples: the step of frame i is stamped as sample i.
    for (const auto& st : r_.steps) {
      const int i = static_cast<int>(st.index) * 50;
      if (i < first) continue;
      EXPECT_NEAR((st.header.stamp - r_.imu[i - first].header.stamp).toSec(), 0.0, 1e-3);
    }
    EXPECT_EQ(r_.diag["clock mapping resets"], "0");
    std::printf(
        "[ FIGURE ] pdr 100 Hz via pty: %zu samples, worst stamp deviation from the device "
        "clock %.2f ms\n",
        r_.imu.size(), worst * 1e3);
  } else if (scenario_ == "link_cut") {
    stream(dev, 0, 200, 100.0, pdrFrames);
    dev.cut();
    // The module keeps sampling (and counting) during the 2 s cut: 200 frames never arrive.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::size_t before;
    {
      std::lock_guard<std::mutex> l(r_.mutex);
      before = r_.imu.size();
    }
    ASSERT_TRUE(dev.plugIn());
    const double back = wallNow();
    stream(dev, 400, 800, 100.0, pdrFrames);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    double first_after = -1;
    int first_index_after = -1;
    {
      std::lock_guard<std::mutex> l(r_.mutex);
      ASSERT_GT(r_.imu.size(), before + 50);
      first_after = r_.imu_wall[before];
      first_index_after = indexOf(r_.imu[before]);
      for (std::size_t k = 1; k < r_.imu.size(); ++k)
        ASSERT_GT(r_.imu[k].header.stamp, r_.imu[k - 1].header.stamp);
    }
    EXPECT_GE(first_index_after, 400);
    EXPECT_LT(first_after - back, 3.0) << "data did not flow again within 3 s";
    EXPECT_GE(diagCount("frames lost"), 150u);
    EXPECT_GE(diagCount("sequence gaps"), 1u);
    EXPECT_GE(diagCount("link losses"), 1u);
    EXPECT_GE(diagCount("time gaps"), 1u);
    std::printf("[ FIGURE ] link cut 2 s: data again %.2f s after the return, frames lost %lu\n",
                first_after - back, static_cast<unsigned long>(diagCount("frames lost")));
    // The node lives: diagnostics keep coming.
    int count0;
    {
      std::lock_guard<std::mutex> l(r_.mutex);
      count0 = r_.diag_count;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    std::lock_guard<std::mutex> l(r_.mutex);
    EXPECT_GT(r_.diag_count, count0);
  } else if (scenario_ == "corrupt") {
    // 2000 periods at 200 Hz, 1% of the bytes replaced by another random value.
    std::mt19937 rng(2015);
    std::bernoulli_distribution corrupt(0.01);
    std::uniform_int_distribution<int> delta(1, 255);
    const int n = 2000;
    std::vector<std::vector<uint8_t>> periods(n);
    std::vector<bool> intact(n, true);
    long corrupted_bytes = 0;
    for (int i = 0; i < n; ++i) {
      periods[i] = witmotionPeriod(i);
      for (std::size_t b = 0; b < periods[i].size(); ++b) {
        if (corrupt(rng)) {
          periods[i][b] = static_cast<uint8_t>(periods[i][b] + delta(rng));
          ++corrupted_bytes;
          if (b < 22) intact[i] = false;  // the 0x51 and 0x52 frames
        }
      }
    }
    stream(dev, 0, n, 200.0, [&](int i) { return periods[i]; });
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::lock_guard<std::mutex> l(r_.mutex);
    ASSERT_FALSE(r_.imu.empty());
    std::set<int> got;
    for (const auto& m : r_.imu) {
      const int i = indexOf(m);
      ASSERT_GE(i, 0);
      ASSERT_LT(i, n);
      EXPECT_NEAR(m.angular_velocity.x, -i * kGyroLsb, 1e-9) << "mismatched pair published";
      EXPECT_NEAR(m.linear_acceleration.z, g, 1e-9);
      got.insert(i);
    }
    // Intact periods after the first one the node could see (it connected before we streamed).
    const int first = *got.begin();
    int intact_count = 0, intact_got = 0;
    for (int i = first; i < n; ++i) {
      if (!intact[i]) continue;
      ++intact_count;
      intact_got += got.count(i) ? 1 : 0;
    }
    const double share = static_cast<double>(intact_got) / intact_count;
    EXPECT_GE(share, 0.98);
    r_.diag.size();
    const uint64_t errors = std::strtoull(r_.diag["checksum errors"].c_str(), nullptr, 10);
    EXPECT_GT(errors, 0u);
    std::printf(
        "[ FIGURE ] 1%% corrupted bytes (%ld) at 200 Hz: %d of %d intact samples "
        "published (%.2f%%), %zu published in all, checksum errors %lu\n",
        corrupted_bytes, intact_got, intact_count, 100.0 * share, r_.imu.size(),
        static_cast<unsigned long>(errors));
  } else if (scenario_ == "csv") {
    const int n = 400;
    stream(dev, 0, n, 100.0, csvLine);
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    std::lock_guard<std::mutex> l(r_.mutex);
    ASSERT_GT(r_.imu.size(), 300u);
    std::map<int, ros::Time> imu_stamp;
    int last = -1;
    for (const auto& m : r_.imu) {
      const int i = static_cast<int>(std::lround(m.linear_acceleration.x * 1000.0));
      EXPECT_FALSE(csvLineMalformed(i)) << "malformed line " << i << " published";
      EXPECT_GT(i, last);
      last = i;
      EXPECT_EQ(m.header.frame_id, "csv_imu");
      imu_stamp[i] = m.header.stamp;
    }
    const int first = imu_stamp.begin()->first;
    // imu/pressure: one per line with a reading, in Pa, stamped as its line's sample.
    std::size_t matched = 0;
    for (const auto& p : r_.pressure) {
      const int i = static_cast<int>(std::lround(p.fluid_pressure)) - 100000;
      EXPECT_NEAR(p.fluid_pressure, 100000.0 + i, 1e-6);
      EXPECT_EQ(i % kCsvPressureEvery, 0) << "a pressure on a line without one";
      EXPECT_EQ(p.header.frame_id, "csv_imu");
      EXPECT_NEAR(p.variance, 9.0, 1e-12);  // fluid_pressure_stddev 3 Pa in the launch
      const auto it = imu_stamp.find(i);
      ASSERT_NE(it, imu_stamp.end()) << "pressure of line " << i << " without its sample";
      EXPECT_EQ(p.header.stamp, it->second) << "pressure of line " << i;
      ++matched;
    }
    std::size_t expected = 0;
    for (int i = first; i < n; ++i)
      expected += (i % kCsvPressureEvery == 0 && !csvLineMalformed(i)) ? 1 : 0;
    EXPECT_EQ(matched, expected) << "a line's pressure was not published";
    int malformed = 0;
    for (int i = first; i < n; ++i) malformed += csvLineMalformed(i) ? 1 : 0;
    EXPECT_EQ(r_.diag["checksum errors"], std::to_string(malformed));  // (diagCount would lock)
    EXPECT_EQ(r_.diag["last malformed line"],
              "field 8 (p): p = 1013.25 read as kPa is 10132.5 hPa, not a barometer's reading "
              "(300-1100 hPa); set ~csv_pressure_unit (kPa now): hPa would read it as 1013.25 hPa");
    EXPECT_EQ(r_.diag["pressure published"], std::to_string(r_.pressure.size()));
    std::printf(
        "[ FIGURE ] csv 100 Hz via pty with a 25 Hz p column: %zu samples, %zu pressures "
        "(expected %zu from line %d), %d malformed lines counted as such\n",
        r_.imu.size(), r_.pressure.size(), expected, first, malformed);
  } else {
    FAIL() << "unknown ~scenario '" << scenario_ << "'";
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "imu_driver_feed_test");
  return RUN_ALL_TESTS();
}
