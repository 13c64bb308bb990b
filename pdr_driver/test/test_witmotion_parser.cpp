#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "parser_test_util.h"
#include "pdr_driver/witmotion.h"

using namespace pdr_driver;
using namespace pdr_driver::test;

namespace {

constexpr double g = 9.80665;
constexpr double kDeg = M_PI / 180.0;

// Hand-built frames (checksums summed by hand, see the comments).
// 0x51: ax = 0x0800 = 2048 -> 1 g, ay = 0xFC00 = -1024 -> -0.5 g, az = 0x4000 = 16384 -> 8 g,
// T = 0x09D0 = 2512 -> 25.12 degC. Sum 55+51+00+08+00+FC+00+40+D0+09 = 0x2C3 -> C3.
const std::vector<uint8_t> kAccel = {0x55, 0x51, 0x00, 0x08, 0x00, 0xFC,
                                     0x00, 0x40, 0xD0, 0x09, 0xC3};
// 0x52: wx = 0x4000 -> 1000 deg/s, wy = 0x8000 = -32768 -> -2000 deg/s, wz = 0x00A4 = 164 ->
// 10.009765625 deg/s. Sum 55+52+00+40+00+80+A4+00+00+00 = 0x20B -> 0B.
const std::vector<uint8_t> kRate = {0x55, 0x52, 0x00, 0x40, 0x00, 0x80,
                                    0xA4, 0x00, 0x00, 0x00, 0x0B};

std::vector<uint8_t> frame(uint8_t type, int16_t a, int16_t b, int16_t c, int16_t d) {
  const auto f = encodeWitmotionFrame(type, a, b, c, d);
  return std::vector<uint8_t>(f.begin(), f.end());
}

std::vector<uint8_t> period(int16_t ax, int16_t wx, bool with_angles_mag = true) {
  std::vector<uint8_t> s;
  append(s, frame(0x51, ax, 0, 2048, 2000));
  append(s, frame(0x52, wx, 0, 0, 0));
  if (with_angles_mag) {
    append(s, frame(0x53, 0, 0, 8192, 0));
    append(s, frame(0x54, 100, -200, 300, 0));
  }
  return s;
}

}  // namespace

TEST(WitmotionParser, HandComputedAccelAndRate) {
  WitmotionParser p;
  std::vector<uint8_t> bytes = kAccel;
  append(bytes, kRate);
  const auto samples = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(samples.size(), 1u);
  const ImuSample& s = samples[0];
  EXPECT_NEAR(s.accel.x(), 1.0 * g, 1e-12);
  EXPECT_NEAR(s.accel.y(), -0.5 * g, 1e-12);
  EXPECT_NEAR(s.accel.z(), 8.0 * g, 1e-12);
  EXPECT_TRUE(s.has_gyro);
  EXPECT_NEAR(s.gyro.x(), 1000.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.gyro.y(), -2000.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.gyro.z(), 10.009765625 * kDeg, 1e-12);
  EXPECT_NEAR(s.temperature, 25.12, 1e-12);
  EXPECT_FALSE(s.has_device_time);
  EXPECT_EQ(p.counters().frames, 2u);
  EXPECT_EQ(p.counters().checksum_errors, 0u);
  EXPECT_EQ(p.counters().resyncs, 0u);
}

TEST(WitmotionParser, EncoderMatchesHandBuiltFrames) {
  EXPECT_EQ(frame(0x51, 2048, -1024, 16384, 2512), kAccel);
  EXPECT_EQ(frame(0x52, 16384, -32768, 164, 0), kRate);
}

TEST(WitmotionParser, ConfigurableRanges) {
  WitmotionRanges r;
  r.accel_g = 2.0;
  r.gyro_dps = 250.0;
  WitmotionParser p(r);
  std::vector<uint8_t> bytes = kAccel;
  append(bytes, kRate);
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].accel.x(), 2048.0 / 32768.0 * 2.0 * g, 1e-12);
  EXPECT_NEAR(s[0].gyro.x(), 125.0 * kDeg, 1e-12);
}

TEST(WitmotionParser, SplitAtEveryByteBoundary) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 3; ++i) append(bytes, period(static_cast<int16_t>(100 * (i + 1)), 7 * i));
  WitmotionParser whole;
  const auto ref = only<ImuSample>(feedAll(whole, bytes));
  ASSERT_EQ(ref.size(), 3u);
  for (std::size_t k = 0; k <= bytes.size(); ++k) {
    WitmotionParser p;
    const auto got = only<ImuSample>(feedSplit(p, bytes, k));
    ASSERT_EQ(got.size(), 3u) << "split at " << k;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(got[i].accel, ref[i].accel);
      EXPECT_EQ(got[i].gyro, ref[i].gyro);
    }
    EXPECT_EQ(p.counters().resyncs, 0u);
    EXPECT_EQ(p.counters().frames, 12u);
  }
  WitmotionParser bw;
  EXPECT_EQ(only<ImuSample>(feedBytewise(bw, bytes)).size(), 3u);
  EXPECT_EQ(only<MagSample>(feedAll(whole, bytes)).size(), 3u);
}

