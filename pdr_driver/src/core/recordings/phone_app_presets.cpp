// The export layouts of Sensor Logger and phyphox, as data. What each fact rests on is listed in
// pdr_driver's README ("Phone app exports").
#include "recordings/phone_app_presets.h"

namespace pdr_driver {

const std::vector<PhoneAppPreset>& phoneAppPresets() {
  using O = CsvImportOptions;
  static const std::vector<PhoneAppPreset> presets = {
      {
          "sensor-logger",
          "Sensor Logger",
          "time",  // Unix epoch [ns]
          O::TimeUnit::kNanoseconds,
          {{"TotalAcceleration.csv"}, "x", "y", "z"},  // Android: with gravity
          {{"Accelerometer.csv"}, "x", "y", "z"},      // gravity removed
          {{"Gravity.csv"}, "x", "y", "z"},
          {{"Gyroscope.csv"}, "x", "y", "z"},       // rad/s
          {{"Magnetometer.csv"}, "x", "y", "z"},    // uT
          {{"Barometer.csv"}, "pressure", "", ""},  // mbar = hPa
          O::AccelUnit::kMps2,
          O::GyroUnit::kRadPerSec,
          O::MagUnit::kMicroTesla,
          O::PressureUnit::kMillibar,
          {{"Metadata.csv", "metadata.csv"}, "platform", "standardisation", ""},
          {"time", "seconds_elapsed"},
          true,  // its README, "Removing Duplicated Entries"
      },
      {
          "phyphox",
          "phyphox",
          "Time (s)",  // since the experiment's start [s]
          O::TimeUnit::kSeconds,
          {{"Accelerometer.csv", "Raw Data.csv"},
           "Acceleration x (m/s^2)",
           "Acceleration y (m/s^2)",
           "Acceleration z (m/s^2)"},
          {{"Linear Acceleration.csv"},
           "Linear Acceleration x (m/s^2)",
           "Linear Acceleration y (m/s^2)",
           "Linear Acceleration z (m/s^2)"},
          {{"Gravity.csv"},
           "Acceleration x (m/s^2)",
           "Acceleration y (m/s^2)",
           "Acceleration z (m/s^2)"},
          {{"Gyroscope.csv"}, "Gyroscope x (rad/s)", "Gyroscope y (rad/s)", "Gyroscope z (rad/s)"},
          {{"Magnetometer.csv"},
           "Magnetic field x (\xC2\xB5T)",
           "Magnetic field y (\xC2\xB5T)",
           "Magnetic field z (\xC2\xB5T)"},
          {{"Pressure.csv"}, "Pressure (hPa)", "", ""},
          O::AccelUnit::kMps2,
          O::GyroUnit::kRadPerSec,
          O::MagUnit::kMicroTesla,
          O::PressureUnit::kHectopascal,
          {{}, "", "", ""},
          {"Time (s)"},
          false,  // not documented for phyphox: a repeated time stays an error
      },
  };
  return presets;
}

}  // namespace pdr_driver
