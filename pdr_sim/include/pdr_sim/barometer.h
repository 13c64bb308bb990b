// Samples a trajectory as the module's barometer would: static pressure from the sensor's true
// altitude (the hypsometric equation of an isothermal air column), then the errors of
// BarometerParams (offset, drift, white noise, quantisation). SI units: Pa, m, s. ROS-free.
//
// Written independently of pdr_localization's FloorTracker (which inverts the same physics), so
// that a test of the tracker on simulated pressure compares two implementations.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "pdr_sim/scenario.h"
#include "pdr_sim/trajectory.h"

namespace pdr_sim {

struct PressureSample {
  double t = 0.0;         // [s] since the simulation start
  double pressure = 0.0;  // [Pa] as measured
  double altitude = 0.0;  // [m] the sensor's true height (the truth the pressure came from)
};

// Error-free static pressure [Pa] at altitude z [m] above the reference level:
// p = p_ref exp(-g z / (R_d T)), R_d = 287.05 J/(kg K), T = air_temperature + 273.15 K.
double truePressure(const BarometerParams& b, double z, double gravity);

class BarometerSimulator {
 public:
  BarometerSimulator(const BarometerParams& params, double gravity, std::uint64_t seed);
  // The whole trajectory at the barometer's rate, from t = 0 (the sensor's altitude).
  std::vector<PressureSample> sampleAll(const Trajectory& trajectory);

 private:
  BarometerParams params_;
  double gravity_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace pdr_sim
