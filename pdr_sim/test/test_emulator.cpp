// The emulator's byte streams decode, with the driver's own parsers, to the simulated samples;
// the fault injector does what it says; a pseudo-terminal carries the bytes to a reader.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <variant>

#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/witmotion.h"
#include "pdr_sim/emulator/emulator_link.h"
#include "pdr_sim/emulator/fault_injector.h"
#include "pdr_sim/emulator/sample_encoder.h"
#include "pdr_sim/emulator/witmotion_module.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace pdr_sim {
namespace {

std::vector<ImuSample> walkSamples() { return simulate(loadScenario("straight_30cm"), 5).samples; }

std::vector<pdr_driver::ImuSample> decode(pdr_driver::StreamParser& parser, Protocol protocol,
                                          const std::vector<ImuSample>& samples) {
  SampleEncoder encoder(protocol);
  std::vector<pdr_driver::Message> messages;
  const std::vector<uint8_t> hello = encoder.greeting();
  parser.feed(hello.data(), hello.size(), messages);
  for (const ImuSample& s : samples) {
    const std::vector<uint8_t> bytes = encoder.encode(s, s.t);
    parser.feed(bytes.data(), bytes.size(), messages);
  }
  std::vector<pdr_driver::ImuSample> out;
  for (const auto& m : messages) {
    if (const auto* imu = std::get_if<pdr_driver::ImuSample>(&m)) out.push_back(*imu);
  }
  return out;
}

// The barometer of two_floors as WitMotion 0x56 frames: the driver's parser gives back every
// pressure (whole pascals, as the simulator sends them), after the IMU sample it came with.
TEST(EmulatorPressure, WitmotionCarriesThePressureToTheDriversParser) {
  const SimulationResult sim = simulate(loadScenario("two_floors"), 2);
  ASSERT_FALSE(sim.pressures.empty());
  SampleEncoder encoder(Protocol::kWitmotion);
  pdr_driver::WitmotionParser parser;
  std::vector<pdr_driver::Message> messages;
  std::size_t k = 0;
  for (const ImuSample& s : sim.samples) {
    std::optional<double> p;
    if (k < sim.pressures.size() && sim.pressures[k].t <= s.t + 1e-9)
      p = sim.pressures[k++].pressure;
    const std::vector<uint8_t> bytes = encoder.encode(s, s.t, p);
    parser.feed(bytes.data(), bytes.size(), messages);
  }
  std::vector<double> decoded;
  for (const auto& m : messages) {
    if (const auto* ps = std::get_if<pdr_driver::PressureSample>(&m))
      decoded.push_back(ps->pressure);
  }
  ASSERT_EQ(decoded.size(), k);
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    EXPECT_EQ(decoded[i], sim.pressures[i].pressure) << "pressure " << i;
  }
  EXPECT_EQ(parser.counters().checksum_errors, 0u);
  // The pdr protocol has no pressure field: counted, not sent.
  SampleEncoder pdr(Protocol::kPdr);
  pdr.encode(sim.samples[0], 0.0, 101325.0);
  EXPECT_EQ(pdr.pressuresNotSent(), 1u);
}

// Each protocol's quantisation bounds the round trip: half an LSB of its full-scale range.
struct Case {
  Protocol protocol;
  double accel_lsb, gyro_lsb;
};

class EmulatorRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(EmulatorRoundTrip, DriverParsersRecoverEverySample) {
  const Case c = GetParam();
  const std::vector<ImuSample> samples = walkSamples();
  std::unique_ptr<pdr_driver::StreamParser> parser;
  if (c.protocol == Protocol::kWitmotion) parser = std::make_unique<pdr_driver::WitmotionParser>();
  if (c.protocol == Protocol::kPdr) parser = std::make_unique<pdr_driver::PdrParser>();
  if (c.protocol == Protocol::kCsv) parser = std::make_unique<pdr_driver::CsvStreamParser>();
  const std::vector<pdr_driver::ImuSample> decoded = decode(*parser, c.protocol, samples);
  ASSERT_EQ(decoded.size(), samples.size());
  EXPECT_EQ(parser->counters().checksum_errors, 0u);
  EXPECT_EQ(parser->counters().resyncs, 0u);
  double max_accel = 0.0, max_gyro = 0.0, max_mag = 0.0;
  for (size_t i = 0; i < samples.size(); ++i) {
    max_accel = std::max(max_accel, (decoded[i].accel - samples[i].accel).cwiseAbs().maxCoeff());
    max_gyro = std::max(max_gyro, (decoded[i].gyro - samples[i].gyro).cwiseAbs().maxCoeff());
    if (decoded[i].has_mag) {
      max_mag = std::max(max_mag, (decoded[i].mag - samples[i].mag).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(max_accel, 0.5 * c.accel_lsb + 1e-9);
  EXPECT_LE(max_gyro, 0.5 * c.gyro_lsb + 1e-9);
  // The field is about 50 uT; every protocol carries it to better than 0.5 uT (in tesla).
  EXPECT_LT(max_mag, 0.5e-6);
}

INSTANTIATE_TEST_SUITE_P(Protocols, EmulatorRoundTrip,
                         ::testing::Values(
                             // WitMotion standard frames: +-16 g and +-2000 deg/s over int16.
                             Case{Protocol::kWitmotion, 16 * 9.80665 / 32768,
                                  2000 * M_PI / 180 / 32768},
                             // pdr frames: the emulated module's +-16 g and +-2000 deg/s.
                             Case{Protocol::kPdr, 16 * 9.80665 / 32768, 2000 * M_PI / 180 / 32768},
                             // CSV text: 5 and 6 decimals.
                             Case{Protocol::kCsv, 2e-5, 2e-6}));

TEST(SampleEncoder, PdrStreamStartsWithDeviceInfoAndCountsFrames) {
  SampleEncoder encoder(Protocol::kPdr, 100.0);
  pdr_driver::PdrParser parser;
  std::vector<pdr_driver::Message> out;
  const std::vector<uint8_t> hello = encoder.greeting();
  parser.feed(hello.data(), hello.size(), out);
  ASSERT_EQ(out.size(), 1u);
  const auto* info = std::get_if<pdr_driver::DeviceInfo>(&out[0]);
  ASSERT_NE(info, nullptr);
  EXPECT_NEAR(info->sample_rate, 100.0, 1e-9);
  EXPECT_EQ(info->model, "pdr_sim");
}

TEST(SampleEncoder, UnknownProtocolIsNamed) {
  try {
    parseProtocol("nmea");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nmea' is not one of"), std::string::npos);
  }
}

TEST(FaultInjector, CorruptsAndDropsTheFractionsAsked) {
  FaultConfig config;
  config.corrupt_fraction = 0.01;
  config.drop_fraction = 0.05;
  FaultInjector injector(config, 3);
  uint64_t kept = 0, changed = 0, total = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> bytes(22, static_cast<uint8_t>(i));
    const std::vector<uint8_t> original = bytes;
    if (!injector.apply(bytes)) continue;
    ++kept;
    for (size_t k = 0; k < bytes.size(); ++k) {
      changed += bytes[k] != original[k];
      ++total;
    }
  }
  // Binomial: 20000 x 5 % drops (sd 31), 1 % of ~418000 bytes (sd 64).
  EXPECT_NEAR(static_cast<double>(20000 - kept), 1000.0, 5 * 31.0);
  EXPECT_NEAR(static_cast<double>(changed), 0.01 * total, 5 * 64.0);
  EXPECT_EQ(changed, injector.counters().bytes_corrupted);  // every counted byte really changed
  EXPECT_EQ(20000 - kept, injector.counters().frames_dropped);
}

TEST(FaultInjector, LinkCutWindowAndValidation) {
  FaultConfig config;
  config.cut_at = 10.0;
  config.cut_for = 2.0;
  FaultInjector injector(config, 1);
  EXPECT_FALSE(injector.linkDown(9.99));
  EXPECT_TRUE(injector.linkDown(10.0));
  EXPECT_TRUE(injector.linkDown(11.99));
  EXPECT_FALSE(injector.linkDown(12.0));
  config.corrupt_fraction = 1.5;
  EXPECT_NE(config.validate().find("corrupt = 1.5 is out of range"), std::string::npos);
}

TEST(PtyLink, BytesWrittenArriveAtTheLinkedSlave) {
  const std::string link = "/tmp/pdr_sim_test_pty_" + std::to_string(getpid());
  PtyLink pty(link);
  const std::string slave = pty.open();
  char target[256] = {};
  ASSERT_GT(readlink(link.c_str(), target, sizeof target - 1), 0);
  EXPECT_EQ(slave, target);
  const int fd = ::open(link.c_str(), O_RDONLY | O_NOCTTY);
  ASSERT_GE(fd, 0);
  // Binary bytes, CR and LF among them, come through unchanged (raw mode).
  const std::vector<uint8_t> bytes = {0x55, 0x51, 0x0d, 0x0a, 0x00, 0xff, 0x03, 0x11, 0x13};
  pty.write(bytes.data(), bytes.size());
  std::vector<uint8_t> got(bytes.size());
  size_t n = 0;
  while (n < got.size()) {
    const ssize_t r = ::read(fd, got.data() + n, got.size() - n);
    ASSERT_GT(r, 0);
    n += static_cast<size_t>(r);
  }
  EXPECT_EQ(got, bytes);
  ::close(fd);
  pty.close();
  // Reopening gives a live terminal again and moves the link to it.
  pty.open();
  EXPECT_GT(readlink(link.c_str(), target, sizeof target - 1), 0);
}

TEST(PtyLink, BytesTheDriverWritesAreRead) {
  PtyLink pty("");
  const std::string slave = pty.open();
  uint8_t buf[16];
  EXPECT_EQ(pty.read(buf, sizeof buf), 0u) << "nothing written: nothing read, no blocking";
  const int fd = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  const std::vector<uint8_t> command = {0xFF, 0xAA, 0x03, 0x0A, 0x0D};  // LF, CR: raw
  ASSERT_EQ(::write(fd, command.data(), command.size()), 5);
  std::vector<uint8_t> got;
  for (int i = 0; i < 100 && got.size() < command.size(); ++i) {
    const std::size_t n = pty.read(buf, sizeof buf);
    got.insert(got.end(), buf, buf + n);
    if (n == 0) ::usleep(10000);
  }
  EXPECT_EQ(got, command);
  ::close(fd);
}

// WitMotion's protocol, written out: unlock FF AA 69 88 B5; RRATE (0x03) codes 0x06 10 Hz,
// 0x09 100 Hz, 0x0B 200 Hz; save FF AA 00 00 00.
TEST(WitmotionModule, TakesRateWritesOnlyWhenUnlocked) {
  WitmotionModule m(10.0, 0.01);
  const std::vector<uint8_t> rate100 = {0xFF, 0xAA, 0x03, 0x09, 0x00};
  auto r = m.receive(rate100.data(), rate100.size());
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], "register 0x03 = 0x0009 while locked: ignored");
  EXPECT_EQ(m.rate(), 10.0);
  // Unlock and the rate in pieces, after a stray byte.
  const std::vector<uint8_t> bytes = {0x42, 0xFF, 0xAA, 0x69, 0x88, 0xB5, 0xFF, 0xAA,
                                      0x03, 0x09, 0x00, 0xFF, 0xAA, 0x00, 0x00, 0x00};
  r = m.receive(bytes.data(), 4);
  EXPECT_TRUE(r.empty());
  r = m.receive(bytes.data() + 4, bytes.size() - 4);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0], "unlock");
  EXPECT_EQ(r[1], "RRATE 0x09: output rate 100 Hz");
  EXPECT_EQ(r[2], "save");
  EXPECT_EQ(r[3], "1 bytes that start no command");
  EXPECT_EQ(m.rate(), 100.0);
  const std::vector<uint8_t> wrong_key = {0xFF, 0xAA, 0x69, 0xB5, 0x88},
                             bad_code = {0xFF, 0xAA, 0x03, 0x0C, 0};
  EXPECT_EQ(m.receive(wrong_key.data(), 5)[0],
            "register 0x69 = 0x88B5: not the unlock key, ignored");
  EXPECT_EQ(m.receive(bad_code.data(), 5)[0], "RRATE 0x0C: no such rate code, ignored");
  const std::vector<uint8_t> rate200 = {0xFF, 0xAA, 0x03, 0x0B, 0x00};
  EXPECT_EQ(m.receive(rate200.data(), 5)[0],
            "RRATE 0x0B: output rate 200 Hz (above the samples' rate: every one sent)");
}

TEST(WitmotionModule, SendsEveryNthSampleBelowTheSourceRate) {
  WitmotionModule m(10.0, 0.01);
  int sent = 0;
  for (int i = 0; i < 1000; ++i) sent += m.due(i * 0.01) ? 1 : 0;  // 10 s of 100 Hz samples
  EXPECT_EQ(sent, 100);
  const std::vector<uint8_t> cmds = {0xFF, 0xAA, 0x69, 0x88, 0xB5, 0xFF, 0xAA, 0x03, 0x08, 0x00};
  m.receive(cmds.data(), cmds.size());  // 50 Hz
  sent = 0;
  for (int i = 1000; i < 2000; ++i) sent += m.due(i * 0.01) ? 1 : 0;
  EXPECT_EQ(sent, 500);
}

}  // namespace
}  // namespace pdr_sim
