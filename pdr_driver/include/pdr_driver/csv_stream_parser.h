// Parser of the `csv` text protocol: one sample per line. The default layout (quick
// microcontroller sketches) is `t,ax,ay,az,gx,gy,gz[,mx,my,mz]` with t [s, device clock],
// accel [m/s^2], gyro [rad/s], mag [uT]; a CsvLayout names other column orders, skipped columns,
// units and the delimiter (phone streaming apps). Lines starting with '#' or a letter (headers,
// boot messages) are counted as unknown_frames (unless the first column is skipped); lines that
// do not parse count as checksum_errors, the reason in lastError().
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

// What each field of a line holds, and the units.
struct CsvLayout {
  // Field i of a line: 0 = t, 1..3 = ax ay az, 4..6 = gx gy gz, 7..9 = mx my mz, -1 = skipped.
  std::vector<int> fields = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  char delimiter = ',';
  double time_units_per_second = 1.0;  // t [s] = value / this
  double accel_scale = 1.0;            // to m/s^2
  double gyro_scale = 1.0;             // to rad/s
  double mag_scale = 1e-6;             // to T
};

// Reads a column list such as "t,ax,ay,az,-,gx,gy,gz" (names t ax ay az gx gy gz mx my mz, `-` for
// a field to skip; ax ay az required, the gyro and magnetometer triads complete or absent, each
// name once; without t the samples carry no device time) into layout.fields. False with the
// reason in error.
bool parseCsvColumns(const std::string& list, CsvLayout& layout, std::string& error);

// Parses one line (no newline) into a sample; false with the reason in error when malformed.
// A line has as many fields as the layout, or, when the layout ends with the magnetometer
// triad, three fewer (a sample without mag).
bool parseCsvSampleLine(const std::string& line, ImuSample& sample, std::string& error,
                        const CsvLayout& layout = CsvLayout());

class CsvStreamParser : public StreamParser {
 public:
  explicit CsvStreamParser(CsvLayout layout = CsvLayout()) : layout_(std::move(layout)) {}
  static constexpr std::size_t kMaxLine = 512;
  void feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) override;
  void reset() override;
  std::size_t pendingBytes() const override { return line_.size(); }
  const std::string& lastError() const { return last_error_; }

 private:
  void finishLine(std::vector<Message>& out);

  CsvLayout layout_;
  std::string line_;
  bool overflow_ = false;
  bool have_last_t_ = false;
  double last_t_ = 0.0;
  std::string last_error_;
};

}  // namespace pdr_driver
