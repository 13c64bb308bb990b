#include "pdr_sim/barometer.h"

#include <cmath>

namespace pdr_sim {
namespace {
constexpr double kDryAirGasConstant = 287.05;  // [J/(kg K)]
constexpr double kKelvin = 273.15;
}  // namespace

double truePressure(const BarometerParams& b, double z, double gravity) {
  const double temperature = b.air_temperature + kKelvin;
  return b.reference_pressure * std::exp(-gravity * z / (kDryAirGasConstant * temperature));
}

BarometerSimulator::BarometerSimulator(const BarometerParams& params, double gravity,
                                       std::uint64_t seed)
    : params_(params), gravity_(gravity), rng_(seed) {}

std::vector<PressureSample> BarometerSimulator::sampleAll(const Trajectory& trajectory) {
  const auto n = static_cast<std::size_t>(std::floor(trajectory.duration() * params_.rate)) + 1;
  std::vector<PressureSample> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    PressureSample s;
    s.t = static_cast<double>(k) / params_.rate;
    s.altitude = trajectory.sensorPose(s.t).position.z();
    double p = truePressure(params_, s.altitude, gravity_) + params_.offset +
               params_.drift * s.t / 3600.0 + params_.noise_sd * normal_(rng_);
    if (params_.resolution > 0.0) p = params_.resolution * std::round(p / params_.resolution);
    s.pressure = p;
    out.push_back(s);
  }
  return out;
}

}  // namespace pdr_sim
