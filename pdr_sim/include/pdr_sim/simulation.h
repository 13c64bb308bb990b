// One call from a scenario to everything a test or the simulate tool needs: IMU samples and the
// ground truth. ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "pdr_sim/barometer.h"
#include "pdr_sim/imu_simulator.h"
#include "pdr_sim/scenario.h"
#include "pdr_sim/walk_trajectory.h"

namespace pdr_sim {

struct SimulationResult {
  Scenario scenario;                      // as simulated (after overrides)
  std::vector<ImuSample> samples;         // t since start; stamp = scenario.start_time + t
  std::vector<Pose> body_truth;           // the walker's body pose at each sample time
  std::vector<Pose> sensor_truth;         // the sensor's pose at each sample time
  std::vector<PressureSample> pressures;  // empty unless sensor.barometer.enabled
  std::vector<TruthStep> steps;           // empty for a pose sequence
  std::vector<std::pair<double, double>> still_intervals;  // pose sequence only [s]
  std::shared_ptr<const Trajectory> trajectory;
};

// The gait, the IMU and the barometer draw from separate streams of the seed, so changing the
// sensor errors leaves the walk unchanged (and turning the barometer on leaves the IMU's).
SimulationResult simulate(const Scenario& scenario, std::uint64_t seed);

}  // namespace pdr_sim
