#include "pdr_driver/witmotion_commands.h"

#include <cmath>
#include <cstdio>

#include "pdr_driver/decimal_number.h"

namespace pdr_driver {
namespace {

struct RateCode {
  double hz;
  uint8_t code;
};

// RRATE's codes (WitMotion's protocol); 0x0A, 125 Hz, exists on the WT931 only and is left out.
constexpr RateCode kRateCodes[] = {{0.2, 0x01}, {0.5, 0x02}, {1, 0x03},  {2, 0x04},   {5, 0x05},
                                   {10, 0x06},  {20, 0x07},  {50, 0x08}, {100, 0x09}, {200, 0x0B}};
constexpr double kWt931OnlyRate = 125.0;  // [Hz]

}  // namespace

std::array<uint8_t, 5> witmotionRegisterWrite(uint8_t reg, uint16_t value) {
  return {0xFF, 0xAA, reg, static_cast<uint8_t>(value & 0xFF), static_cast<uint8_t>(value >> 8)};
}

bool witmotionRateCode(double rate_hz, uint8_t& code) {
  for (const RateCode& r : kRateCodes) {
    if (std::abs(rate_hz - r.hz) < 1e-9) {
      code = r.code;
      return true;
    }
  }
  return false;
}

std::string witmotionRateList() {
  std::string list;
  for (const RateCode& r : kRateCodes) list += (list.empty() ? "" : ", ") + formatNumber(r.hz);
  return list;
}

std::vector<double> witmotionStreamRates() {
  std::vector<double> rates;
  for (const RateCode& r : kRateCodes) rates.push_back(r.hz);
  rates.push_back(kWt931OnlyRate);
  return rates;
}

bool witmotionRateCommands(double rate_hz, bool save, const std::string& parameter,
                           std::vector<WitmotionCommand>& out, std::string& error) {
  uint8_t code = 0;
  if (!witmotionRateCode(rate_hz, code)) {
    error = "parameter " + parameter + " = " + formatNumber(rate_hz) +
            ": no WitMotion output rate (allowed: " + witmotionRateList() +
            " Hz, or 0 to leave the module as it is)";
    return false;
  }
  char rrate[48];
  std::snprintf(rrate, sizeof rrate, "output rate %s Hz (RRATE 0x%02X)",
                formatNumber(rate_hz).c_str(), code);
  out.clear();
  out.push_back({witmotionRegisterWrite(kWitmotionRegUnlock, kWitmotionUnlockKey), "unlock"});
  out.push_back({witmotionRegisterWrite(kWitmotionRegRate, code), rrate});
  if (save) out.push_back({witmotionRegisterWrite(kWitmotionRegSave, 0), "save"});
  return true;
}

std::string hexBytes(const uint8_t* data, std::size_t size) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < size; ++i) {
    std::snprintf(b, sizeof b, "%02X", data[i]);
    s += (i ? " " : "") + std::string(b);
  }
  return s;
}

}  // namespace pdr_driver
