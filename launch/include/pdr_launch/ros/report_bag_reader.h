// Fills ReportData from a result bag (demo.launch record:=, record.launch, the offline runner's
// result.bag): imu/data, pdr/steps, pdr/pose, pdr/odom, pdr/forward_velocity, pdr/moving_index
// and map, under one walker's namespace. Stamped messages are placed at their header stamps,
// std_msgs/Float64 debug topics at their record time.
#pragma once

#include <stdexcept>
#include <string>

#include "pdr_launch/report.h"

namespace pdr_launch {

class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ns: the walker's namespace ("" = the only one in the bag; with several, an error lists them).
// Throws ReportInputError naming the file (unreadable bag, no known topic, several walkers).
ReportData readReportBag(const std::string& path, const std::string& ns = "");

}  // namespace pdr_launch
