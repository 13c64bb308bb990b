#include "pdr_sim/simulation.h"

#include "pdr_sim/pose_sequence.h"

namespace pdr_sim {

SimulationResult simulate(const Scenario& scenario, std::uint64_t seed) {
  SimulationResult result;
  result.scenario = scenario;
  std::seed_seq gait_seed{seed, std::uint64_t{1}};
  std::mt19937_64 gait_rng(gait_seed);
  std::seed_seq sensor_seed{seed, std::uint64_t{2}};
  std::mt19937_64 sensor_rng(sensor_seed);

  if (!scenario.poses.empty()) {
    auto sequence = std::make_shared<PoseSequence>(scenario);
    result.still_intervals = sequence->stillIntervals();
    result.trajectory = sequence;
  } else {
    auto walk = std::make_shared<WalkTrajectory>(scenario, gait_rng);
    result.steps = walk->truthSteps();
    result.trajectory = walk;
  }
  ImuSimulator imu(scenario.sensor, sensor_rng());
  result.samples = imu.sampleAll(*result.trajectory);
  if (scenario.sensor.barometer.enabled) {
    std::seed_seq baro_seed{seed, std::uint64_t{3}};
    std::mt19937_64 baro_rng(baro_seed);
    BarometerSimulator barometer(scenario.sensor.barometer, scenario.sensor.gravity, baro_rng());
    result.pressures = barometer.sampleAll(*result.trajectory);
  }
  result.body_truth.reserve(result.samples.size());
  result.sensor_truth.reserve(result.samples.size());
  for (const ImuSample& s : result.samples) {
    result.body_truth.push_back(result.trajectory->bodyPose(s.t));
    result.sensor_truth.push_back(result.trajectory->sensorPose(s.t));
  }
  return result;
}

}  // namespace pdr_sim