TEST(WitmotionParser, GarbagePrefixIsSkippedAndCounted) {
  std::vector<uint8_t> bytes = {0x00, 0x55, 0x55, 0x13, 0xFF, 0x55, 0x51, 0x01, 0x55};
  const std::size_t garbage = bytes.size();
  append(bytes, period(300, 40));
  WitmotionParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].accel.x(), 300 / 32768.0 * 16 * g, 1e-12);
  EXPECT_GE(p.counters().resyncs, 1u);
  EXPECT_EQ(p.counters().bytes_skipped, garbage);
}

TEST(WitmotionParser, BadChecksumDropsThePeriodAndNeverPairsStaleAcceleration) {
  // Period 1 intact, period 2's acceleration corrupt, period 3 intact.
  std::vector<uint8_t> p1 = period(1000, 11), p2 = period(2000, 22), p3 = period(3000, 33);
  p2[5] ^= 0x01;  // a data byte of the 0x51 frame
  std::vector<uint8_t> bytes = p1;
  append(bytes, p2);
  append(bytes, p3);
  WitmotionParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].accel.x(), 1000 / 32768.0 * 16 * g, 1e-12);
  EXPECT_NEAR(s[0].gyro.x(), 11 / 32768.0 * 2000 * kDeg, 1e-12);
  EXPECT_NEAR(s[1].accel.x(), 3000 / 32768.0 * 16 * g, 1e-12);
  EXPECT_NEAR(s[1].gyro.x(), 33 / 32768.0 * 2000 * kDeg, 1e-12);
  EXPECT_EQ(p.counters().checksum_errors, 1u);
  EXPECT_EQ(p.counters().unpaired, 1u);  // period 2's rate
}

TEST(WitmotionParser, LostRateNeverPairsAccelerationWithTheNextRate) {
  // Only 0x51/0x52 enabled: A1 R1 A2 [R2 corrupt] A3 R3. A2 must not pair with R3.
  std::vector<uint8_t> bytes = period(1000, 11, false);
  std::vector<uint8_t> p2 = period(2000, 22, false);
  p2[11 + 3] ^= 0x40;  // inside the rate frame
  append(bytes, p2);
  append(bytes, period(3000, 33, false));
  WitmotionParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[1].accel.x(), 3000 / 32768.0 * 16 * g, 1e-12);
  EXPECT_NEAR(s[1].gyro.x(), 33 / 32768.0 * 2000 * kDeg, 1e-12);
  EXPECT_EQ(p.counters().unpaired, 1u);  // A2
}

TEST(WitmotionParser, RateWithoutAccelerationIsDropped) {
  WitmotionParser p;
  auto s = only<ImuSample>(feedAll(p, kRate));
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(p.counters().unpaired, 1u);
}

