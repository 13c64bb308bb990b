// WitMotion protocols: the standard 11-byte frames (0x55, type 0x50..0x5A, four little-endian
// int16, checksum = low byte of the sum of the first ten bytes) and the BLE 5.0 models' 20-byte
// frames (0x55 0x61: ax ay az, wx wy wz, roll pitch yaw; no checksum; 0x55 0x71 register replies).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pdr_driver/messages.h"
#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

constexpr double kStandardGravity = 9.80665;  // [m/s^2]

// Full-scale ranges: physical = raw / 32768 * range.
struct WitmotionRanges {
  double accel_g = 16.0;            // [g]
  double gyro_dps = 2000.0;         // [deg/s]
  double angle_deg = 180.0;         // [deg]
  double mag_tesla_per_lsb = 1e-7;  // [T/LSB]; model dependent (1 mG per LSB by default)
};

enum class WitmotionVariant { kAuto, kStandard, kBle };

// Everything the last frames of each type said (besides the emitted samples).
struct WitmotionState {
  std::array<uint64_t, 11> frames_by_type{};  // standard frames 0x50..0x5A
  uint64_t ble_data_frames = 0;               // 0x61
  uint64_t ble_register_frames = 0;           // 0x71
  double chip_time = 0.0;                     // [s] 0x50: day*86400 + h*3600 + min*60 + s + ms/1000
  int chip_year = 0, chip_month = 0;
  double temperature = 0.0;                                  // [degC] 0x51 fourth field / 100
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();  // [rad] 0x53 or BLE
  uint16_t version = 0;                                      // 0x53 fourth field
  Eigen::Vector3d mag = Eigen::Vector3d::Zero();             // [T] 0x54
  std::array<int16_t, 4> port{};                             // 0x55 D0..D3 raw
  int32_t pressure = 0;                                      // [Pa] 0x56
  double altitude = 0.0;                                     // [m] 0x56 (sent in cm)
  int32_t longitude_raw = 0, latitude_raw = 0;               // 0x57, ddmm.mmmmm * 1e5 as sent
  double gps_height = 0.0;                                   // [m] 0x58 (0.1 m)
  double gps_yaw = 0.0;                                      // [deg] 0x58 (0.01 deg)
  double gps_speed = 0.0;                                    // [km/h] 0x58 (0.001 km/h)
  std::array<double, 4> quaternion{};                        // 0x59 q0..q3 (raw / 32768)
  int satellites = 0;                                        // 0x5A
  double pdop = 0.0, hdop = 0.0, vdop = 0.0;                 // 0x5A (0.01)
};

class WitmotionParser : public StreamParser {
 public:
  explicit WitmotionParser(const WitmotionRanges& ranges = {},
                           WitmotionVariant variant = WitmotionVariant::kAuto);
  void feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) override;
  void reset() override;
  std::size_t pendingBytes() const override { return buf_.size(); }
  const WitmotionState& state() const { return state_; }
  WitmotionVariant lockedVariant() const { return locked_; }

 private:
  void skipByte(std::size_t& pos);
  void handleStandard(const uint8_t* f, std::vector<Message>& out);
  void handleBle(const uint8_t* f, std::vector<Message>& out);
  void noteVariant(WitmotionVariant v);

  WitmotionRanges ranges_;
  WitmotionVariant wanted_;
  WitmotionVariant locked_;
  WitmotionVariant streak_variant_ = WitmotionVariant::kAuto;
  int streak_ = 0;
  WitmotionState state_;
  std::vector<uint8_t> buf_;
  uint64_t base_ = 0;          // stream offset of buf_[0]
  uint64_t frame_offset_ = 0;  // stream offset of the frame being handled
  bool skipping_ = false;
  // Pairing: an acceleration frame waits for the rate frame that must follow it directly in the
  // byte stream (the module sends its frames in ascending type order each period). Anything in
  // between (garbage, a bad frame, another type) means the pair is broken.
  bool pending_accel_ = false;
  bool contiguous_ = false;  // no byte skipped since the last valid frame
  uint8_t last_type_ = 0;
  Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();
  double accel_temperature_ = 0.0;
  bool accel_has_time_ = false;
  double accel_time_ = 0.0;
  uint64_t accel_offset_ = 0;
  bool time_valid_for_next_ = false;  // a 0x50 frame directly precedes
};

// Saturating conversion physical -> raw int16 for a full-scale range (raw = v / range * 32768).
int16_t witmotionRaw(double value, double range);

// One standard frame: 0x55, type, four int16 little-endian, checksum.
std::array<uint8_t, 11> encodeWitmotionFrame(uint8_t type, int16_t d0, int16_t d1, int16_t d2,
                                             int16_t d3);

// A 0x56 frame: static pressure [Pa] and the module's altitude [cm], each int32 little-endian.
std::array<uint8_t, 11> encodeWitmotionPressure(int32_t pressure_pa, int32_t altitude_cm);

struct WitmotionEncodeOptions {
  bool time_frame = false;  // prepend 0x50 carrying sample.t as chip time (day 1)
  bool angles = false;      // append 0x53 with `roll_pitch_yaw`
  bool mag = true;          // append 0x54 when sample.has_mag
};

// One sample period as a module sends it: [0x50] 0x51 0x52 [0x53] [0x54]. Units as ImuSample.
std::vector<uint8_t> encodeWitmotionSample(const ImuSample& sample, const WitmotionRanges& ranges,
                                           const WitmotionEncodeOptions& options = {},
                                           const Eigen::Vector3d& roll_pitch_yaw = {0, 0, 0});

// One BLE 5.0 data frame (0x55 0x61, 20 bytes).
std::array<uint8_t, 20> encodeWitmotionBle(const ImuSample& sample, const WitmotionRanges& ranges,
                                           const Eigen::Vector3d& roll_pitch_yaw = {0, 0, 0});

}  // namespace pdr_driver
