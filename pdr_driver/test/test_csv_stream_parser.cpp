#include <gtest/gtest.h>

#include <string>

#include "parser_test_util.h"
#include "pdr_driver/csv_stream_parser.h"

using namespace pdr_driver;
using namespace pdr_driver::test;

namespace {
std::vector<uint8_t> bytes(const std::string& s) {
  return std::vector<uint8_t>(s.begin(), s.end());
}
}  // namespace

TEST(CsvStreamParser, SixAndNineAxisLines) {
  CsvStreamParser p;
  const auto s = only<ImuSample>(
      feedAll(p, bytes("0.01,0.1,0.2,9.8,0.01,0.02,0.03\r\n0.02,1,2,3,4,5,6,20.5,-3,44\n")));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].t, 0.01);
  EXPECT_DOUBLE_EQ(s[0].accel.z(), 9.8);
  EXPECT_DOUBLE_EQ(s[0].gyro.z(), 0.03);
  EXPECT_FALSE(s[0].has_mag);
  EXPECT_TRUE(s[1].has_mag);
  EXPECT_DOUBLE_EQ(s[1].mag.x(), 20.5e-6);
  EXPECT_DOUBLE_EQ(s[1].mag.z(), 44e-6);
}

TEST(CsvStreamParser, HeadersCommentsAndMalformedLinesCounted) {
  CsvStreamParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes("t,ax,ay,az,gx,gy,gz\n# boot\n"
                                                  "1,2,3\n"
                                                  "0.5,1,2,x,4,5,6\n"
                                                  "0.6,1,2,3,4,5,6\n"
                                                  "0.6,1,2,3,4,5,6\n"  // not increasing
                                                  "0.7,1,2,3,4,5,6,7\n")));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(p.counters().unknown_frames, 2u);
  EXPECT_EQ(p.counters().checksum_errors, 4u);
  EXPECT_EQ(p.lastError(), "expected 7 or 10 fields, got 8");
}

// The live stream takes the recordings' number syntax (pdr_driver/decimal_number.h): what
// std::strtod takes beyond a decimal number ("1.", hexadecimal) is a malformed line.
TEST(CsvStreamParser, NumbersOnlyInDecimal) {
  CsvStreamParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes("0.1,1.,2,3,4,5,6\n"
                                                  "0.2,1,0x10,3,4,5,6\n"
                                                  "0.3,1,2,3,4,5,6e\n"
                                                  "0.4,+1,-.5,3E1,4,5,6\n")));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].accel.y(), -0.5);
  EXPECT_DOUBLE_EQ(s[0].accel.z(), 30.0);
  EXPECT_EQ(p.counters().checksum_errors, 3u);
  EXPECT_EQ(p.lastError(), "field 7 (gz) '6e' is not a finite number");
}

TEST(CsvStreamParser, SplitAtEveryByteBoundary) {
  const auto b = bytes("0.1,1,2,3,4,5,6\n0.2,-1,-2,-3,-4,-5,-6,7,8,9\n");
  for (std::size_t k = 0; k <= b.size(); ++k) {
    CsvStreamParser p;
    const auto s = only<ImuSample>(feedSplit(p, b, k));
    ASSERT_EQ(s.size(), 2u) << "split at " << k;
    EXPECT_DOUBLE_EQ(s[1].gyro.y(), -5.0);
  }
}

TEST(CsvStreamParser, BinaryGarbageWithoutNewlineIsDropped) {
  std::vector<uint8_t> b(2000, 0x55);
  const auto tail = bytes("\n0.1,1,2,3,4,5,6\n");
  b.insert(b.end(), tail.begin(), tail.end());
  CsvStreamParser p;
  const auto s = only<ImuSample>(feedAll(p, b));
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(p.counters().resyncs, 1u);
  EXPECT_EQ(p.counters().bytes_skipped, 2000u);
}

TEST(CsvStreamParser, ClockRestartAccepted) {
  CsvStreamParser p;
  const auto s = only<ImuSample>(feedAll(p, bytes("100,1,2,3,4,5,6\n0.01,1,2,3,4,5,6\n")));
  EXPECT_EQ(s.size(), 2u);
}

// A p column: the pressure of a line follows its sample (the driver stamps it as that sample);
// an empty p is a line without a barometer reading; the unit converts; a value implausible for
// the unit makes the line malformed, naming ~csv_pressure_unit.
TEST(CsvStreamParser, PressureColumnAfterItsSampleInTheUnit) {
  CsvLayout layout;
  std::string e;
  ASSERT_TRUE(parseCsvColumns("t,ax,ay,az,p", layout, e)) << e;
  CsvStreamParser p(layout);  // hPa by default
  const auto msgs = feedAll(p, bytes("0.01,0,0,9.8,1013.25\n"
                                     "0.02,0,0,9.8,\n"
                                     "0.03,0,0,9.8, 1013.5 \n"
                                     "0.04,0,0,9.8,101325\n"  // Pa as hPa: malformed
                                     "0.05,0,0,9.8,1013.75\n"));
  ASSERT_EQ(msgs.size(), 7u);  // 4 samples, 3 pressures
  const std::vector<std::size_t> sample_at = {0, 2, 3, 5}, pressure_at = {1, 4, 6};
  for (std::size_t k : sample_at) EXPECT_TRUE(std::holds_alternative<ImuSample>(msgs[k])) << k;
  for (std::size_t k : pressure_at)
    EXPECT_TRUE(std::holds_alternative<PressureSample>(msgs[k])) << k;
  const auto pressures = only<PressureSample>(msgs);
  ASSERT_EQ(pressures.size(), 3u);
  EXPECT_DOUBLE_EQ(pressures[0].pressure, 101325.0);
  EXPECT_DOUBLE_EQ(pressures[1].pressure, 101350.0);
  EXPECT_DOUBLE_EQ(pressures[2].pressure, 101375.0);
  EXPECT_DOUBLE_EQ(std::get<ImuSample>(msgs[5]).t, 0.05);
  EXPECT_EQ(p.counters().checksum_errors, 1u);
  EXPECT_EQ(p.lastError(),
            "field 5 (p): p = 101325 read as hPa is 101325 hPa, not a barometer's reading "
            "(300-1100 hPa); set ~csv_pressure_unit (hPa now): Pa would read it as 1013.25 hPa");

  // The same stream in kPa and Pa.
  layout.pressure_unit = CsvImportOptions::PressureUnit::kKilopascal;
  CsvStreamParser pk(layout);
  const auto kpa = only<PressureSample>(feedAll(pk, bytes("0.01,0,0,9.8,101.325\n")));
  ASSERT_EQ(kpa.size(), 1u);
  EXPECT_DOUBLE_EQ(kpa[0].pressure, 101325.0);
  layout.pressure_unit = CsvImportOptions::PressureUnit::kPascal;
  CsvStreamParser pp(layout);
  EXPECT_TRUE(only<PressureSample>(feedAll(pp, bytes("0.01,0,0,9.8,1013.25\n"))).empty());
  EXPECT_EQ(pp.lastError(),
            "field 5 (p): p = 1013.25 read as Pa is 10.1325 hPa, not a barometer's reading "
            "(300-1100 hPa); set ~csv_pressure_unit (Pa now): hPa would read it as 1013.25 hPa");
  // Not a number at all.
  CsvStreamParser px(layout);
  feedAll(px, bytes("0.01,0,0,9.8,high\n"));
  EXPECT_EQ(px.lastError(), "field 5 (p) 'high' is not a finite number");
}
