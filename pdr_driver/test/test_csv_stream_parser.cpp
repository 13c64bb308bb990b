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
