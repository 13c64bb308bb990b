// Readers of recorded IMU data (CSV with a header, Xsens MT text exports, Indoor Location
// Competition phone traces, raw byte logs of the device protocols) into ImuSample lists, and the
// barometer's readings at their own times. ROS-free, so other packages' tools reuse them. Output
// units: accel [m/s^2], gyro [rad/s], mag [T], pressure [Pa], t [s].
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pdr_driver/messages.h"
#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

struct ReadResult {
  bool ok = false;
  std::string error;  // "<file>:<line>: <reason>" when !ok
  // !ok because a setting of the read is missing or wrong, which the caller names by its own
  // option (the readers name none): kRate, the samples carry no time and no rate was given to
  // place them (readByteLog); kPressureUnit, a pressure is not a barometer's reading in the unit
  // it was read in (readImuCsv: CsvImportOptions::pressure); kWaypoints, the surveyed positions
  // asked for cannot be had (readIpinLog's placeholder POSI, readRecording's OxIOD Vicon file),
  // while the samples could be read without them.
  enum class Setting { kNone, kRate, kPressureUnit, kWaypoints };
  Setting setting = Setting::kNone;
  std::vector<ImuSample> samples;
  // Barometer readings [Pa] at their own times t (the samples' clock, strictly increasing), not
  // put onto the samples' stamps: a barometer runs at 1-50 Hz, and the floor tracker takes each
  // reading at its time. Their count is in notes.
  std::vector<PressureSample> pressures;
  bool has_gyro = false;  // false: an accelerometer-only recording
  bool has_mag = false;
  std::size_t lines = 0;            // lines read, header included
  std::size_t blank_lines = 0;      // empty lines ignored (counted)
  std::size_t gaps = 0;             // places where samples are missing (Xsens counter, byte logs)
  std::size_t missing_samples = 0;  // samples missing in those gaps
  double rate = 0.0;                // [Hz] nominal rate when the format gives one
  std::vector<std::string> notes;   // things the caller should tell the user (ignored columns...)
  ParserCounters counters;          // byte logs: the parser's counters
};

struct CsvImportOptions {
  enum class TimeUnit { kSeconds, kMilliseconds, kMicroseconds, kNanoseconds };
  enum class AccelUnit { kMps2, kG };
  enum class GyroUnit { kRadPerSec, kDegPerSec };
  enum class MagUnit { kMicroTesla, kTesla, kGauss };
  enum class PressureUnit { kPascal, kHectopascal, kKilopascal, kMillibar };
  TimeUnit time = TimeUnit::kSeconds;
  AccelUnit accel = AccelUnit::kMps2;
  GyroUnit gyro = GyroUnit::kRadPerSec;
  MagUnit mag = MagUnit::kMicroTesla;
  // hPa by default, as the magnetometer's uT: Android's units (SensorEvent TYPE_PRESSURE), which
  // phone apps export. A reading outside 300-1100 hPa in this unit is an error (a wrong unit).
  PressureUnit pressure = PressureUnit::kHectopascal;
  // The file's own header name of a column, for files whose header does not say t, ax, ...
  // (a phone app's export: {"ax", "Acceleration x (m/s^2)"}); matched without regard to case.
  // Keys: t, ax ay az, gx gy gz, mx my mz, p.
  std::map<std::string, std::string> columns;
  // A file without a header row (a dataset's CSV): its columns by position, named here, then
  // mapped through `columns` as a header's names would be. Comma-separated; every row must have
  // this many fields. Empty: the first non-empty line is the header.
  std::vector<std::string> column_names;
  // > 0 [Hz]: the file's rows are samples at this rate, the k-th (from 0) at t = k / row_rate,
  // for a file whose time column cannot order them (a dataset that wrote it rounded to a few
  // digits); t need not be a column then (one that is, is not read). Not for gyro_file,
  // mag_file, pressure_file.
  double row_rate = 0.0;
  // Exports with one file per sensor (most phone apps): the gyro and the magnetometer in files of
  // their own (t and gx gy gz / mx my mz, the same names, mapping and units), put onto the
  // accelerometer's stamps by linear interpolation. Accelerometer samples with no gyro around
  // them (outside the gyro file's span, or in one of its gaps) are dropped; without a
  // magnetometer around them they have none. Both are counted in notes.
  std::string gyro_file, mag_file;
  // The barometer in a file of its own (t and p, the same names, mapping and units), kept at its
  // own stamps (ReadResult::pressures); the main file's p column is then not read.
  std::string pressure_file;
  // A row at the same t as the row before it, with the same values, is left out and counted in
  // notes (Sensor Logger's documentation: "erroneous sensors may report the same value twice
  // with identical timestamps"); at the same t with other values it is an error naming the line.
  // Off (every repeated t an error) unless a preset turns it on; not for a file with a p column.
  bool drop_repeated_rows = false;
};

