// The export layouts of the phone apps pdr_import names (private to pdr_driver_core): data only,
// read by phone_app_exports.cpp with the CSV machinery. Sources of every fact: pdr_driver's
// README, "Phone app exports".
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"

namespace pdr_driver {

// One sensor's file in an export: the names it may have (the first present is read) and its
// columns (x, y, z; for the barometer only x, the pressure).
struct PresetFile {
  std::vector<std::string> names;
  std::string x, y, z;
};

struct PhoneAppPreset {
  std::string format;  // the --format name
  std::string app;     // the app's name, for messages
  std::string time_column;
  CsvImportOptions::TimeUnit time_unit;
  // The accelerometer: a file of the specific force (gravity included), or one without gravity
  // plus the gravity the phone estimated (their sum is the specific force).
  PresetFile with_gravity, without_gravity, gravity;
  PresetFile gyro, mag, pressure;
  CsvImportOptions::AccelUnit accel_unit;
  CsvImportOptions::GyroUnit gyro_unit;
  CsvImportOptions::MagUnit mag_unit;
  CsvImportOptions::PressureUnit pressure_unit;
  // A file saying which platform recorded the export (Sensor Logger's Metadata.csv), with its
  // platform and standardisation columns: an iPhone's acceleration and gravity have the opposite
  // sign unless standardised. Empty names: none (the app converts on the phone).
  PresetFile metadata;
  // Header columns that only this app writes, all of which the accelerometer file's header has:
  // how an export recognises itself.
  std::vector<std::string> signature;
  // Rows repeating the one before them (same time, same values) left out, counted
  // (CsvImportOptions::drop_repeated_rows).
  bool drop_repeated_rows;
};

// The presets, one per --format name.
const std::vector<PhoneAppPreset>& phoneAppPresets();

}  // namespace pdr_driver
