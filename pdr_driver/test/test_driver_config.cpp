#include <gtest/gtest.h>

#include "pdr_driver/driver_config.h"
#include "pdr_driver/pdr_parser.h"

using namespace pdr_driver;

namespace {
DriverConfig valid() {
  DriverConfig c;
  c.port = "/dev/rfcomm0";
  return c;
}
std::string errorOf(DriverConfig c) {
  std::string e;
  EXPECT_FALSE(validateConfig(c, e));
  return e;
}
}  // namespace

TEST(DriverConfig, DefaultsWithAPortAreValid) {
  DriverConfig c = valid();
  std::string e;
  EXPECT_TRUE(validateConfig(c, e)) << e;
  EXPECT_EQ(c.port_spec.path, "/dev/rfcomm0");
}

TEST(DriverConfig, ErrorsNameParameterValueAndRange) {
  DriverConfig c = valid();
  c.port = "";
  EXPECT_NE(errorOf(c).find("~port is not set"), std::string::npos);
  c = valid();
  c.port = "bt://x";
  EXPECT_NE(errorOf(c).find("~port = 'bt://x'"), std::string::npos);
  c = valid();
  c.protocol = "nmea";
  EXPECT_EQ(errorOf(c), "parameter ~protocol = 'nmea': unknown (allowed: witmotion, pdr, csv)");
  c = valid();
  c.accel_range_g = 12;
  EXPECT_EQ(
      errorOf(c),
      "parameter ~accel_range_g = 12: not a range the modules offer (allowed: 2, 4, 8, 16 g)");
  c = valid();
  c.timeout = 0;
  EXPECT_EQ(errorOf(c), "parameter ~timeout = 0: out of range (allowed: (0, 60] s)");
  c = valid();
  c.expected_rate = -5;
  EXPECT_NE(errorOf(c).find("~expected_rate = -5"), std::string::npos);
  c = valid();
  c.reconnect_min_delay = 1.0;
  c.reconnect_max_delay = 0.5;
  EXPECT_NE(errorOf(c).find("~reconnect_max_delay = 0.5"), std::string::npos);
  c = valid();
  c.linear_acceleration_stddev = std::nan("");
  EXPECT_NE(errorOf(c).find("~linear_acceleration_stddev = nan"), std::string::npos);
}

TEST(DriverConfig, FactoryGivesTheNamedParser) {
  DriverConfig c = valid();
  c.protocol = "pdr";
  EXPECT_NE(dynamic_cast<PdrParser*>(makeParser(c).get()), nullptr);
  c.protocol = "witmotion";
  EXPECT_NE(dynamic_cast<WitmotionParser*>(makeParser(c).get()), nullptr);
}

TEST(ReconnectBackoff, DoublesUpToTheCap) {
  ReconnectBackoff b(0.1, 0.5);
  EXPECT_DOUBLE_EQ(b.next(), 0.1);
  EXPECT_DOUBLE_EQ(b.next(), 0.2);
  EXPECT_DOUBLE_EQ(b.next(), 0.4);
  EXPECT_DOUBLE_EQ(b.next(), 0.5);
  EXPECT_DOUBLE_EQ(b.next(), 0.5);
  b.reset();
  EXPECT_DOUBLE_EQ(b.next(), 0.1);
}