// The command-line options of a CSV import, one place for pdr_import and pdr_offline:
// --time-unit s|ms|us|ns, --accel-unit mps2|g, --gyro-unit rads|degs, --mag-unit uT|T|gauss,
// --pressure-unit Pa|hPa|kPa|mbar and --column NAME=HEADER (repeatable; NAME one of t, ax ay az,
// gx gy gz, mx my mz, p), --gyro-file F, --mag-file F, --pressure-file F. False when
// `flag` is none of them; a bad value sets *error (naming the flag and the value).
bool applyCsvOption(const std::string& flag, const std::string& value, CsvImportOptions& options,
                    std::string* error);

// Whether `flag` is one of those options.
bool isCsvOption(const std::string& flag);

// Their --help lines, indented by four.
extern const char* const kCsvOptionsHelp;

// CSV with a header row naming the columns: t (strictly increasing; seconds unless
// options.time says otherwise), ax ay az, optional gx gy gz (all three or none), optional
// mx my mz, optional p (pressure, to ReadResult::pressures at the row's t; an empty p field is a
// row without a reading, counted in notes), under these names or those of options.columns.
// Separator: comma (fields may be quoted, "" inside quotes is a quote), or tabs/spaces when the
// header has no comma. Unknown columns are ignored and listed in notes. A pressure outside
// 300-1100 hPa is an error naming the file, the line and the unit that would fit (setting
// kPressureUnit).
ReadResult readImuCsv(const std::string& path, const CsvImportOptions& options = {});

struct XsensImportOptions {
  // Xsens exports a normalised magnetic field (1 = the field at calibration). With a local field
  // strength [T] > 0 it is scaled to tesla; with 0 the magnetometer is not imported (noted).
  double mag_field_tesla = 0.0;
};

// Xsens MT text export: line 1 `Acquisition frequency: <f> Hz`, then a tab-separated header with
// PacketCounter, Acc_X/Y/Z [m/s^2], Gyr_X/Y/Z [rad/s], optional Mag_X/Y/Z [normalised]. Sample n
// (PacketCounter, 16-bit, wrap handled) is at t = n / f; missing packets are kept as gaps and
// counted, never interpolated.
ReadResult readXsensText(const std::string& path, const XsensImportOptions& options = {});

// A position a surveyor marked while walking (Indoor Location Competition traces): t [s],
// x y [m] in the floor plan's frame.
struct Waypoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
};

struct IndoorLocationOptions {
  // Read the phone's TYPE_*_UNCALIBRATED streams (raw readings, bias not removed; the bias
  // estimates the phone logged beside them are ignored) instead of the calibrated ones.
  bool uncalibrated = false;
};

// A trace of the Microsoft Indoor Location Competition 2.0 (`path_data_files/*.txt`, about
// 30 000 phone walks in over 200 buildings): tab-separated lines `<Unix time ms> TYPE_<KIND>
// <values>`, metadata lines starting with '#'. TYPE_ACCELEROMETER [m/s^2] gives the samples;
// TYPE_GYROSCOPE [rad/s] and TYPE_MAGNETIC_FIELD [uT] are put onto its stamps as readImuCsv puts
// a gyro_file / mag_file; TYPE_WAYPOINT x y [m] goes to *waypoints (may be null). Every other
// kind (Wi-Fi, beacons, rotation vector...) is counted per kind in notes, as are the site,
// floor and phone of the header. A line that runs into the next one (a missing newline, a known
// defect of the competition's training files) is split where the next record's 13-digit time
// and TYPE_ begin, and counted in notes. A sample earlier than the one before it, or a field
// that is not a number, is an error naming the line. The format has no barometer: the
// competition's description of the trace files lists ten kinds (accelerometer, gyroscope,
// magnetic field, rotation vector, their three uncalibrated streams, Wi-Fi, beacon, waypoint)
// and no TYPE_PRESSURE, so ReadResult::pressures stays empty.
ReadResult readIndoorLocationTrace(const std::string& path, std::vector<Waypoint>* waypoints,
                                   const IndoorLocationOptions& options = {});

// Raw byte log of a device stream, decoded by `parser`. Samples with a device time keep it
// (relative to the first sample); others are placed at index / rate (rate > 0 required then:
// without it, an error with setting kRate).
// Pressure frames (WitMotion 0x56) go to ReadResult::pressures stamped with the sample of their
// period (the one before them), as imu_driver stamps them live; those before the first sample
// have no period and are counted in notes.
ReadResult readByteLog(const std::string& path, StreamParser& parser, double rate);

}  // namespace pdr_driver
