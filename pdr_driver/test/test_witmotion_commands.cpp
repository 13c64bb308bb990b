// The commands that set a WitMotion module's output rate, against the bytes of WitMotion's
// published protocol written out here (not taken from the encoder): FF AA <reg> <low> <high>,
// unlock FF AA 69 88 B5, RRATE (register 0x03) codes 0x01 0.2 Hz ... 0x0B 200 Hz, save
// FF AA 00 00 00.
#include <gtest/gtest.h>

#include <vector>

#include "pdr_driver/witmotion_commands.h"

namespace pdr_driver {
namespace {

using Bytes = std::vector<uint8_t>;

std::vector<Bytes> sequence(double hz, bool save) {
  std::vector<WitmotionCommand> cmds;
  std::string error;
  EXPECT_TRUE(witmotionRateCommands(hz, save, "~witmotion_rate", cmds, error)) << error;
  std::vector<Bytes> out;
  for (const auto& c : cmds) out.emplace_back(c.bytes.begin(), c.bytes.end());
  return out;
}

TEST(WitmotionCommands, UnlockThenRateForEveryDocumentedRate) {
  const Bytes unlock = {0xFF, 0xAA, 0x69, 0x88, 0xB5};
  const std::vector<std::pair<double, uint8_t>> table = {
      {0.2, 0x01}, {0.5, 0x02}, {1, 0x03},  {2, 0x04},   {5, 0x05},
      {10, 0x06},  {20, 0x07},  {50, 0x08}, {100, 0x09}, {200, 0x0B}};
  for (const auto& [hz, code] : table) {
    const auto s = sequence(hz, false);
    ASSERT_EQ(s.size(), 2u) << hz;
    EXPECT_EQ(s[0], unlock) << hz;
    EXPECT_EQ(s[1], (Bytes{0xFF, 0xAA, 0x03, code, 0x00})) << hz << " Hz";
  }
}

TEST(WitmotionCommands, SaveComesLast) {
  const auto s = sequence(100, true);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (Bytes{0xFF, 0xAA, 0x69, 0x88, 0xB5}));
  EXPECT_EQ(s[1], (Bytes{0xFF, 0xAA, 0x03, 0x09, 0x00}));
  EXPECT_EQ(s[2], (Bytes{0xFF, 0xAA, 0x00, 0x00, 0x00}));
}

TEST(WitmotionCommands, DescriptionsNameWhatIsSent) {
  std::vector<WitmotionCommand> cmds;
  std::string error;
  ASSERT_TRUE(witmotionRateCommands(200, true, "~witmotion_rate", cmds, error)) << error;
  ASSERT_EQ(cmds.size(), 3u);
  EXPECT_EQ(cmds[0].what, "unlock");
  EXPECT_EQ(cmds[1].what, "output rate 200 Hz (RRATE 0x0B)");
  EXPECT_EQ(cmds[2].what, "save");
  EXPECT_EQ(hexBytes(cmds[1].bytes.data(), cmds[1].bytes.size()), "FF AA 03 0B 00");
}

TEST(WitmotionCommands, ARateWithoutACodeNamesTheParameterAndTheValidRates) {
  std::vector<WitmotionCommand> cmds;
  std::string error;
  for (double hz : {125.0, 150.0, 0.0, -10.0, 1000.0, 99.5}) {
    EXPECT_FALSE(witmotionRateCommands(hz, false, "~witmotion_rate", cmds, error)) << hz;
    EXPECT_NE(error.find("parameter ~witmotion_rate = "), std::string::npos) << error;
    EXPECT_NE(error.find("0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200 Hz"), std::string::npos) << error;
  }
  EXPECT_FALSE(witmotionRateCommands(125, false, "~witmotion_rate", cmds, error));
  EXPECT_EQ(error,
            "parameter ~witmotion_rate = 125: no WitMotion output rate (allowed: 0.2, 0.5, 1, 2, "
            "5, 10, 20, 50, 100, 200 Hz, or 0 to leave the module as it is)");
}

TEST(WitmotionCommands, RegisterWriteIsLowByteFirst) {
  const auto w = witmotionRegisterWrite(0x1F, 0x1234);
  EXPECT_EQ(Bytes(w.begin(), w.end()), (Bytes{0xFF, 0xAA, 0x1F, 0x34, 0x12}));
}

}  // namespace
}  // namespace pdr_driver
