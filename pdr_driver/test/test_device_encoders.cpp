#include <gtest/gtest.h>

#include <cmath>

#include "parser_test_util.h"
#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/device_encoders.h"
#include "pdr_driver/pdr_parser.h"

using namespace pdr_driver;
using namespace pdr_driver::test;

TEST(DeviceEncoders, PdrSampleRoundTripWithinOneLsb) {
  ImuSample in;
  in.accel = {1.5, -9.81, 0.25};
  in.has_gyro = true;
  in.gyro = {0.5, -3.0, 0.001};
  in.has_mag = true;
  in.mag = {22e-6, -4e-6, 41e-6};
  in.has_temperature = true;
  in.temperature = 31.27;
  std::vector<uint8_t> b = encodePdrSample(in, 9, 123456);
  OnboardStep st;
  st.index = 3;
  st.length = 0.655;
  st.heading = -3.0 * M_PI / 2;  // wraps to +pi/2
  st.period = 0.52;
  append(b, encodePdrStep(st, 10, 130000));
  DeviceInfo d;
  d.sample_rate = 200;
  d.serial_number = 77;
  d.model = "a-very-long-model-name";
  d.firmware = "1.2.3";
  append(b, encodePdrDeviceInfo(d, 11, 0));
  PdrParser p;
  const auto msgs = feedAll(p, b);
  const auto s = only<ImuSample>(msgs);
  const auto e = only<OnboardStep>(msgs);
  const auto i = only<DeviceInfo>(msgs);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(e.size(), 1u);
  ASSERT_EQ(i.size(), 1u);
  const double la = 16 * 9.80665 / 32768, lw = 2000 * M_PI / 180 / 32768, lm = 4900e-6 / 32768;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s[0].accel[k], in.accel[k], la / 2 + 1e-12);
    EXPECT_NEAR(s[0].gyro[k], in.gyro[k], lw / 2 + 1e-12);
    EXPECT_NEAR(s[0].mag[k], in.mag[k], lm / 2 + 1e-15);
  }
  EXPECT_NEAR(s[0].temperature, 31.27, 1e-9);
  EXPECT_NEAR(s[0].t, 0.123456, 1e-12);
  EXPECT_EQ(e[0].index, 3u);
  EXPECT_NEAR(e[0].length, 0.655, 1e-12);
  EXPECT_NEAR(e[0].heading, M_PI / 2, 1e-4);
  EXPECT_NEAR(e[0].period, 0.52, 1e-12);
  EXPECT_EQ(i[0].model, "a-very-long-mode");
  EXPECT_EQ(i[0].firmware, "1.2.3");
  EXPECT_NEAR(i[0].sample_rate, 200.0, 1e-12);
  EXPECT_EQ(p.counters().sequence_gaps, 0u);
}

TEST(DeviceEncoders, CsvLineRoundTrip) {
  ImuSample in;
  in.t = 12.345;
  in.accel = {0.1, -0.2, 9.8};
  in.gyro = {0.01, 0.02, -0.03};
  in.has_mag = true;
  in.mag = {25e-6, -5e-6, 40e-6};
  const std::string line = encodeCsvSampleLine(in);
  EXPECT_EQ(line.back(), '\n');
  CsvStreamParser p;
  const auto s = only<ImuSample>(feedAll(p, std::vector<uint8_t>(line.begin(), line.end())));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].t, 12.345, 1e-9);
  EXPECT_NEAR(s[0].accel.z(), 9.8, 1e-9);
  EXPECT_NEAR(s[0].gyro.z(), -0.03, 1e-9);
  EXPECT_NEAR(s[0].mag.x(), 25e-6, 1e-10);
}
