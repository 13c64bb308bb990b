#include "pdr_driver/pdr_parser.h"

#include <cmath>
#include <cstring>

#include "pdr_driver/pdr_protocol_encode.h"

namespace pdr_driver {
namespace {

int16_t le16(const uint8_t* p) { return static_cast<int16_t>(p[0] | (p[1] << 8)); }
uint16_t leu16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t leu32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

// Payload size each known type must have; 0 for unknown types (accepted when the CRC holds).
std::size_t expectedPayload(uint8_t type) {
  switch (type) {
    case PDR_TYPE_RAW_SAMPLE:
      return PDR_RAW_SAMPLE_PAYLOAD;
    case PDR_TYPE_STEP_EVENT:
      return PDR_STEP_EVENT_PAYLOAD;
    case PDR_TYPE_DEVICE_INFO:
      return PDR_DEVICE_INFO_PAYLOAD;
    default:
      return 0;
  }
}

// Table-driven CRC-16/CCITT-FALSE (same result as the header's bitwise pdr_crc16_update, which
// firmware keeps for its size; the tests check both on the same frames).
struct CrcTable {
  uint16_t v[256];
  constexpr CrcTable() : v() {
    for (int i = 0; i < 256; ++i) {
      uint16_t c = static_cast<uint16_t>(i << 8);
      for (int b = 0; b < 8; ++b)
        c = (c & 0x8000u) ? static_cast<uint16_t>((c << 1) ^ 0x1021u)
                          : static_cast<uint16_t>(c << 1);
      v[i] = c;
    }
  }
};
constexpr CrcTable kCrcTable;

uint16_t crc16(const uint8_t* p, std::size_t n) {
  uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < n; ++i)
    crc = static_cast<uint16_t>((crc << 8) ^ kCrcTable.v[((crc >> 8) ^ p[i]) & 0xFF]);
  return crc;
}

std::string fixedString(const uint8_t* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

}  // namespace

PdrParser::PdrParser() = default;

void PdrParser::reset() {
  buf_.clear();
  skipping_ = false;
  // The sequence and the clock keep running on the module across a link cut: keep tracking them
  // so the frames lost during the cut are counted.
}

void PdrParser::skipByte(std::size_t& pos) {
  ++pos;
  ++counters_.bytes_skipped;
  if (!skipping_) {
    ++counters_.resyncs;
    skipping_ = true;
  }
}

double PdrParser::deviceTime(uint32_t ts) {
  if (!clock_started_) {
    clock_started_ = true;
    unwrapped_us_ = ts;
  } else {
    const uint32_t forward = ts - last_timestamp_;  // modulo 2^32
    if (forward < 0x80000000u) {
      unwrapped_us_ += forward;
    } else {
      ++clock_resets_;  // went backwards: the module restarted its clock
      unwrapped_us_ = ts;
    }
  }
  last_timestamp_ = ts;
  return static_cast<double>(unwrapped_us_) * 1e-6;
}

void PdrParser::feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) {
  counters_.bytes += size;
  buf_.insert(buf_.end(), data, data + size);
  std::size_t pos = 0;
  while (pos < buf_.size()) {
    const uint8_t* f = buf_.data() + pos;
    const std::size_t avail = buf_.size() - pos;
    if (f[0] != PDR_SYNC0) {
      skipByte(pos);
      continue;
    }
    if (avail < 2) break;
    if (f[1] != PDR_SYNC1) {
      skipByte(pos);
      continue;
    }
    if (avail < 3) break;
    const std::size_t len = f[2];
    if (len < PDR_LEN_OVERHEAD) {
      skipByte(pos);
      continue;
    }
    if (avail < 4) break;
    // A known type with the wrong length is a corrupt length byte: do not wait for its bytes.
    const std::size_t expected = expectedPayload(f[3]);
    if (expected != 0 && len != PDR_LEN_OVERHEAD + expected) {
      ++counters_.checksum_errors;
      skipByte(pos);
      continue;
    }
    const std::size_t total = 3 + len + PDR_CRC_SIZE;
    if (avail < total) break;
    const uint16_t crc = crc16(f + 2, 1 + len);
    if (crc != leu16(f + 3 + len)) {
      ++counters_.checksum_errors;
      skipByte(pos);
      continue;
    }
    skipping_ = false;
    handle(f, out);
    pos += total;
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos));
}

void PdrParser::handle(const uint8_t* f, std::vector<Message>& out) {
  ++counters_.frames;
  const uint8_t type = f[3];
  const uint16_t seq = leu16(f + 4);
  const uint32_t lost = sequence_.update(seq);
  if (lost > 0) {
    ++counters_.sequence_gaps;
    counters_.frames_lost += lost;
  }
  const double t = deviceTime(leu32(f + 6));
  const uint8_t* p = f + PDR_HEADER_SIZE;
  switch (type) {
    case PDR_TYPE_RAW_SAMPLE: {
      const uint8_t flags = p[0];
      const double accel_fs = p[1], gyro_fs = leu16(p + 2), mag_fs = leu16(p + 4);
      if (accel_fs == 0.0) {
        ++malformed_;  // a zero range cannot be right
        return;
      }
      ImuSample s;
      s.t = t;
      s.has_device_time = true;
      s.has_sequence = true;
      s.sequence = seq;
      for (int i = 0; i < 3; ++i) {
        s.accel[i] = le16(p + 6 + 2 * i) / 32768.0 * accel_fs * 9.80665;
        s.gyro[i] = le16(p + 12 + 2 * i) / 32768.0 * gyro_fs * M_PI / 180.0;
        s.mag[i] = le16(p + 18 + 2 * i) / 32768.0 * mag_fs * 1e-6;
      }
      s.has_gyro = (flags & PDR_FLAG_GYRO) != 0;
      if (!s.has_gyro) s.gyro.setZero();
      s.has_mag = (flags & PDR_FLAG_MAG) != 0;
      if (!s.has_mag) s.mag.setZero();
      s.has_temperature = (flags & PDR_FLAG_TEMPERATURE) != 0;
      s.temperature = s.has_temperature ? le16(p + 24) / 100.0 : 0.0;
      ++counters_.samples;
      out.emplace_back(s);
      break;
    }
    case PDR_TYPE_STEP_EVENT: {
      OnboardStep e;
      e.t = t;
      e.sequence = seq;
      e.index = leu32(p);
      e.length = leu16(p + 4) / 1000.0;
      e.heading = le16(p + 6) / 10000.0;
      e.period = leu16(p + 8) / 1000.0;
      out.emplace_back(e);
      break;
    }
    case PDR_TYPE_DEVICE_INFO: {
      DeviceInfo d;
      d.protocol_version = p[0];
      d.sample_rate = leu16(p + 1) / 100.0;
      d.serial_number = leu32(p + 3);
      d.model = fixedString(p + 7, 16);
      d.firmware = fixedString(p + 23, 16);
      out.emplace_back(d);
      break;
    }
    default:
      ++counters_.unknown_frames;
      break;
  }
}

}  // namespace pdr_driver
