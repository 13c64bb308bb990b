// The table of recording formats, their recognition and the one read (recording_formats.h).
#include "pdr_driver/recording_formats.h"

#include <filesystem>

#include "pdr_driver/ipin_log.h"
#include "pdr_driver/oxiod.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/phone_app_exports.h"

namespace pdr_driver {

const std::vector<RecordingFormat>& recordingFormats() {
  static const std::vector<RecordingFormat> formats = {
      {"csv", "CSV with a header naming t, ax ay az (optional gx gy gz, mx my mz, p)", kCsvOption,
       true, "a p column or --pressure-file"},
      {kSensorLoggerFormat, "a Sensor Logger export (the unzipped folder)", 0, true,
       "the export's barometer file"},
      {kPhyphoxFormat, "a phyphox CSV export (one file or the unzipped folder)", 0, false,
       "the export's barometer file"},
      {"xsens", "an Xsens MT text export (PacketCounter, Acc_*, Gyr_*, Mag_*)",
       kXsensMagFieldOption, false, nullptr},
      {"indoor-location", "a Microsoft Indoor Location Competition 2.0 trace",
       kUncalibratedOption | kWaypointsOption, true, nullptr},
      {kOxiodFormat, "an Oxford Inertial Odometry Dataset sequence's syn/imuN.csv",
       kWaypointsOption, false, nullptr},
      {kIpinLogFormat, "a GetSensorData logfile (IPIN competitions' smartphone logfiles)",
       kWaypointsOption, false, "its PRES lines"},
      {"witmotion-log", "raw bytes of a WitMotion stream", kRateOption | kWitmotionRangesOption,
       false, "0x56 pressure frames"},
      {"pdr-log", "raw bytes of a pdr-protocol stream (device timestamps)", 0, false, nullptr},
  };
  return formats;
}

const RecordingFormat* findRecordingFormat(const std::string& name) {
  for (const RecordingFormat& f : recordingFormats())
    if (name == f.name) return &f;
  return nullptr;
}

namespace {

// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& names, const std::string& separator,
                   const std::string& last) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? last : separator;
    out += names[k];
  }
  return out;
}

// The Vicon track of viN.csv beside the sequence's imuN.csv as waypoints, one a second, onto
// the read r of it; a failure makes r an error (setting kWaypoints).
void readOxiodWaypoints(const std::string& imu_path, ReadResult& r,
                        std::vector<Waypoint>& waypoints) {
  const std::string vi = oxiodViconPath(imu_path);
  std::string error = imu_path +
                      ": not named imuN.csv, so its Vicon file viN.csv (the waypoints) cannot be "
                      "found";
  if (!vi.empty() && readOxiodVicon(vi, imu_path, r, 1.0, waypoints, &error)) {
    r.notes.push_back("Vicon track " + vi + ": translation x, y [m, Vicon frame] every 1 s");
    return;
  }
  r = ReadResult();
  r.error = error;
  r.setting = ReadResult::Setting::kWaypoints;
}

}  // namespace

std::string recordingFormatNames(const std::string& separator) {
  std::vector<std::string> names;
  for (const RecordingFormat& f : recordingFormats()) names.push_back(f.name);
  return listed(names, separator, separator);
}

std::string formatsTaking(unsigned options) {
  std::vector<std::string> names;
  for (const RecordingFormat& f : recordingFormats())
    if ((f.options & options) == options) names.push_back(f.name);
  return listed(names, ", ", " and ");
}

std::string optionMismatch(const std::string& format, RecordingOption option,
                           const std::string& flag) {
  const RecordingFormat* f = findRecordingFormat(format);
  if (f != nullptr && (f->options & option) != 0) return "";
  return flag + " applies to --format " + formatsTaking(option);
}

ReadResult readRecording(const std::string& format, const std::string& path,
                         const RecordingReadOptions& options) {
  if (format == "csv") return readImuCsv(path, options.csv);
  if (isPhoneAppFormat(format)) return readPhoneAppExport(path, format);
  if (format == "xsens") return readXsensText(path, options.xsens);
  if (format == "indoor-location")
    return readIndoorLocationTrace(path, options.waypoints, options.indoor_location);
  if (format == kOxiodFormat) {
    ReadResult r = readOxiodImu(path);
    if (r.ok && options.waypoints != nullptr) readOxiodWaypoints(path, r, *options.waypoints);
    return r;
  }
  if (format == kIpinLogFormat) return readIpinLog(path, options.waypoints);
  if (format == "witmotion-log") {
    WitmotionParser parser(options.witmotion);
    return readByteLog(path, parser, options.rate);
  }
  if (format == "pdr-log") {
    PdrParser parser;
    return readByteLog(path, parser, 0.0);  // its samples carry the device's time
  }
  ReadResult r;
  r.error = "'" + format + "' is not a recording format (" + recordingFormatNames() + ")";
  return r;
}

std::string recogniseRecordingFormat(const std::string& path, std::string* how) {
  if (how != nullptr) how->clear();
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".bag") return "bag";
  std::string app = recognisePhoneAppExport(path, how);
  if (!app.empty()) return app;
  if (how != nullptr) how->clear();  // (two apps' files: ambiguous)
  if (recogniseIpinLog(path, how)) return kIpinLogFormat;
  return ext == ".csv" ? "csv" : "";
}

}  // namespace pdr_driver
