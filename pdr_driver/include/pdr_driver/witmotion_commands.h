// Commands to a WitMotion module (ROS-free): the register writes that set its output rate, as
// WitMotion's published protocol defines them. A register write is 5 bytes: 0xFF 0xAA, the
// register, the value's low byte, its high byte. The module takes a write only after the unlock
// (register 0x69, value 0xB588); save (register 0x00, value 0) keeps the settings over a power
// cycle. The BLE modules take the same bytes on their write characteristic.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pdr_driver {

constexpr uint8_t kWitmotionRegSave = 0x00;
constexpr uint8_t kWitmotionRegRate = 0x03;  // RRATE
constexpr uint8_t kWitmotionRegUnlock = 0x69;
constexpr uint16_t kWitmotionUnlockKey = 0xB588;

// The pause between two commands [s]: WitMotion asks for some tens of milliseconds; 100 ms
// leaves a margin for a flash write (save) and a Bluetooth link's latency.
constexpr double kWitmotionCommandPause = 0.1;

struct WitmotionCommand {
  std::array<uint8_t, 5> bytes;
  std::string what;  // "unlock", "output rate 100 Hz (RRATE 0x09)", "save"
};

// 0xFF 0xAA reg low high.
std::array<uint8_t, 5> witmotionRegisterWrite(uint8_t reg, uint16_t value);

// The RRATE code of an output rate [Hz]; false when the modules have none. 125 Hz (0x0A) is left
// out: only the WT931 has it.
bool witmotionRateCode(double rate_hz, uint8_t& code);

// "0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200".
std::string witmotionRateList();

// Every output rate a WitMotion module streams at [Hz]: the rates above and the WT931's 125 Hz
// (for recognising a module's rate from its arrivals).
std::vector<double> witmotionStreamRates();

// Unlock, the output rate, and with `save` the save to flash. A rate without a code: false, with
// an error naming `parameter` (e.g. "~witmotion_rate"), the value and the valid rates.
bool witmotionRateCommands(double rate_hz, bool save, const std::string& parameter,
                           std::vector<WitmotionCommand>& out, std::string& error);

// "FF AA 03 09 00".
std::string hexBytes(const uint8_t* data, std::size_t size);

}  // namespace pdr_driver
