// pdr_simulate: a scenario becomes a bag (imu/data_raw, imu/mag, truth topics) and a truth CSV.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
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
    "(sensor_msgs/Imu), imu/mag, imu/pressure (a scenario with a barometer), truth/pose,\n"
    "truth/steps and truth/sensor_model to the bag; STEPS.csv gets one row per true step:\n"
    "t,length,heading,x,y,z (z: the floor's height at the step's end, stairs).\n"
    "The folders of WALK.bag and STEPS.csv are created when they are not there.\n"
    "  --duration S   with a repeating route (loop): walk for S seconds in all\n"
    "  --seed N       random seed of gait variability and sensor noise (default 1)\n"
    "  --errors       paper: Table 1/2 errors, noise, quantisation (default); none: ideal sensor\n";

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_name, out, truth, placement, errors;
  double duration = -1.0;
  unsigned long long seed = 1;
  pdr_driver::CommandLine cli("pdr simulate", argc, argv, kUsage);
  while (cli.next()) {
    if (cli.is("--list")) {
      for (const std::string& n : pdr_sim::shippedScenarios()) std::cout << n << "\n";
      return 0;
    } else if (cli.is("--scenario")) {
      scenario_name = cli.value();
    } else if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--truth")) {
      truth = cli.value();
    } else if (cli.is("--duration")) {
      duration = cli.number(1e-3, pdr_sim::kMaxDuration);
    } else if (cli.is("--seed")) {
      seed = static_cast<unsigned long long>(cli.integer(0, 2147483647));
    } else if (cli.is("--placement")) {
      placement = cli.value();
      if (placement != "waist" && placement != "handheld") {
        cli.fail("--placement must be waist or handheld, got '" + placement + "'");
      }
    } else if (cli.is("--errors")) {
      errors = cli.value();
      if (errors != "paper" && errors != "none") {
        cli.fail("--errors must be paper or none, got '" + errors + "'");
      }
    } else {
      cli.unknown();
    }
  }
  if (scenario_name.empty()) cli.fail("--scenario is required");
  if (out.empty()) cli.fail("--out is required");
  cli.refuseOverwriting("--out", out, {scenario_name});
  if (!truth.empty()) cli.refuseOverwriting("--truth", truth, {scenario_name});
  // Both written: the truth CSV over the bag left no bag ("wrote walk.bag and walk.bag").
  cli.refuseSameFile({{"--out", out}, {"--truth", truth}});

  try {
    pdr_sim::Scenario sc = pdr_sim::loadScenario(scenario_name);
    if (duration > 0.0) {
      if (!sc.repeat) cli.fail("--duration needs a repeating scenario (e.g. loop)");
      sc.duration = duration;
    }
    if (placement == "handheld") sc.mounting = pdr_sim::Mounting::handheld();
    if (placement == "waist") sc.mounting = pdr_sim::Mounting::waist(sc.mounting.pitch);
    // --errors replaces the IMU's errors; the scenario's barometer stays on or off, and with
    // none it becomes error-free as well.
    const pdr_sim::BarometerParams barometer = sc.sensor.barometer;
    if (errors == "none") {
      sc.sensor = pdr_sim::SensorParams::ideal();
      sc.sensor.barometer.enabled = barometer.enabled;
      sc.sensor.barometer.rate = barometer.rate;
      sc.sensor.barometer.reference_pressure = barometer.reference_pressure;
      sc.sensor.barometer.air_temperature = barometer.air_temperature;
    }
    if (errors == "paper") {
      sc.sensor = pdr_sim::SensorParams::paperDefaults();
      sc.sensor.barometer = barometer;
    }

    const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);
    pdr_driver::createParentFolder(out);
    pdr_sim::writeSimulationBag(out, sim);
    if (!truth.empty()) {
      pdr_driver::createParentFolder(truth);
      pdr_sim::writeTruthStepsCsv(truth, sim.steps, sc.start_time);
    }

    double distance = 0.0;
    for (const auto& s : sim.steps) distance += s.length;
    std::printf("scenario %s: %.1f s, %zu IMU samples at %.0f Hz, %zu steps, %.2f m",
                sc.name.c_str(), sim.trajectory->duration(), sim.samples.size(), sc.sensor.rate,
                sim.steps.size(), distance);
    if (!sim.steps.empty()) std::printf(" (mean step %.3f m)", distance / sim.steps.size());
    if (!sim.still_intervals.empty()) std::printf(", %zu still poses", sim.still_intervals.size());
    if (!sim.pressures.empty()) {
      std::printf(", %zu pressures at %.0f Hz", sim.pressures.size(), sc.sensor.barometer.rate);
    }
    std::printf("\nwrote %s%s%s\n", out.c_str(), truth.empty() ? "" : " and ", truth.c_str());
  } catch (const std::exception& e) {
    std::cerr << "pdr simulate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
