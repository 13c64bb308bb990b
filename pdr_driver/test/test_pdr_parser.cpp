#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "parser_test_util.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/pdr_protocol_encode.h"

extern "C" size_t pdr_c99_encode_example(uint8_t* buf, size_t cap);

using namespace pdr_driver;
using namespace pdr_driver::test;

namespace {

constexpr double g = 9.80665;

std::vector<uint8_t> rawFrame(uint16_t seq, uint32_t ts, int16_t ax, int16_t gx, bool mag = true) {
  pdr_raw_sample_t s;
  std::memset(&s, 0, sizeof s);
  s.flags = PDR_FLAG_GYRO | (mag ? PDR_FLAG_MAG : 0);
  s.accel_fs_g = 16;
  s.gyro_fs_dps = 2000;
  s.mag_fs_ut = 4900;
  s.accel[0] = ax;
  s.accel[2] = 2048;
  s.gyro[0] = gx;
  s.mag[1] = -3277;
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  const size_t n = pdr_encode_raw_sample(buf, sizeof buf, seq, ts, &s);
  return std::vector<uint8_t>(buf, buf + n);
}

std::vector<uint8_t> stepFrame(uint16_t seq, uint32_t ts) {
  pdr_step_event_t e{41, 734, -15708, 1180};
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  const size_t n = pdr_encode_step_event(buf, sizeof buf, seq, ts, &e);
  return std::vector<uint8_t>(buf, buf + n);
}

std::vector<uint8_t> infoFrame(uint16_t seq) {
  pdr_device_info_t d;
  std::memset(&d, 0, sizeof d);
  d.protocol_version = PDR_PROTOCOL_VERSION;
  d.rate_centihz = 10000;
  d.serial_number = 0xDEADBEEF;
  std::memcpy(d.model, "waist-imu-1", 11);
  std::memcpy(d.firmware, "0123456789abcdef", 16);  // all 16 bytes, no NUL
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  const size_t n = pdr_encode_device_info(buf, sizeof buf, seq, 0, &d);
  return std::vector<uint8_t>(buf, buf + n);
}

}  // namespace

TEST(PdrProtocol, CrcCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(pdr_crc16_update(0xFFFF, reinterpret_cast<const uint8_t*>(check), 9), 0x29B1);
}

TEST(PdrProtocol, FrameLayoutAsDocumented) {
  uint8_t buf[64];
  const size_t n = pdr_c99_encode_example(buf, sizeof buf);
  ASSERT_EQ(n, 10u + 26u + 2u);
  EXPECT_EQ(buf[0], 0xA5);
  EXPECT_EQ(buf[1], 0x5A);
  EXPECT_EQ(buf[2], 33);  // type + seq + timestamp + payload
  EXPECT_EQ(buf[3], 0x01);
  EXPECT_EQ(buf[4], 0xFF);  // seq 0xFFFF little-endian
  EXPECT_EQ(buf[5], 0xFF);
  EXPECT_EQ(buf[6], 0x04);  // timestamp 0x01020304 little-endian
  EXPECT_EQ(buf[9], 0x01);
  EXPECT_EQ(buf[10], PDR_FLAG_GYRO | PDR_FLAG_TEMPERATURE);
  EXPECT_EQ(buf[11], 16);
  EXPECT_EQ(buf[12] | (buf[13] << 8), 2000);
  EXPECT_EQ(buf[20] | (buf[21] << 8), 2048);  // accel z
  const uint16_t crc = pdr_crc16_update(0xFFFF, buf + 2, n - 4);
  EXPECT_EQ(buf[n - 2], crc & 0xFF);
  EXPECT_EQ(buf[n - 1], crc >> 8);
  EXPECT_EQ(pdr_c99_encode_example(buf, n - 1), 0u);  // too small
}

TEST(PdrParser, DecodesTheC99Frame) {
  uint8_t buf[64];
  const size_t n = pdr_c99_encode_example(buf, sizeof buf);
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, std::vector<uint8_t>(buf, buf + n)));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].accel.z(), g, 1e-12);
  EXPECT_NEAR(s[0].gyro.x(), 1475 / 32768.0 * 2000 * M_PI / 180, 1e-12);
  EXPECT_TRUE(s[0].has_gyro);
  EXPECT_FALSE(s[0].has_mag);
  EXPECT_TRUE(s[0].has_temperature);
  EXPECT_NEAR(s[0].temperature, 25.0, 1e-12);
  EXPECT_EQ(s[0].sequence, 0xFFFFu);
  EXPECT_NEAR(s[0].t, 0x01020304 * 1e-6, 1e-12);
}

