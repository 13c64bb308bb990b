// Named layouts of the exports popular phone apps write (Sensor Logger, phyphox), read with the
// CSV machinery of readImuCsv: a preset is data (the files of an export, their column names,
// their units), not a parser of its own. ROS-free. Output units as recording_readers.h.
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"

namespace pdr_driver {

// The apps, by their --format names.
constexpr const char* kSensorLoggerFormat = "sensor-logger";
constexpr const char* kPhyphoxFormat = "phyphox";

// Whether `format` is one of the names above.
bool isPhoneAppFormat(const std::string& format);

// Reads a phone app's export at `path` (`format` one of the names above):
// - sensor-logger: the folder of the app's zipped-CSV export, unzipped (one CSV per sensor:
//   TotalAcceleration.csv or Accelerometer.csv + Gravity.csv, Gyroscope.csv, Magnetometer.csv,
//   Barometer.csv, Metadata.csv; `time` in Unix ns). The accelerometer is the specific force with
//   gravity: TotalAcceleration.csv where the export has it (Android), else Accelerometer.csv
//   (gravity removed by the phone) plus Gravity.csv interpolated onto its stamps, with the signs
//   turned to the Android convention for an iPhone's export whose Metadata.csv says
//   standardisation false. Which one was read is in notes.
// - phyphox: one CSV file of its comma export ("Raw Data.csv" of "Acceleration (with g)", or a
//   single-file export), or the unzipped folder of a multi-sensor export (Accelerometer.csv or
//   Linear Acceleration.csv + Gravity.csv, Gyroscope.csv, Magnetometer.csv, Pressure.csv; `Time
//   (s)` since the experiment's start).
// A .zip is refused with an error that says to unzip it. Errors name the file, the line and the
// column.
ReadResult readPhoneAppExport(const std::string& path, const std::string& format);

// The format whose files `path` holds, when they say so unambiguously; "" otherwise. `why` (may
// be null) is set to what identified it, for the import notes.
std::string recognisePhoneAppExport(const std::string& path, std::string* why);

}  // namespace pdr_driver
