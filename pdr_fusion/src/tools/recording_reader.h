// Recording input of pdr_offline: a ROS bag (sensor_msgs/Imu on imu/data_raw, optional
// sensor_msgs/MagneticField on imu/mag; header stamps) or a CSV file with a header line naming
// the columns t, ax, ay, az and optionally gx, gy, gz, mx, my, mz (any order, comma separated;
// SI units: s, m/s^2, rad/s, T). Errors name the file, line and field (std::runtime_error).
#pragma once

#include <functional>
#include <string>

#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace tools {

// Calls `sink` for each sample in file order; returns the number of samples.
std::size_t readCsv(const std::string& path, const std::function<void(const ImuSample&)>& sink);
std::size_t readBag(const std::string& path, const std::string& imu_topic,
                    const std::string& mag_topic, const std::function<void(const ImuSample&)>& sink,
                    const std::function<void(double fraction)>& progress);

}  // namespace tools
}  // namespace pdr_fusion
