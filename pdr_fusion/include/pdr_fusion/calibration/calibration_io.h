// Files of the calibration: recordings in (IMU-TK text, CSV) and the calibration YAML out and
// back into SensorErrorModel. Library pdr_fusion_io (std + yaml-cpp, no ROS), used by the
// pdr_calibrate tool, the attitude node and the offline runner. Every error names the file and
// the line or field.
//
// Calibration YAML (one section per triad, "accelerometer" and "gyroscope"):
//   accelerometer:
//     scale: [kx, ky, kz]                 # y units per SI unit
//     bias: [bx, by, bz]                  # y units
//     nonorthogonality: [ax, ay, az]      # rad; T = [[1,0,0],[az,1,0],[-ay,ax,1]]
//     scale_stddev, bias_stddev, nonorthogonality_stddev: [...]   # from the Jacobian
//     residual_rms_before, residual_rms_after: ...   # SI (m/s^2, rad/s; rad for gyro poses)
//     intervals_used: N
//     (and informative fields: method, reference, residual_unit, residual_before_reference,
//      intervals_rejected, frame_rotation [rad] when fitted)
// Applied as u = T^-1 K^-1 (y - b) (SensorErrorModel::correct).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pdr_fusion/calibration/accel_calibration.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace calibration {

// The recordings are read by pdr_driver's table reader (pdr_driver/text_table.h): blank lines and
// lines whose first character other than white space is '#' skipped, a UTF-8 byte-order mark and
// CRLF line ends read past, numbers in the syntax of pdr_driver/decimal_number.h, the time never
// going back; any other line is an error naming the file, the line and the field, and saying so
// on a last line without a line end.
//
// IMU-TK text: "time x y z" per line, white space separated, no header.
Outcome<TriadSeries> readImuTkFile(const std::string& path);

struct ImuRecording {
  TriadSeries accel;  // raw, sensor units
  TriadSeries gyro;
};
// CSV with columns t,ax,ay,az,gx,gy,gz in this order, comma-separated without quotes (a comma
// ending the line ends the row). The first line is a header when its first cell is not a number,
// and must then name these columns in this order (as written: T is not t).
Outcome<ImuRecording> readImuCsvFile(const std::string& path);

// What the YAML section says besides the model.
struct CalibrationFileInfo {
  std::string method;         // "static poses", "turntable", "turntable-free (poses)"
  std::string residual_unit;  // "m/s^2", "rad/s", "rad"
};

// Writes (or replaces) one section ("accelerometer" or "gyroscope") of path, keeping the others
// when the file exists. Errors: kBadFile (unreadable existing file, cannot write).
Outcome<bool> writeCalibrationSection(const std::string& path, const std::string& section,
                                      const TriadCalibration& calibration,
                                      const CalibrationFileInfo& info);

// Loads one section into a SensorErrorModel. Errors (kBadFile) name the file and the field, e.g.
// "calib.yaml: accelerometer.scale: expected a list of 3 numbers".
Outcome<SensorErrorModel> loadCalibrationSection(const std::string& path,
                                                 const std::string& section);

// Both triads of a calibration file, as the attitude node and the offline runner load it
// (~calibration_file): a section that is absent stays empty (the caller decides whether that is
// allowed; nothing falls back silently), a section that is present but malformed is an error.
struct ImuCalibration {
  std::optional<SensorErrorModel> accelerometer;
  std::optional<SensorErrorModel> gyroscope;
  std::optional<Eigen::Vector3d> gyro_frame_rotation;  // gyroscope.frame_rotation [rad], if fitted
};
Outcome<ImuCalibration> loadCalibrationFile(const std::string& path);

// Puts a loaded calibration into the pipeline's configuration (both models and the gyro frame
// rotation) and returns the sections the file lacks ("accelerometer", "gyroscope"): those triads
// are used as they are, which the caller reports.
std::vector<std::string> applyCalibration(const ImuCalibration& calibration,
                                          PipelineConfig& config);

// The fitted gyro frame rotation of a section, when the file has one.
Outcome<std::optional<Eigen::Vector3d>> loadFrameRotation(const std::string& path,
                                                          const std::string& section);

}  // namespace calibration
}  // namespace pdr_fusion
