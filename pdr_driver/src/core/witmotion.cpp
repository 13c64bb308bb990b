#include "pdr_driver/witmotion.h"

#include <algorithm>
#include <cmath>

namespace pdr_driver {
namespace {

constexpr uint8_t kHeader = 0x55;
constexpr std::size_t kStandardSize = 11;
constexpr std::size_t kBleSize = 20;
constexpr double kDegToRad = M_PI / 180.0;
constexpr int kLockStreak = 5;  // consecutive frames of one variant before auto mode locks on it

int16_t le16(const uint8_t* p) { return static_cast<int16_t>(p[0] | (p[1] << 8)); }
int32_t le32(const uint8_t* p) {
  return static_cast<int32_t>(static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
                              (static_cast<uint32_t>(p[2]) << 16) |
                              (static_cast<uint32_t>(p[3]) << 24));
}
double scaled(int16_t raw, double range) { return raw / 32768.0 * range; }

bool isStandardType(uint8_t t) { return t >= 0x50 && t <= 0x5A; }
bool isBleType(uint8_t t) { return t == 0x61 || t == 0x71; }

uint8_t checksum(const uint8_t* f) {
  unsigned sum = 0;
  for (std::size_t i = 0; i < 10; ++i) sum += f[i];
  return static_cast<uint8_t>(sum & 0xFF);
}

}  // namespace

WitmotionParser::WitmotionParser(const WitmotionRanges& ranges, WitmotionVariant variant)
    : ranges_(ranges), wanted_(variant), locked_(variant) {}

void WitmotionParser::reset() {
  base_ += buf_.size();
  buf_.clear();
  skipping_ = false;
  pending_accel_ = false;
  contiguous_ = false;
  time_valid_for_next_ = false;
  streak_ = 0;
  locked_ = wanted_;
}

void WitmotionParser::skipByte(std::size_t& pos) {
  ++pos;
  ++counters_.bytes_skipped;
  if (!skipping_) {
    ++counters_.resyncs;
    skipping_ = true;
  }
  contiguous_ = false;
  time_valid_for_next_ = false;
  if (pending_accel_) {
    pending_accel_ = false;
    ++counters_.unpaired;
  }
}

void WitmotionParser::noteVariant(WitmotionVariant v) {
  if (locked_ != WitmotionVariant::kAuto) return;
  if (streak_variant_ == v) {
    if (++streak_ >= kLockStreak) locked_ = v;
  } else {
    streak_variant_ = v;
    streak_ = 1;
  }
}

void WitmotionParser::feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) {
  counters_.bytes += size;
  buf_.insert(buf_.end(), data, data + size);
  std::size_t pos = 0;
  while (pos < buf_.size()) {
    const std::size_t avail = buf_.size() - pos;
    const uint8_t* f = buf_.data() + pos;
    if (f[0] != kHeader) {
      skipByte(pos);
      continue;
    }
    if (avail < 2) break;
    const uint8_t type = f[1];
    const bool standard_ok = locked_ != WitmotionVariant::kBle && isStandardType(type);
    const bool ble_ok = locked_ != WitmotionVariant::kStandard && isBleType(type);
    if (standard_ok) {
      if (avail < kStandardSize) break;
      if (checksum(f) != f[10]) {
        ++counters_.checksum_errors;
        skipByte(pos);
        continue;
      }
      skipping_ = false;
      frame_offset_ = base_ + pos;
      handleStandard(f, out);
      noteVariant(WitmotionVariant::kStandard);
      pos += kStandardSize;
      contiguous_ = true;
    } else if (ble_ok) {
      if (avail < kBleSize) break;
      // No checksum: a frame is only accepted when the byte after it, if already received, starts
      // the next frame (catches a frame shortened by a lost byte).
      if (avail > kBleSize && f[kBleSize] != kHeader) {
        ++counters_.checksum_errors;
        skipByte(pos);
        continue;
      }
      skipping_ = false;
      frame_offset_ = base_ + pos;
      handleBle(f, out);
      noteVariant(WitmotionVariant::kBle);
      pos += kBleSize;
      contiguous_ = true;
    } else {
      skipByte(pos);
    }
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos));
  base_ += pos;
}

