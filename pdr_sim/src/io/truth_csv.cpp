#include "pdr_sim/truth_csv.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pdr_sim {
namespace {

std::string triad(const char* name, const TriadErrors& e) {
  std::ostringstream os;
  os.precision(10);
  auto vec = [&](const Eigen::Vector3d& v) {
    std::ostringstream o;
    o.precision(10);
    o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return o.str();
  };
  os << name << ":\n"
     << "  scale: " << vec(e.model.scale) << "\n"
     << "  bias: " << vec(e.model.bias) << "\n"
     << "  nonorthogonality: " << vec(e.model.nonorthogonality) << "\n"
     << "  noise_sd: " << e.noise_sd << "\n"
     << "  bias_walk: " << e.bias_walk << "\n"
     << "  resolution: " << e.resolution << "\n"
     << "  range: " << e.range << "\n";
  return os.str();
}

}  // namespace

void writeTruthStepsCsv(const std::string& path, const std::vector<TruthStep>& steps,
                        double start_time) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "t,length,heading,x,y,z\n";
  char line[160];
  for (const TruthStep& s : steps) {
    std::snprintf(line, sizeof line, "%.4f,%.5f,%.6f,%.4f,%.4f,%.4f\n", start_time + s.t, s.length,
                  s.heading, s.position.x(), s.position.y(), s.z);
    out << line;
  }
  out.close();  // flushes: a full disk shows here
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::string sensorParamsYaml(const SensorParams& sensor) {
  std::ostringstream os;
  os << "# True sensor errors of the simulation (y = K T u + b; SI units: m/s^2, rad/s)\n"
     << "rate: " << sensor.rate << "\n"
     << "gravity: " << sensor.gravity << "\n"
     << triad("accelerometer", sensor.accel) << triad("gyroscope", sensor.gyro);
  const BarometerParams& b = sensor.barometer;
  if (b.enabled) {
    os << "barometer:  # Pa, Pa/h, degC\n"
       << "  rate: " << b.rate << "\n"
       << "  noise_sd: " << b.noise_sd << "\n"
       << "  offset: " << b.offset << "\n"
       << "  drift: " << b.drift << "\n"
       << "  resolution: " << b.resolution << "\n"
       << "  reference_pressure: " << b.reference_pressure << "\n"
       << "  air_temperature: " << b.air_temperature << "\n";
  }
  return os.str();
}

}  // namespace pdr_sim
