// Parser of the `csv` text protocol: one sample per line. The default layout (quick
// microcontroller sketches) is `t,ax,ay,az,gx,gy,gz[,mx,my,mz]` with t [s, device clock],
// accel [m/s^2], gyro [rad/s], mag [uT]; a CsvLayout names other column orders, skipped columns,
// a pressure column, units and the delimiter (phone streaming apps). A line with a pressure
// gives a PressureSample after its ImuSample (the host stamps it as that sample, as WitMotion's
// 0x56). Lines starting with '#' or a letter (headers, boot messages) are counted as
// unknown_frames (unless the first column is skipped); lines that do not parse count as
// checksum_errors, the reason in lastError().
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"
#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

// What each field of a line holds, and the units.
struct CsvLayout {
  // Field i of a line: 0 = t, 1..3 = ax ay az, 4..6 = gx gy gz, 7..9 = mx my mz, 10 = p,
  // -1 = skipped.
  std::vector<int> fields = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  char delimiter = ',';
  double time_units_per_second = 1.0;  // t [s] = value / this
  double accel_scale = 1.0;            // to m/s^2
  double gyro_scale = 1.0;             // to rad/s
  double mag_scale = 1e-6;             // to T
  // Of p; a value outside 300-1100 hPa in it makes the line malformed (naming ~csv_pressure_unit).
  CsvImportOptions::PressureUnit pressure_unit = CsvImportOptions::PressureUnit::kHectopascal;
};

// Reads a column list such as "t,ax,ay,az,-,gx,gy,gz,p" (names t ax ay az gx gy gz mx my mz p,
// `-` for a field to skip; ax ay az required, the gyro and magnetometer triads complete or absent,
// each name once; without t the samples carry no device time) into layout.fields. False with the
// reason in error.
bool parseCsvColumns(const std::string& list, CsvLayout& layout, std::string& error);

// One line's values: the sample, and the pressure [Pa] when the layout has p and the line a value
// there (an empty p field: no reading on this line, the barometer being slower than the stream).
struct CsvLine {
  ImuSample sample;
  bool has_pressure = false;
  double pressure = 0.0;
};

// Parses one line (no newline); false with the reason in error when malformed. A line has as
// many fields as the layout, or, when the layout ends with the magnetometer triad, three fewer
// (a sample without mag).
bool parseCsvLine(const std::string& line, CsvLine& values, std::string& error,
                  const CsvLayout& layout = CsvLayout());

// parseCsvLine's sample alone.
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
