// pdr_simulate: a scenario becomes a bag (imu/data_raw, imu/mag, truth topics) and a truth CSV.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cli_args.h"
#include "pdr_sim/ros/bag_writer.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"
#include "pdr_sim/truth_csv.h"

namespace {

const char* kUsage =
    "usage: pdr simulate --scenario NAME|FILE.yaml --out WALK.bag [--truth STEPS.csv]\n"
    "                    [--duration S] [--seed N] [--placement waist|handheld]\n"
    "                    [--errors paper|none]\n"
    "       pdr simulate --list\n"
    "Simulates a walk (or the static calibration poses) and writes imu/data_raw\n"
    "(sensor_msgs/Imu), imu/mag, truth/pose, truth/steps and truth/sensor_model to the bag;\n"
    "STEPS.csv gets one row per true step: t,length,heading,x,y.\n"
    "  --duration S   with a repeating route (loop): walk for S seconds in all\n"
    "  --seed N       random seed of gait variability and sensor noise (default 1)\n"
    "  --errors       paper: Table 1/2 errors, noise, quantisation (default); none: ideal sensor\n";

constexpr const char* kTool = "pdr simulate";

[[noreturn]] void usageError(const std::string& message) {
  pdr_sim::cli::usageError(kTool, message);
}

double parseNumber(const std::string& flag, const std::string& value) {
  return pdr_sim::cli::number(kTool, flag, value);
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_name, out, truth, placement, errors;
  double duration = -1.0;
  unsigned long long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--list") {
      for (const std::string& n : pdr_sim::shippedScenarios()) std::cout << n << "\n";
      return 0;
    } else if (a == "--scenario") {
      scenario_name = value();
    } else if (a == "--out") {
      out = value();
    } else if (a == "--truth") {
      truth = value();
    } else if (a == "--duration") {
      duration = parseNumber(a, value());
      if (!(duration > 0.0)) usageError("--duration must be > 0 s");
    } else if (a == "--seed") {
      const double s = parseNumber(a, value());
      if (s < 0 || s != static_cast<double>(static_cast<unsigned long long>(s))) {
        usageError("--seed must be a whole number >= 0");
      }
      seed = static_cast<unsigned long long>(s);
    } else if (a == "--placement") {
      placement = value();
      if (placement != "waist" && placement != "handheld") {
        usageError("--placement must be waist or handheld, got '" + placement + "'");
      }
    } else if (a == "--errors") {
      errors = value();
      if (errors != "paper" && errors != "none") {
        usageError("--errors must be paper or none, got '" + errors + "'");
      }
    } else {
      usageError("unknown argument '" + a + "'");
    }
  }
  if (scenario_name.empty()) usageError("--scenario is required");
  if (out.empty()) usageError("--out is required");

  try {
    pdr_sim::Scenario sc = pdr_sim::loadScenario(scenario_name);
    if (duration > 0.0) {
      if (!sc.repeat) usageError("--duration needs a repeating scenario (e.g. loop)");
      sc.duration = duration;
    }
    if (placement == "handheld") sc.mounting = pdr_sim::Mounting::handheld();
    if (placement == "waist") sc.mounting = pdr_sim::Mounting::waist(sc.mounting.pitch);
    if (errors == "none") sc.sensor = pdr_sim::SensorParams::ideal();
    if (errors == "paper") sc.sensor = pdr_sim::SensorParams::paperDefaults();

    const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);
    pdr_sim::writeSimulationBag(out, sim);
    if (!truth.empty()) pdr_sim::writeTruthStepsCsv(truth, sim.steps, sc.start_time);

    double distance = 0.0;
    for (const auto& s : sim.steps) distance += s.length;
    std::printf("scenario %s: %.1f s, %zu IMU samples at %.0f Hz, %zu steps, %.2f m",
                sc.name.c_str(), sim.trajectory->duration(), sim.samples.size(), sc.sensor.rate,
                sim.steps.size(), distance);
    if (!sim.steps.empty()) std::printf(" (mean step %.3f m)", distance / sim.steps.size());
    if (!sim.still_intervals.empty()) std::printf(", %zu still poses", sim.still_intervals.size());
    std::printf("\nwrote %s%s%s\n", out.c_str(), truth.empty() ? "" : " and ", truth.c_str());
  } catch (const std::exception& e) {
    std::cerr << "pdr simulate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
