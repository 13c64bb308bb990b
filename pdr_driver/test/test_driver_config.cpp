#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  EXPECT_EQ(errorOf(c), "parameter ~timeout = 0 is outside (0, 60]");  // params.h's wording
  c = valid();
  c.expected_rate = -5;
  EXPECT_NE(errorOf(c).find("~expected_rate = -5"), std::string::npos);
  c = valid();
  c.reconnect_min_delay = 1.0;
  c.reconnect_max_delay = 0.5;
  EXPECT_EQ(errorOf(c), "parameter ~reconnect_max_delay = 0.5 is outside [1, 60]");
  c = valid();
  c.linear_acceleration_stddev = std::nan("");
  EXPECT_EQ(errorOf(c), "parameter ~linear_acceleration_stddev = nan is outside [0, 100]");
  c = valid();
  c.mag_tesla_per_lsb = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf(c), "parameter ~mag_tesla_per_lsb = inf is outside (0, 0.001]");
}

TEST(DriverConfig, CsvDefaultsKeepTheFixedLayout) {
  DriverConfig c = valid();
  c.port = "udp://:5555";
  c.protocol = "csv";
  std::string e;
  ASSERT_TRUE(validateConfig(c, e)) << e;
  EXPECT_TRUE(c.port_spec.datagram_line_end);
  EXPECT_EQ(c.csv_layout.fields, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(c.csv_layout.delimiter, ',');
  EXPECT_EQ(c.csv_layout.time_units_per_second, 1.0);
  EXPECT_EQ(c.csv_layout.accel_scale, 1.0);
  EXPECT_EQ(c.csv_layout.gyro_scale, 1.0);
  EXPECT_EQ(c.csv_layout.mag_scale, 1e-6);
  EXPECT_EQ(c.csv_layout.pressure_unit, CsvImportOptions::PressureUnit::kHectopascal);
  c.csv_columns = "t,ax,ay,az,p";
  c.csv_pressure_unit = "kPa";
  ASSERT_TRUE(validateConfig(c, e)) << e;
  EXPECT_EQ(c.csv_layout.fields, (std::vector<int>{0, 1, 2, 3, 10}));
  EXPECT_EQ(c.csv_layout.pressure_unit, CsvImportOptions::PressureUnit::kKilopascal);
  c.protocol = "pdr";  // binary protocols get the datagram bytes unchanged
  ASSERT_TRUE(validateConfig(c, e)) << e;
  EXPECT_FALSE(c.port_spec.datagram_line_end);
}

TEST(DriverConfig, CsvErrorsNameParameterValueAndAllowed) {
  struct Case {
    std::string DriverConfig::*field;
    const char* value;
    const char* expect;
  } cases[] = {
      {&DriverConfig::csv_columns, "t,acc_x,ay,az",
       "parameter ~csv_columns = 't,acc_x,ay,az': 'acc_x' is not a column name (t, ax ay az, gx "
       "gy gz, mx my mz, p, - to skip)"},
      {&DriverConfig::csv_columns, "t,ax,ay,az,p,p",
       "parameter ~csv_columns = 't,ax,ay,az,p,p': p is given twice"},
      {&DriverConfig::csv_columns, "t,ax,ay,az,gx,gy",
       "parameter ~csv_columns = 't,ax,ay,az,gx,gy': the triad gx gy gz is incomplete (all three "
       "or none)"},
      {&DriverConfig::csv_columns, "t,ax,ay,az,t",
       "parameter ~csv_columns = 't,ax,ay,az,t': t is given twice"},
      {&DriverConfig::csv_columns, "t,gx,gy,gz",
       "parameter ~csv_columns = 't,gx,gy,gz': ax ay az are required"},
      {&DriverConfig::csv_delimiter, "|",
       "parameter ~csv_delimiter = '|': unknown (allowed: , ; tab)"},
      {&DriverConfig::csv_time_unit, "sec",
       "parameter ~csv_time_unit = 'sec': unknown (allowed: ms, ns, s, us)"},
      {&DriverConfig::csv_accel_unit, "m/s^2",
       "parameter ~csv_accel_unit = 'm/s^2': unknown (allowed: g, mps2)"},
      {&DriverConfig::csv_gyro_unit, "dps",
       "parameter ~csv_gyro_unit = 'dps': unknown (allowed: degs, rads)"},
      {&DriverConfig::csv_mag_unit, "mT",
       "parameter ~csv_mag_unit = 'mT': unknown (allowed: T, gauss, uT)"},
      {&DriverConfig::csv_pressure_unit, "psi",
       "parameter ~csv_pressure_unit = 'psi': unknown (allowed: Pa, hPa, kPa, mbar)"},
  };
  for (const auto& k : cases) {
    DriverConfig c = valid();
    c.*k.field = k.value;
    EXPECT_EQ(errorOf(c), k.expect);
  }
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

TEST(DriverConfig, WitmotionRateGivesTheCommandsAndTheExpectedRate) {
  DriverConfig c = valid();
  std::string e;
  ASSERT_TRUE(validateConfig(c, e)) << e;
  EXPECT_TRUE(c.witmotion_commands.empty()) << "0: the module is left as it is";
  c = valid();
  c.witmotion_rate = 200;
  ASSERT_TRUE(validateConfig(c, e)) << e;
  ASSERT_EQ(c.witmotion_commands.size(), 2u);  // unlock, rate
  EXPECT_EQ(c.witmotion_commands[1].bytes, (std::array<uint8_t, 5>{0xFF, 0xAA, 0x03, 0x0B, 0x00}));
  EXPECT_EQ(c.expected_rate, 200.0) << "follows the configured rate";
  c = valid();
  c.witmotion_rate = 50;
  c.witmotion_save = true;
  c.expected_rate = 48;
  c.expected_rate_set = true;
  ASSERT_TRUE(validateConfig(c, e)) << e;
  EXPECT_EQ(c.witmotion_commands.size(), 3u);  // and save
  EXPECT_EQ(c.expected_rate, 48.0) << "given explicitly: kept";
  c = valid();
  c.port = "tcp://192.168.4.1:8899";
  c.witmotion_rate = 10;
  EXPECT_TRUE(validateConfig(c, e)) << e;
  c.port = "ble://C8:2E:47:10:20:30";
  EXPECT_TRUE(validateConfig(c, e)) << e;
}

TEST(DriverConfig, WitmotionRateErrorsNameTheParameter) {
  DriverConfig c = valid();
  c.witmotion_rate = 125;
  EXPECT_EQ(errorOf(c),
            "parameter ~witmotion_rate = 125: no WitMotion output rate (allowed: 0.2, 0.5, 1, 2, "
            "5, 10, 20, 50, 100, 200 Hz, or 0 to leave the module as it is)");
  c.witmotion_rate = -1;
  EXPECT_NE(errorOf(c).find("~witmotion_rate = -1: no WitMotion output rate"), std::string::npos);
  c = valid();
  c.witmotion_rate = 100;
  c.protocol = "pdr";
  EXPECT_EQ(errorOf(c),
            "parameter ~witmotion_rate = 100: configures WitMotion modules only, not the pdr "
            "protocol (leave it at 0)");
  c = valid();
  c.witmotion_rate = 100;
  c.port = "udp://:5555";
  EXPECT_NE(errorOf(c).find("parameter ~witmotion_rate = 100: the port udp://:5555 only receives"),
            std::string::npos);
  c = valid();
  c.witmotion_save = true;
  EXPECT_NE(errorOf(c).find("parameter ~witmotion_save = true: needs a ~witmotion_rate"),
            std::string::npos);
}
