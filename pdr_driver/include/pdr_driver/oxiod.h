// The Oxford Inertial Odometry Dataset (OxIOD, Chen et al. 2018): a sequence's iPhone CoreMotion
// file `imuN.csv` and its Vicon file `viN.csv` (the `syn/` folders: synchronised, row i of one
// at the time of row i of the other), read with the CSV machinery of readImuCsv. ROS-free.
// Output units as recording_readers.h. What each fact of the layout rests on: pdr_driver's
// README, "OxIOD".
#pragma once

#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"

namespace pdr_driver {

constexpr const char* kOxiodFormat = "oxiod";

// CoreMotion's g [m/s^2] (Apple, CMAcceleration: "A G is a unit of gravitation force equal to
// that exerted by the earth's gravitational field (9.81 m s-2)").
constexpr double kCoreMotionG = 9.81;

// The dataset's sample rate [Hz] (IMU and Vicon rows alike).
constexpr double kOxiodRate = 100.0;

// Reads `imuN.csv`: no header, 16 comma-separated columns (time; attitude roll, pitch, yaw
// [rad]; rotation rate x y z [rad/s]; gravity x y z [g]; user acceleration x y z [g]; magnetic
// field x y z [uT]). Samples: t = row number / 100 Hz from 0 (the files' time column is written
// with 5 significant digits, 1.4955e+11 on every row, and is not read), accel = -(gravity + user
// acceleration) * 9.81 (the specific force in the Android/ROS convention: +9.81 m/s^2 on +z for a
// phone lying flat), gyro = rotation rate, mag = magnetic field (in T, axes as written). The
// attitude is not read (noted). Errors name the file, the line and the column. A file in a
// folder named raw/ is refused (that layout was not verified).
ReadResult readOxiodImu(const std::string& path);

// `viN.csv` beside `imu_path` (same folder, `imuN.csv` -> `viN.csv`); "" when the name is not
// `imu<N>.csv`.
std::string oxiodViconPath(const std::string& imu_path);

// Reads `viN.csv` (no header, 9 columns: time, header, translation x y z [m], rotation x y z w)
// row by row beside the samples `imu` read from `imu_path` (the same number of rows: the syn
// files are synchronised), and keeps the horizontal translation (x, y, Vicon frame) of the first
// row and then of each row at least `spacing` s (of the IMU's time) after the last kept one, as
// waypoints at that row's IMU time. False with *error ("<file>:<line>: <reason>") otherwise.
bool readOxiodVicon(const std::string& vi_path, const std::string& imu_path, const ReadResult& imu,
                    double spacing, std::vector<Waypoint>& waypoints, std::string* error);

}  // namespace pdr_driver
