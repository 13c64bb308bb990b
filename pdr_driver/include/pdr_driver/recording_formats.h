// The recording file formats the suite reads (./pdr import converts them to a bag, ./pdr offline
// runs the pipeline on them), in one table: their names, what each is, which read options apply
// to it, how a file recognises itself, and one read for all of them. ROS-free; a bag is not one
// of them (the tools read bags with rosbag). Output units as recording_readers.h.
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"
#include "pdr_driver/witmotion.h"

namespace pdr_driver {

// The read options a format may take, one bit each (RecordingFormat::options).
enum RecordingOption : unsigned {
  kCsvOption = 1u << 0,              // RecordingReadOptions::csv (units, columns, sensor files)
  kRateOption = 1u << 1,             // ::rate, for samples without device time
  kWitmotionRangesOption = 1u << 2,  // ::witmotion
  kXsensMagFieldOption = 1u << 3,    // ::xsens
  kUncalibratedOption = 1u << 4,     // ::indoor_location
  kWaypointsOption = 1u << 5,        // the format has surveyed positions beside the samples
};

struct RecordingFormat {
  const char* name;         // the --format name
  const char* description;  // one line
  unsigned options;         // RecordingOption bits
  // true: the stamps are the recording's own clock (Unix time, or the file's t column); false:
  // they start at 0 (a row count, a device counter, time since the app's start).
  bool own_clock;
  // Where its barometer readings come from (ReadResult::pressures); null: the format has none.
  const char* pressure;
};

// Every format, in the order the tools list them.
const std::vector<RecordingFormat>& recordingFormats();

// The format named `name`; null when there is none.
const RecordingFormat* findRecordingFormat(const std::string& name);

// The names, in order, between `separator`s: "csv, sensor-logger, ..., pdr-log".
std::string recordingFormatNames(const std::string& separator = ", ");

// The names of the formats taking every bit of `options`, as a list for a message: "csv",
// "indoor-location and oxiod", "a, b and c".
std::string formatsTaking(unsigned options);

// "" when `format` takes `option`, else "<flag> applies to --format <formatsTaking(option)>".
// `flag`: the tool's name of the option.
std::string optionMismatch(const std::string& format, RecordingOption option,
                           const std::string& flag);

// What a format's read takes besides the path; each field applies to the formats named.
struct RecordingReadOptions {
  CsvImportOptions csv;                   // csv
  double rate = 0.0;                      // witmotion-log: [Hz] of samples without time frames
  WitmotionRanges witmotion;              // witmotion-log
  XsensImportOptions xsens;               // xsens
  IndoorLocationOptions indoor_location;  // indoor-location
  // Where the surveyed positions of the formats taking kWaypointsOption go (null: not read):
  // indoor-location its TYPE_WAYPOINT, ipin-log its POSI lines, oxiod the Vicon track of the
  // viN.csv beside imuN.csv (readOxiodVicon, one a second). On the samples' clock (their t).
  std::vector<Waypoint>* waypoints = nullptr;
};

// Reads the recording at `path` in `format` with the format's reader (readImuCsv,
// readPhoneAppExport, readXsensText, readIndoorLocationTrace, readOxiodImu, readIpinLog,
// readByteLog with the WitMotion or the pdr parser), and with options.waypoints the surveyed
// positions (an OxIOD sequence's viN.csv that cannot be read, or an IPIN logfile's placeholder
// POSI, is then an error with setting kWaypoints). An unknown format is an error listing the
// known ones.
ReadResult readRecording(const std::string& format, const std::string& path,
                         const RecordingReadOptions& options = {});

// The format of `path` when it says so: a phone app's export by its header, or a GetSensorData
// logfile by its first data line (ipin-log; `how` set to what identified it, for the notes),
// else "bag" for a .bag and "csv" for a .csv extension (`how` left empty); "" when neither. `how`
// may be null.
std::string recogniseRecordingFormat(const std::string& path, std::string* how);

}  // namespace pdr_driver
