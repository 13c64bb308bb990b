// One-call encoders from physical values to device bytes, for emulators and tests:
// encode one sample -> the bytes a module would send. (WitMotion: see witmotion.h,
// encodeWitmotionSample / encodeWitmotionBle; firmware uses pdr_protocol_encode.h directly.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pdr_driver/messages.h"

namespace pdr_driver {

// Full-scale ranges written into pdr RAW_SAMPLE frames.
struct PdrEncodeRanges {
  uint8_t accel_fs_g = 16;
  uint16_t gyro_fs_dps = 2000;
  uint16_t mag_fs_ut = 4900;
};

// A pdr RAW_SAMPLE frame for sample (accel [m/s^2], gyro [rad/s] if has_gyro, mag [T] if
// has_mag, temperature if has_temperature); values beyond full scale saturate.
std::vector<uint8_t> encodePdrSample(const ImuSample& sample, uint16_t seq, uint32_t timestamp_us,
                                     const PdrEncodeRanges& ranges = {});
// A pdr STEP_EVENT frame (length [m], heading [rad] ENU yaw, period [s]); timestamp = step end.
std::vector<uint8_t> encodePdrStep(const OnboardStep& step, uint16_t seq, uint32_t timestamp_us);
// A pdr DEVICE_INFO frame (model and firmware cut to 16 characters).
std::vector<uint8_t> encodePdrDeviceInfo(const DeviceInfo& info, uint16_t seq,
                                         uint32_t timestamp_us);

// A `csv` protocol line with its newline: t,ax,ay,az,gx,gy,gz[,mx,my,mz] (mag in uT).
std::string encodeCsvSampleLine(const ImuSample& sample);

}  // namespace pdr_driver