void WitmotionParser::handleStandard(const uint8_t* f, std::vector<Message>& out) {
  const uint8_t type = f[1];
  const uint8_t* d = f + 2;
  const int16_t v0 = le16(d), v1 = le16(d + 2), v2 = le16(d + 4), v3 = le16(d + 6);
  ++counters_.frames;
  ++state_.frames_by_type[type - 0x50];
  const bool follows_directly = contiguous_;
  // An acceleration waiting for its rate is broken by any frame other than the rate.
  if (pending_accel_ && type != 0x52) {
    pending_accel_ = false;
    ++counters_.unpaired;
  }
  const bool time_before = time_valid_for_next_ && follows_directly;
  time_valid_for_next_ = false;
  switch (type) {
    case 0x50: {
      state_.chip_year = d[0];
      state_.chip_month = d[1];
      const unsigned ms = static_cast<unsigned>(d[6] | (d[7] << 8));
      state_.chip_time = d[2] * 86400.0 + d[3] * 3600.0 + d[4] * 60.0 + d[5] + ms / 1000.0;
      time_valid_for_next_ = true;
      break;
    }
    case 0x51:
      accel_ = Eigen::Vector3d(scaled(v0, ranges_.accel_g), scaled(v1, ranges_.accel_g),
                               scaled(v2, ranges_.accel_g)) *
               kStandardGravity;
      accel_temperature_ = v3 / 100.0;
      state_.temperature = accel_temperature_;
      accel_has_time_ = time_before;
      accel_offset_ = frame_offset_;
      accel_time_ = state_.chip_time;
      pending_accel_ = true;
      break;
    case 0x52: {
      if (!pending_accel_ || !follows_directly) {
        // A rate without the acceleration of its own period: never pair it with a stale one.
        if (pending_accel_) pending_accel_ = false;
        ++counters_.unpaired;
        break;
      }
      pending_accel_ = false;
      ImuSample s;
      s.accel = accel_;
      s.has_gyro = true;
      s.gyro = Eigen::Vector3d(scaled(v0, ranges_.gyro_dps), scaled(v1, ranges_.gyro_dps),
                               scaled(v2, ranges_.gyro_dps)) *
               kDegToRad;
      s.has_temperature = true;
      s.temperature = accel_temperature_;
      s.has_device_time = accel_has_time_;
      s.t = accel_has_time_ ? accel_time_ : 0.0;
      s.has_stream_offset = true;
      s.stream_offset = accel_offset_;
      ++counters_.samples;
      out.emplace_back(s);
      break;
    }
    case 0x53:
      state_.roll_pitch_yaw =
          Eigen::Vector3d(scaled(v0, ranges_.angle_deg), scaled(v1, ranges_.angle_deg),
                          scaled(v2, ranges_.angle_deg)) *
          kDegToRad;
      state_.version = static_cast<uint16_t>(v3);
      break;
    case 0x54: {
      state_.mag = Eigen::Vector3d(v0, v1, v2) * ranges_.mag_tesla_per_lsb;
      MagSample m;
      m.mag = state_.mag;
      out.emplace_back(m);
      break;
    }
    case 0x55:
      state_.port = {v0, v1, v2, v3};
      break;
    case 0x56: {
      state_.pressure = le32(d);
      state_.altitude = le32(d + 4) / 100.0;
      PressureSample ps;
      ps.pressure = state_.pressure;
      ps.altitude = state_.altitude;
      out.emplace_back(ps);
      break;
    }
    case 0x57:
      state_.longitude_raw = le32(d);
      state_.latitude_raw = le32(d + 4);
      break;
    case 0x58:
      state_.gps_height = v0 / 10.0;
      state_.gps_yaw = v1 / 100.0;
      state_.gps_speed = le32(d + 4) / 1000.0;
      break;
    case 0x59:
      state_.quaternion = {v0 / 32768.0, v1 / 32768.0, v2 / 32768.0, v3 / 32768.0};
      break;
    case 0x5A:
      state_.satellites = v0;
      state_.pdop = v1 / 100.0;
      state_.hdop = v2 / 100.0;
      state_.vdop = v3 / 100.0;
      break;
    default:
      break;
  }
  last_type_ = type;
}

void WitmotionParser::handleBle(const uint8_t* f, std::vector<Message>& out) {
  if (pending_accel_) {
    pending_accel_ = false;
    ++counters_.unpaired;
  }
  ++counters_.frames;
  if (f[1] == 0x71) {
    ++state_.ble_register_frames;
    ++counters_.unknown_frames;
    return;
  }
  ++state_.ble_data_frames;
  int16_t v[9];
  for (int i = 0; i < 9; ++i) v[i] = le16(f + 2 + 2 * i);
  ImuSample s;
  s.has_stream_offset = true;
  s.stream_offset = frame_offset_;
  s.accel = Eigen::Vector3d(scaled(v[0], ranges_.accel_g), scaled(v[1], ranges_.accel_g),
                            scaled(v[2], ranges_.accel_g)) *
            kStandardGravity;
  s.has_gyro = true;
  s.gyro = Eigen::Vector3d(scaled(v[3], ranges_.gyro_dps), scaled(v[4], ranges_.gyro_dps),
                           scaled(v[5], ranges_.gyro_dps)) *
           kDegToRad;
  state_.roll_pitch_yaw =
      Eigen::Vector3d(scaled(v[6], ranges_.angle_deg), scaled(v[7], ranges_.angle_deg),
                      scaled(v[8], ranges_.angle_deg)) *
      kDegToRad;
  ++counters_.samples;
  out.emplace_back(s);
}

int16_t witmotionRaw(double value, double range) {
  const double raw = std::round(value / range * 32768.0);
  return static_cast<int16_t>(std::clamp(raw, -32768.0, 32767.0));
}