TEST(WitmotionParser, EveryStandardFrameType) {
  std::vector<uint8_t> b;
  // 0x50 time: 26-01-02 03:04:05.678
  {
    std::vector<uint8_t> t = {0x55, 0x50, 26, 1, 2, 3, 4, 5, 0xA6, 0x02};  // 0x02A6 = 678 ms
    unsigned sum = 0;
    for (uint8_t x : t) sum += x;
    t.push_back(static_cast<uint8_t>(sum));
    append(b, t);
  }
  append(b, frame(0x51, 0, 0, 2048, -150));  // -1.5 degC
  append(b, frame(0x52, 0, 0, 0, 0));
  append(b, frame(0x53, 16384, -8192, 32767, 0x1234));  // 90, -45, 179.9945 deg
  append(b, frame(0x54, 100, -200, 300, 0));
  append(b, frame(0x55, 1, 2, 3, 4));
  // 0x56: pressure 101325 Pa = 0x00018BCD, altitude 12345 cm = 0x00003039
  append(b, frame(0x56, static_cast<int16_t>(0x8BCD), 0x0001, 0x3039, 0));
  // 0x57: lon 0x00BC614E = 12345678, lat -1 = 0xFFFFFFFF
  append(b, frame(0x57, 0x614E, 0x00BC, -1, -1));
  // 0x58: height 1234 -> 123.4 m, yaw 9000 -> 90.00 deg, speed 70000 = 0x00011170 -> 70 km/h
  append(b, frame(0x58, 1234, 9000, 0x1170, 0x0001));
  append(b, frame(0x59, 16384, -16384, 8192, 0));
  append(b, frame(0x5A, 9, 120, 95, 250));
  WitmotionParser p;
  const auto msgs = feedAll(p, b);
  const auto s = only<ImuSample>(msgs);
  const auto m = only<MagSample>(msgs);
  const auto pressure = only<PressureSample>(msgs);
  const WitmotionState& st = p.state();
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(m.size(), 1u);
  ASSERT_EQ(pressure.size(), 1u);
  EXPECT_EQ(pressure[0].pressure, 101325.0);
  EXPECT_NEAR(pressure[0].altitude, 123.45, 1e-12);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(st.frames_by_type[i], 1u) << "type 0x5" << i;
  EXPECT_TRUE(s[0].has_device_time);
  EXPECT_NEAR(s[0].t, 2 * 86400.0 + 3 * 3600 + 4 * 60 + 5.678, 1e-9);
  EXPECT_NEAR(s[0].temperature, -1.5, 1e-12);
  EXPECT_NEAR(st.roll_pitch_yaw.x(), M_PI / 2, 1e-12);
  EXPECT_NEAR(st.roll_pitch_yaw.y(), -M_PI / 4, 1e-12);
  EXPECT_NEAR(st.roll_pitch_yaw.z(), 32767 / 32768.0 * M_PI, 1e-12);
  EXPECT_EQ(st.version, 0x1234);
  EXPECT_NEAR(m[0].mag.x(), 100e-7, 1e-15);
  EXPECT_NEAR(m[0].mag.y(), -200e-7, 1e-15);
  EXPECT_NEAR(m[0].mag.z(), 300e-7, 1e-15);
  EXPECT_EQ(st.port[3], 4);
  EXPECT_EQ(st.pressure, 101325);
  EXPECT_NEAR(st.altitude, 123.45, 1e-12);
  EXPECT_EQ(st.longitude_raw, 12345678);
  EXPECT_EQ(st.latitude_raw, -1);
  EXPECT_NEAR(st.gps_height, 123.4, 1e-12);
  EXPECT_NEAR(st.gps_yaw, 90.0, 1e-12);
  EXPECT_NEAR(st.gps_speed, 70.0, 1e-12);
  EXPECT_NEAR(st.quaternion[0], 0.5, 1e-12);
  EXPECT_NEAR(st.quaternion[1], -0.5, 1e-12);
  EXPECT_NEAR(st.quaternion[2], 0.25, 1e-12);
  EXPECT_EQ(st.satellites, 9);
  EXPECT_NEAR(st.pdop, 1.2, 1e-12);
  EXPECT_NEAR(st.hdop, 0.95, 1e-12);
  EXPECT_NEAR(st.vdop, 2.5, 1e-12);
  EXPECT_EQ(p.counters().checksum_errors, 0u);
  EXPECT_EQ(p.counters().resyncs, 0u);
}

TEST(WitmotionParser, PressureFrameEncoderRoundTrip) {
  // 0x00018BCD = 101325 Pa, altitude -12345 cm = 0xFFFFCFC7: the hand-built frame above.
  const auto f = encodeWitmotionPressure(101325, -12345);
  const std::vector<uint8_t> expected =
      frame(0x56, static_cast<int16_t>(0x8BCD), 0x0001, static_cast<int16_t>(0xCFC7), -1);
  EXPECT_EQ(std::vector<uint8_t>(f.begin(), f.end()), expected);
  WitmotionParser p;
  std::vector<uint8_t> b;
  append(b, std::vector<uint8_t>(f.begin(), f.end()));
  const auto e = encodeWitmotionPressure(70000, 300000);  // 700 hPa, 3000 m
  append(b, std::vector<uint8_t>(e.begin(), e.end()));
  const auto got = only<PressureSample>(feedAll(p, b));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].pressure, 101325.0);
  EXPECT_NEAR(got[0].altitude, -123.45, 1e-12);
  EXPECT_EQ(got[1].pressure, 70000.0);
  EXPECT_NEAR(got[1].altitude, 3000.0, 1e-12);
  EXPECT_EQ(p.counters().samples, 0u);  // pressure alone makes no inertial sample
}

