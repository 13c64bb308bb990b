// Parser of the `csv` text protocol for quick microcontroller sketches: one sample per line,
// `t,ax,ay,az,gx,gy,gz[,mx,my,mz]` with t [s, device clock], accel [m/s^2], gyro [rad/s],
// mag [uT]. Lines starting with '#' or a letter (headers, boot messages) are counted as
// unknown_frames; lines that do not parse count as checksum_errors.
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

// Parses one line (no newline) into a sample; false with the reason in error when malformed.
bool parseCsvSampleLine(const std::string& line, ImuSample& sample, std::string& error);

class CsvStreamParser : public StreamParser {
 public:
  static constexpr std::size_t kMaxLine = 512;
  void feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) override;
  void reset() override;
  const std::string& lastError() const { return last_error_; }

 private:
  void finishLine(std::vector<Message>& out);

  std::string line_;
  bool overflow_ = false;
  bool have_last_t_ = false;
  double last_t_ = 0.0;
  std::string last_error_;
};

}  // namespace pdr_driver