std::array<uint8_t, 11> encodeWitmotionFrame(uint8_t type, int16_t d0, int16_t d1, int16_t d2,
                                             int16_t d3) {
  std::array<uint8_t, 11> f{};
  f[0] = kHeader;
  f[1] = type;
  const int16_t d[4] = {d0, d1, d2, d3};
  for (int i = 0; i < 4; ++i) {
    const auto u = static_cast<uint16_t>(d[i]);
    f[2 + 2 * i] = static_cast<uint8_t>(u & 0xFF);
    f[3 + 2 * i] = static_cast<uint8_t>(u >> 8);
  }
  f[10] = checksum(f.data());
  return f;
}

std::array<uint8_t, 11> encodeWitmotionPressure(int32_t pressure_pa, int32_t altitude_cm) {
  auto lo = [](int32_t v) { return static_cast<int16_t>(static_cast<uint32_t>(v) & 0xFFFF); };
  auto hi = [](int32_t v) { return static_cast<int16_t>(static_cast<uint32_t>(v) >> 16); };
  return encodeWitmotionFrame(0x56, lo(pressure_pa), hi(pressure_pa), lo(altitude_cm),
                              hi(altitude_cm));
}

std::vector<uint8_t> encodeWitmotionSample(const ImuSample& s, const WitmotionRanges& r,
                                           const WitmotionEncodeOptions& o,
                                           const Eigen::Vector3d& rpy) {
  std::vector<uint8_t> out;
  auto append = [&out](const std::array<uint8_t, 11>& f) {
    out.insert(out.end(), f.begin(), f.end());
  };
  if (o.time_frame) {
    // Chip time of day 1: t must lie in [0, 27 days).
    const double t = std::max(0.0, s.t);
    const auto total_ms = static_cast<uint64_t>(std::llround(t * 1000.0));
    const unsigned ms = total_ms % 1000;
    const uint64_t secs = total_ms / 1000;
    const auto sec = static_cast<uint8_t>(secs % 60), min = static_cast<uint8_t>(secs / 60 % 60),
               hour = static_cast<uint8_t>(secs / 3600 % 24),
               day = static_cast<uint8_t>(secs / 86400);
    std::array<uint8_t, 11> f{};
    f[0] = kHeader;
    f[1] = 0x50;
    f[2] = 26;  // year 2026
    f[3] = 1;   // month
    f[4] = day;
    f[5] = hour;
    f[6] = min;
    f[7] = sec;
    f[8] = static_cast<uint8_t>(ms & 0xFF);
    f[9] = static_cast<uint8_t>(ms >> 8);
    f[10] = checksum(f.data());
    append(f);
  }
  const double g = kStandardGravity;
  append(encodeWitmotionFrame(0x51, witmotionRaw(s.accel.x() / g, r.accel_g),
                              witmotionRaw(s.accel.y() / g, r.accel_g),
                              witmotionRaw(s.accel.z() / g, r.accel_g),
                              static_cast<int16_t>(std::lround(s.temperature * 100.0))));
  const double k = 180.0 / M_PI;
  append(encodeWitmotionFrame(0x52, witmotionRaw(s.gyro.x() * k, r.gyro_dps),
                              witmotionRaw(s.gyro.y() * k, r.gyro_dps),
                              witmotionRaw(s.gyro.z() * k, r.gyro_dps), 0));
  if (o.angles) {
    append(encodeWitmotionFrame(0x53, witmotionRaw(rpy.x() * k, r.angle_deg),
                                witmotionRaw(rpy.y() * k, r.angle_deg),
                                witmotionRaw(rpy.z() * k, r.angle_deg), 0));
  }
  if (o.mag && s.has_mag) {
    auto mraw = [&r](double v) {
      return static_cast<int16_t>(
          std::clamp(std::round(v / r.mag_tesla_per_lsb), -32768.0, 32767.0));
    };
    append(encodeWitmotionFrame(0x54, mraw(s.mag.x()), mraw(s.mag.y()), mraw(s.mag.z()),
                                static_cast<int16_t>(std::lround(s.temperature * 100.0))));
  }
  return out;
}

std::array<uint8_t, 20> encodeWitmotionBle(const ImuSample& s, const WitmotionRanges& r,
                                           const Eigen::Vector3d& rpy) {
  std::array<uint8_t, 20> f{};
  f[0] = kHeader;
  f[1] = 0x61;
  const double g = kStandardGravity, k = 180.0 / M_PI;
  const int16_t v[9] = {
      witmotionRaw(s.accel.x() / g, r.accel_g), witmotionRaw(s.accel.y() / g, r.accel_g),
      witmotionRaw(s.accel.z() / g, r.accel_g), witmotionRaw(s.gyro.x() * k, r.gyro_dps),
      witmotionRaw(s.gyro.y() * k, r.gyro_dps), witmotionRaw(s.gyro.z() * k, r.gyro_dps),
      witmotionRaw(rpy.x() * k, r.angle_deg),   witmotionRaw(rpy.y() * k, r.angle_deg),
      witmotionRaw(rpy.z() * k, r.angle_deg)};
  for (int i = 0; i < 9; ++i) {
    const auto u = static_cast<uint16_t>(v[i]);
    f[2 + 2 * i] = static_cast<uint8_t>(u & 0xFF);
    f[3 + 2 * i] = static_cast<uint8_t>(u >> 8);
  }
  return f;
}

}  // namespace pdr_driver
