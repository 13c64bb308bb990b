// The command-line options of the recording formats, one place for pdr_import and pdr_offline:
// the CSV options (applyCsvOption), --rate HZ, --accel-range-g G, --gyro-range-dps D,
// --mag-tesla-per-lsb S (witmotion-log), --xsens-mag-field-ut F (xsens) and --uncalibrated
// (indoor-location), read into RecordingReadOptions; whether each applies to the --format given
// comes from the format table (recording_formats.h). Also --time-offset S, which every format
// takes (what it is added to, and its default, are the tool's). ROS-free.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/recording_formats.h"

namespace pdr_driver {

// Their --help lines (the CSV options' are kCsvOptionsHelp), indented by four.
extern const char* const kRecordingOptionsHelp;

class RecordingCommandLine {
 public:
  // Takes cli's current argument when it is one of the options (its value read and checked; a
  // bad one fails cli, exit 2); false when it is none of them.
  bool take(CommandLine& cli);

  // Fails cli (exit 2) naming the first option given that `format` does not take:
  // "--rate applies to --format witmotion-log".
  void check(const std::string& format, const CommandLine& cli) const;

  // Whether an option that `option` stands for was given.
  bool given(RecordingOption option) const;

  // --time-offset S [s] (0 to 4e9) when it was given, else `otherwise`.
  double timeOffset(double otherwise) const {
    return time_offset_ < 0.0 ? otherwise : time_offset_;
  }
  bool timeOffsetGiven() const { return time_offset_ >= 0.0; }

  RecordingReadOptions& options() { return options_; }
  const RecordingReadOptions& options() const { return options_; }

  // r.error of a read in `format`, and the option that would fix it where the reader says a
  // setting is missing or wrong and the option applies to the format: a WitMotion log without
  // time frames ": --rate HZ", a CSV's implausible pressure "; set --pressure-unit".
  static std::string errorOf(const ReadResult& r, const std::string& format);

 private:
  RecordingReadOptions options_;
  std::vector<std::pair<RecordingOption, std::string>> given_;  // each option's flag, in order
  double time_offset_ = -1.0;                                   // not given
};

}  // namespace pdr_driver
