#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "xsens_reader.h"

namespace pdr_fusion {
namespace test {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(XsensReader, TimesSamplesByPacketCounter) {
  const auto path = writeTemp("x.txt",
                              "Acquisition frequency: 100 Hz\n"
                              "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
                              "0.0\t8.2\t0.1\t5.9\t0.01\t0.02\t0.03\n"
                              "1.0\t8.2\t0.1\t5.9\t0.01\t0.02\t0.03\n"
                              "4.0\t1\t2\t3\t4\t5\t6\n");
  const auto rec = readXsensText(path);
  ASSERT_EQ(rec.rows.size(), 3u);
  EXPECT_FALSE(rec.has_mag);
  EXPECT_DOUBLE_EQ(rec.rows[2].t, 0.04);  // packets 2 and 3 are missing
  EXPECT_EQ(rec.rows[2].gyr, Eigen::Vector3d(4, 5, 6));
}

TEST(XsensReader, ErrorsNameFileAndLine) {
  const auto path = writeTemp("bad.txt",
                              "Acquisition frequency: 100 Hz\n"
                              "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
                              "0\t1\t2\tabc\t4\t5\t6\n");
  try {
    readXsensText(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:3: field 4 'abc'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(readXsensText(writeTemp("h.txt", "hello\n")), std::runtime_error);
}

TEST(JsonFields, NumbersListsAndPairs) {
  const std::string j =
      R"({"Height": 175.0, "UTurnBoundaries": [1316, 1474], )"
      R"("LeftFootEvents": [[527, 574], [641, 687]], "RightFootEvents": [[459, 507]]})";
  EXPECT_DOUBLE_EQ(jsonNumber(j, "Height", "f"), 175.0);
  EXPECT_EQ(jsonNumberList(j, "UTurnBoundaries", "f"), (std::vector<double>{1316, 1474}));
  EXPECT_EQ(jsonPairCount(j, "LeftFootEvents", "f"), 2u);
  EXPECT_EQ(jsonPairCount(j, "RightFootEvents", "f"), 1u);
  EXPECT_THROW(jsonNumber(j, "Weight", "f"), std::runtime_error);
}

}  // namespace
}  // namespace test
}  // namespace pdr_fusion
