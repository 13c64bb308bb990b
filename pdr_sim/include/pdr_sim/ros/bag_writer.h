// Writes a simulation into a bag: what a driver would have recorded plus the ground truth.
#pragma once

#include <string>

#include "pdr_sim/simulation.h"

namespace pdr_sim {

struct BagTopics {
  std::string imu = "imu/data_raw";         // sensor_msgs/Imu
  std::string mag = "imu/mag";              // sensor_msgs/MagneticField (when the sensor has one)
  std::string pressure = "imu/pressure";    // sensor_msgs/FluidPressure [Pa] (with a barometer)
  std::string truth_pose = "truth/pose";    // geometry_msgs/PoseStamped, body pose, map frame
  std::string truth_steps = "truth/steps";  // pdr_msgs/Step, one per true step
  std::string truth_sensor = "truth/sensor_model";  // std_msgs/String, YAML, once
  std::string imu_frame = "imu_link";
  std::string map_frame = "map";
};

// Throws std::runtime_error naming the file when it cannot be written.
void writeSimulationBag(const std::string& path, const SimulationResult& sim,
                        const BagTopics& topics = BagTopics());

}  // namespace pdr_sim
