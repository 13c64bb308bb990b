// Ground-truth files of a simulation. ROS-free.
#pragma once

#include <string>
#include <vector>

#include "pdr_sim/simulation.h"

namespace pdr_sim {

// One row per true step: t,length,heading,x,y (t = start_time + step end [s], length [m],
// heading [rad, ENU yaw], x y [m, map frame]). Throws std::runtime_error naming the file.
void writeTruthStepsCsv(const std::string& path, const std::vector<TruthStep>& steps,
                        double start_time);

// The true sensor parameters as YAML text, in the layout of the calibration files.
std::string sensorParamsYaml(const SensorParams& sensor);

}  // namespace pdr_sim