TEST(WitmotionParser, BleFrameHandComputed) {
  // ax = 2048 (1 g), ay = 0, az = -2048 (-1 g), wx = 0, wy = 16384 (1000 deg/s), wz = 0,
  // roll = 0, pitch = 0, yaw = 16384 (90 deg).
  std::vector<uint8_t> f = {0x55, 0x61, 0x00, 0x08, 0x00, 0x00, 0x00, 0xF8, 0x00, 0x00,
                            0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40};
  std::vector<uint8_t> bytes = {0x12, 0x55};  // garbage
  append(bytes, f);
  append(bytes, f);
  WitmotionParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].accel.x(), g, 1e-12);
  EXPECT_NEAR(s[0].accel.z(), -g, 1e-12);
  EXPECT_NEAR(s[0].gyro.y(), 1000 * kDeg, 1e-12);
  EXPECT_NEAR(p.state().roll_pitch_yaw.z(), M_PI / 2, 1e-12);
  EXPECT_EQ(p.state().ble_data_frames, 2u);
  // Every split point gives the same two samples.
  for (std::size_t k = 0; k <= bytes.size(); ++k) {
    WitmotionParser q;
    const auto got = only<ImuSample>(feedSplit(q, bytes, k));
    ASSERT_EQ(got.size(), 2u) << "split at " << k;
    EXPECT_EQ(got[1].gyro, s[1].gyro);
  }
}

TEST(WitmotionParser, BleEncoderAndRegisterFramesSkipped) {
  ImuSample in;
  in.accel = {1.0, -2.0, 9.5};
  in.gyro = {0.1, -0.2, 0.3};
  const auto f = encodeWitmotionBle(in, WitmotionRanges{}, {0.1, 0.2, -0.3});
  std::vector<uint8_t> reg(20, 0);
  reg[0] = 0x55;
  reg[1] = 0x71;
  std::vector<uint8_t> bytes(f.begin(), f.end());
  append(bytes, reg);
  bytes.insert(bytes.end(), f.begin(), f.end());
  WitmotionParser p(WitmotionRanges{}, WitmotionVariant::kBle);
  const auto s = only<ImuSample>(feedAll(p, bytes));
  ASSERT_EQ(s.size(), 2u);
  const double qa = 16 * g / 32768, qw = 2000 * kDeg / 32768;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[1].accel[i], in.accel[i], qa / 2 + 1e-12);
    EXPECT_NEAR(s[1].gyro[i], in.gyro[i], qw / 2 + 1e-12);
  }
  EXPECT_NEAR(p.state().roll_pitch_yaw.z(), -0.3, 180 * kDeg / 32768);
  EXPECT_EQ(p.state().ble_register_frames, 1u);
}

TEST(WitmotionParser, EncodedSampleRoundTripWithTimeFrame) {
  ImuSample in;
  in.t = 3723.25;  // 01:02:03.250
  in.accel = {0.3, -9.7, 1.2};
  in.gyro = {-1.5, 0.02, 3.0};
  in.has_mag = true;
  in.mag = {20e-6, -5e-6, 40e-6};
  WitmotionEncodeOptions o;
  o.time_frame = true;
  o.angles = true;
  const auto bytes = encodeWitmotionSample(in, WitmotionRanges{}, o, {0.1, 0.2, 0.3});
  EXPECT_EQ(bytes.size(), 55u);
  WitmotionParser p;
  const auto msgs = feedAll(p, bytes);
  const auto s = only<ImuSample>(msgs);
  const auto m = only<MagSample>(msgs);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(s[0].has_device_time);
  EXPECT_NEAR(s[0].t, in.t, 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[0].accel[i], in.accel[i], 16 * g / 32768);
    EXPECT_NEAR(s[0].gyro[i], in.gyro[i], 2000 * kDeg / 32768);
    EXPECT_NEAR(m[0].mag[i], in.mag[i], 1e-7);
  }
}

TEST(WitmotionParser, SaturatesOutOfRangeValues) {
  EXPECT_EQ(witmotionRaw(20.0, 16.0), 32767);
  EXPECT_EQ(witmotionRaw(-20.0, 16.0), -32768);
  EXPECT_EQ(witmotionRaw(8.0, 16.0), 16384);
}

TEST(WitmotionParser, RandomCorruptionNeverPublishesAWrongSample) {
  // 2000 periods with distinct values; 1% of bytes flipped. Every emitted sample must be one
  // of the sent ones with accel and rate from the same period.
  std::mt19937 rng(42);
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 2000; ++i)
    append(bytes, period(static_cast<int16_t>(i), static_cast<int16_t>(-i)));
  std::bernoulli_distribution flip(0.01);
  std::uniform_int_distribution<int> bit(0, 7);
  int flipped = 0;
  for (auto& b : bytes)
    if (flip(rng)) b ^= static_cast<uint8_t>(1u << bit(rng)), ++flipped;
  WitmotionParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes));
  const double ka = 16 * g / 32768, kw = 2000 * kDeg / 32768;
  for (const auto& x : s) {
    const double ia = x.accel.x() / ka, iw = x.gyro.x() / kw;
    EXPECT_NEAR(ia, -iw, 1e-6);  // same period
  }
  EXPECT_GT(s.size(), 1500u);
  EXPECT_GT(p.counters().checksum_errors, 0u);
  EXPECT_GT(flipped, 0);
}