TEST(PdrParser, EveryMessageType) {
  std::vector<uint8_t> b = rawFrame(0, 1000, 16384, -16384);
  append(b, stepFrame(1, 2000));
  append(b, infoFrame(2));
  PdrParser p;
  const auto msgs = feedAll(p, b);
  const auto s = only<ImuSample>(msgs);
  const auto e = only<OnboardStep>(msgs);
  const auto d = only<DeviceInfo>(msgs);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(e.size(), 1u);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(s[0].accel.x(), 8 * g, 1e-12);
  EXPECT_NEAR(s[0].gyro.x(), -1000 * M_PI / 180, 1e-12);
  EXPECT_NEAR(s[0].mag.y(), -3277 / 32768.0 * 4900e-6, 1e-15);
  EXPECT_EQ(e[0].index, 41u);
  EXPECT_NEAR(e[0].length, 0.734, 1e-12);
  EXPECT_NEAR(e[0].heading, -1.5708, 1e-12);
  EXPECT_NEAR(e[0].period, 1.18, 1e-12);
  EXPECT_NEAR(e[0].t, 2000e-6, 1e-12);
  EXPECT_EQ(d[0].protocol_version, 1);
  EXPECT_NEAR(d[0].sample_rate, 100.0, 1e-12);
  EXPECT_EQ(d[0].serial_number, 0xDEADBEEFu);
  EXPECT_EQ(d[0].model, "waist-imu-1");
  EXPECT_EQ(d[0].firmware, "0123456789abcdef");
  EXPECT_EQ(p.counters().frames, 3u);
  EXPECT_EQ(p.counters().sequence_gaps, 0u);
}

TEST(PdrParser, SplitAtEveryByteBoundary) {
  std::vector<uint8_t> b = rawFrame(0, 0, 1, 2);
  append(b, stepFrame(1, 10));
  append(b, rawFrame(2, 20, 3, 4));
  for (std::size_t k = 0; k <= b.size(); ++k) {
    PdrParser p;
    const auto msgs = feedSplit(p, b, k);
    ASSERT_EQ(only<ImuSample>(msgs).size(), 2u) << "split at " << k;
    ASSERT_EQ(only<OnboardStep>(msgs).size(), 1u) << "split at " << k;
    EXPECT_EQ(p.counters().resyncs, 0u);
  }
  PdrParser bw;
  EXPECT_EQ(feedBytewise(bw, b).size(), 3u);
}

TEST(PdrParser, GarbageWithFakeSyncBeforeFrames) {
  std::vector<uint8_t> b = {0xA5, 0x5A, 0xFF, 0x01, 0x00, 0xA5, 0x00, 0x5A, 0xA5, 0x5A, 0x21};
  append(b, rawFrame(7, 70, 10, 20));
  append(b, rawFrame(8, 80, 11, 21));
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].sequence, 7u);
  EXPECT_GE(p.counters().resyncs, 1u);
}

TEST(PdrParser, BadCrcIsCountedAndTheNextFrameDecoded) {
  std::vector<uint8_t> f1 = rawFrame(0, 0, 100, 0), f2 = rawFrame(1, 10, 200, 0);
  f1[15] ^= 0x20;
  std::vector<uint8_t> b = f1;
  append(b, f2);
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].accel.x(), 200 / 32768.0 * 16 * g, 1e-12);
  EXPECT_EQ(p.counters().checksum_errors, 1u);
}

TEST(PdrParser, CorruptLengthDoesNotSwallowFollowingFrames) {
  std::vector<uint8_t> f1 = rawFrame(0, 0, 100, 0);
  f1[2] = 200;  // length byte
  std::vector<uint8_t> b = f1;
  append(b, rawFrame(1, 10, 200, 0));
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].sequence, 1u);
}

TEST(PdrParser, SequenceWrapAndGaps) {
  std::vector<uint8_t> b;
  for (uint16_t seq : {65534, 65535, 0, 1}) append(b, rawFrame(seq, seq * 10u, 1, 1));
  PdrParser p;
  feedAll(p, b);
  EXPECT_EQ(p.counters().sequence_gaps, 0u);
  std::vector<uint8_t> c = rawFrame(65535, 0, 1, 1);
  append(c, rawFrame(2, 30, 1, 1));  // 0 and 1 missing across the wrap
  append(c, rawFrame(3, 40, 1, 1));
  append(c, rawFrame(10, 50, 1, 1));  // 4..9 missing
  PdrParser q;
  feedAll(q, c);
  EXPECT_EQ(q.counters().sequence_gaps, 2u);
  EXPECT_EQ(q.counters().frames_lost, 2u + 6u);
}

TEST(PdrParser, TimestampWrapKeepsDeviceTimeIncreasing) {
  std::vector<uint8_t> b = rawFrame(0, 0xFFFFFC18u, 1, 1);  // 2^32 - 1000 us
  append(b, rawFrame(1, 0x00000000u, 1, 1));
  append(b, rawFrame(2, 1000u, 1, 1));
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[1].t - s[0].t, 1e-3, 1e-12);
  EXPECT_NEAR(s[2].t - s[1].t, 1e-3, 1e-12);
  EXPECT_EQ(p.clockResets(), 0u);
}

TEST(PdrParser, UnknownTypeWithValidCrcIsSkippedAndCounted) {
  uint8_t buf[32];
  uint8_t* payload = pdr_begin_frame(buf, sizeof buf, 0x7E, 3, 0, 0);
  ASSERT_NE(payload, nullptr);
  payload[0] = 1, payload[1] = 2, payload[2] = 3;
  const size_t n = pdr_end_frame(buf, 3);
  std::vector<uint8_t> b(buf, buf + n);
  append(b, rawFrame(1, 10, 5, 5));
  PdrParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(p.counters().unknown_frames, 1u);
  EXPECT_EQ(p.counters().resyncs, 0u);
}
