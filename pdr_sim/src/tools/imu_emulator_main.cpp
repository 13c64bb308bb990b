// imu_emulator: stands in for a Bluetooth IMU module. Streams a simulated walk (or a recorded
// bag) at real-time pace in one of the driver's protocols over a pseudo-terminal or TCP, with
// the faults of a real link injected on request.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "pdr_driver/command_line.h"
#include "pdr_driver/ros/bag_input.h"
#include "pdr_driver/transport.h"
#include "pdr_sim/emulator/emulator_link.h"
#include "pdr_sim/emulator/fault_injector.h"
#include "pdr_sim/emulator/sample_encoder.h"
#include "pdr_sim/emulator/witmotion_module.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

const char* kUsage =
    "usage: imu_emulator (--scenario NAME|FILE.yaml [--duration S] [--seed N] | --bag FILE)\n"
    "                    [--protocol witmotion|pdr|csv] (--pty [--link PATH] | --tcp [HOST:]PORT)\n"
    "                    [--speed X] [--start-delay S] [--repeat]\n"
    "                    [--corrupt F] [--drop F] [--cut-at T --cut-for S] [--jitter S]\n"
    "                    [--fault-seed N] [--witmotion-rate HZ]\n"
    "Streams IMU samples as a module would: WitMotion frames, pdr frames or CSV text, at the\n"
    "samples' own pace (times --speed); with a barometer (the scenario's, or imu/pressure in the\n"
    "bag) WitMotion 0x56 pressure frames too. --pty creates a pseudo-terminal (its path is "
    "printed;\n"
    "--link makes a symbolic link to it); --tcp serves one client at a time.\n"
    "Faults: --corrupt F flips a fraction F of the bytes, --drop F drops a fraction F of the\n"
    "sample periods, --cut-at T --cut-for S takes the link down for S seconds at stream time T\n"
    "(a pseudo-terminal comes back under a new path, the link follows), --jitter S delays each\n"
    "write by |N(0, S)|.\n"
    "WitMotion: the stream goes out at --witmotion-rate HZ (default: the samples' own rate; below\n"
    "it every n-th sample), and the driver's commands are taken as a module takes them: unlock,\n"
    "then RRATE changes that rate (each command reported on stderr; writes while locked are\n"
    "ignored).\n";

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

// Each pressure (t as the samples') goes with the first sample period at or after it, as a
// module sends its 0x56 frame after that period's IMU frames; none after the last sample.
std::vector<std::optional<double>> pressurePerSample(
    const std::vector<pdr_sim::ImuSample>& samples,
    const std::vector<pdr_sim::PressureSample>& pressures) {
  std::vector<std::optional<double>> out(samples.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < samples.size() && k < pressures.size(); ++i) {
    while (k < pressures.size() && pressures[k].t <= samples[i].t + 1e-9)
      out[i] = pressures[k++].pressure;
  }
  return out;
}

std::vector<pdr_sim::ImuSample> readBag(const std::string& path,
                                        std::vector<pdr_sim::PressureSample>* pressures) {
  rosbag::Bag bag;  // a bag that cannot be read, or a damaged message: BagReadError naming it
  pdr_driver::openBagForReading(bag, path);
  pdr_driver::BagMessageReader reader(path);
  std::vector<pdr_sim::ImuSample> out;
  Eigen::Vector3d last_mag = Eigen::Vector3d::Zero();
  double t0 = -1.0;
  std::size_t without_rate = 0;  // accelerometer-only samples (sensor_msgs/Imu's "no rate" mark)
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{"imu/data_raw", "imu/mag",
                                                                     "imu/pressure"}))) {
    if (auto p = reader.as<sensor_msgs::FluidPressure>(m)) {
      pdr_sim::PressureSample ps;
      ps.t = p->header.stamp.toSec();  // made relative to the first sample below
      ps.pressure = p->fluid_pressure;
      pressures->push_back(ps);
    } else if (auto mag = reader.as<sensor_msgs::MagneticField>(m)) {
      last_mag = {mag->magnetic_field.x, mag->magnetic_field.y, mag->magnetic_field.z};
    } else if (auto imu = reader.as<sensor_msgs::Imu>(m)) {
      const double t = imu->header.stamp.toSec();
      if (t0 < 0.0) t0 = t;
      pdr_sim::ImuSample s;
      s.t = t - t0;
      s.accel = {imu->linear_acceleration.x, imu->linear_acceleration.y,
                 imu->linear_acceleration.z};
      if (imu->angular_velocity_covariance[0] == -1.0) {
        ++without_rate;  // the encoders always send a rate: zero
      } else {
        s.gyro = {imu->angular_velocity.x, imu->angular_velocity.y, imu->angular_velocity.z};
      }
      s.mag = last_mag;
      out.push_back(s);
    }
  }
  if (out.empty()) throw std::runtime_error(path + ": no sensor_msgs/Imu on imu/data_raw");
  for (pdr_sim::PressureSample& p : *pressures) p.t -= t0;
  std::stable_sort(pressures->begin(), pressures->end(),
                   [](const auto& a, const auto& b) { return a.t < b.t; });
  if (without_rate > 0) {
    // A device sends its rates whatever they are: the driver cannot tell these zeros from a
    // gyro at rest, so the heading downstream will not turn.
    std::printf(
        "imu_emulator: %s: %zu of %zu samples have no rate (angular_velocity_covariance[0] = -1): "
        "streamed as zero rates\n",
        path.c_str(), without_rate, out.size());
    std::fflush(stdout);
  }
  return out;
}

void sleepUntil(const timespec& start, double seconds) {
  timespec when = start;
  const auto whole = static_cast<time_t>(seconds);
  when.tv_sec += whole;
  when.tv_nsec += static_cast<long>((seconds - static_cast<double>(whole)) * 1e9);
  if (when.tv_nsec >= 1000000000L) {
    when.tv_sec += 1;
    when.tv_nsec -= 1000000000L;
  }
  while (!g_stop && clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &when, nullptr) == EINTR) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario, bag, protocol_name = "witmotion", link_path, tcp;
  bool pty = false, repeat = false;
  double duration = -1.0, speed = 1.0, start_delay = 0.0, witmotion_rate = 0.0;
  unsigned long long seed = 1, fault_seed = 7;
  pdr_sim::FaultConfig faults;
  pdr_driver::CommandLine cli("imu_emulator", argc, argv, kUsage);
  while (cli.next()) {
    if (cli.is("--scenario")) {
      scenario = cli.value();
    } else if (cli.is("--bag")) {
      bag = cli.value();
    } else if (cli.is("--duration")) {
      duration = cli.number(1e-3, pdr_sim::kMaxDuration);
    } else if (cli.is("--seed")) {
      seed = static_cast<unsigned long long>(cli.integer(0, 2147483647));
    } else if (cli.is("--protocol")) {
      protocol_name = cli.value();
    } else if (cli.is("--pty")) {
      pty = true;
    } else if (cli.is("--link")) {
      link_path = cli.value();
    } else if (cli.is("--tcp")) {
      tcp = cli.value();
    } else if (cli.is("--speed")) {
      speed = cli.number(1e-3, 1000.0);
    } else if (cli.is("--start-delay")) {
      start_delay = cli.number(0.0, 1e6);
    } else if (cli.is("--repeat")) {
      repeat = true;
    } else if (cli.is("--corrupt")) {
      faults.corrupt_fraction = cli.number();
    } else if (cli.is("--drop")) {
      faults.drop_fraction = cli.number();
    } else if (cli.is("--cut-at")) {
      faults.cut_at = cli.number();
    } else if (cli.is("--cut-for")) {
      faults.cut_for = cli.number();
    } else if (cli.is("--jitter")) {
      faults.jitter = cli.number();
    } else if (cli.is("--witmotion-rate")) {
      witmotion_rate = cli.number(0.1, 1000.0);
    } else if (cli.is("--fault-seed")) {
      fault_seed = static_cast<unsigned long long>(cli.integer(0, 2147483647));
    } else {
      cli.unknown();
    }
  }
  if (scenario.empty() == bag.empty()) cli.fail("give one of --scenario or --bag");
  if (pty == !tcp.empty()) cli.fail("give one of --pty or --tcp");
  if (!link_path.empty() && !pty) cli.fail("--link goes with --pty");
  // The link replaces the file it names and is removed at the end: not the recording played.
  cli.refuseOverwriting("--link", link_path, {bag, scenario});
  if (const std::string e = faults.validate(); !e.empty()) cli.fail(e);
  if (witmotion_rate > 0.0 && protocol_name != "witmotion")
    cli.fail("--witmotion-rate goes with --protocol witmotion");
  // --tcp [HOST:]PORT is the driver's tcp:// URL without the scheme (host 127.0.0.1 by default).
  pdr_driver::PortSpec listen;
  if (!tcp.empty()) {
    const bool has_host = tcp.find(':') != std::string::npos;
    std::string error;
    if (!pdr_driver::parsePortUrl("tcp://" + (has_host ? tcp : "127.0.0.1:" + tcp), listen,
                                  error)) {
      cli.fail("--tcp: '" + tcp + "' is not [HOST:]PORT with PORT in [1, 65535] (" + error + ")");
    }
  }

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const pdr_sim::Protocol protocol = pdr_sim::parseProtocol(protocol_name);
    std::vector<pdr_sim::ImuSample> samples;
    std::vector<pdr_sim::PressureSample> pressures;
    double rate = 100.0;
    if (!scenario.empty()) {
      pdr_sim::Scenario sc = pdr_sim::loadScenario(scenario);
      if (duration > 0.0) sc.duration = duration;
      rate = sc.sensor.rate;
      pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);
      samples = std::move(sim.samples);
      pressures = std::move(sim.pressures);
    } else {
      samples = readBag(bag, &pressures);
      if (samples.size() > 1) rate = (samples.size() - 1) / (samples.back().t - samples.front().t);
    }
    const std::vector<std::optional<double>> pressure_of = pressurePerSample(samples, pressures);
    if (!pressures.empty()) {
      std::printf("imu_emulator: %zu pressures%s\n", pressures.size(),
                  protocol == pdr_sim::Protocol::kWitmotion
                      ? " as WitMotion 0x56 frames"
                      : ": not sent (only the witmotion protocol carries a pressure)");
      std::fflush(stdout);
    }

    std::unique_ptr<pdr_sim::EmulatorLink> link;
    if (pty) {
      link = std::make_unique<pdr_sim::PtyLink>(link_path);
    } else {
      link = std::make_unique<pdr_sim::TcpLink>(listen.host, listen.tcp_port);
    }
    pdr_sim::SampleEncoder encoder(protocol, rate);
    pdr_sim::FaultInjector injector(faults, fault_seed);
    auto bringUp = [&]() {
      const std::string where = link->open();
      std::printf("imu_emulator: %s on %s%s%s\n", protocol_name.c_str(), where.c_str(),
                  link_path.empty() ? "" : ", linked at ", link_path.c_str());
      std::fflush(stdout);
      const std::vector<uint8_t> hello = encoder.greeting();
      if (!hello.empty()) link->write(hello.data(), hello.size());
    };
    bringUp();

    timespec start{};
    clock_gettime(CLOCK_MONOTONIC, &start);
    const double period = samples.size() > 1 ? samples[1].t - samples[0].t : 0.01;
    const bool witmotion = protocol == pdr_sim::Protocol::kWitmotion;
    pdr_sim::WitmotionModule module(witmotion_rate > 0.0 ? witmotion_rate : 1.0 / period, period);
    if (witmotion_rate > 0.0) {
      std::printf("imu_emulator: WitMotion output rate %g Hz (the samples' %g Hz)\n",
                  witmotion_rate, 1.0 / period);
      std::fflush(stdout);
    }
    auto takeCommands = [&]() {
      uint8_t in[256];
      for (std::size_t n; (n = link->read(in, sizeof in)) > 0;)
        for (const std::string& r : module.receive(in, n))
          std::fprintf(stderr, "imu_emulator: module command: %s\n", r.c_str());
    };
    const double lap = samples.back().t - samples.front().t + period;
    double offset = start_delay;  // stream time of the current lap's first sample
    double next_greeting = 5.0;
    do {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const pdr_sim::ImuSample& s = samples[i];
        if (g_stop) break;
        const double t = offset + s.t - samples.front().t;
        sleepUntil(start, t / speed + injector.nextDelay());
        if (injector.linkDown(t)) {
          if (link->isOpen()) {
            link->close();
            std::printf("imu_emulator: link cut at %.2f s\n", t);
            std::fflush(stdout);
          }
          continue;  // samples during a cut are lost, as on a real link
        }
        if (!link->isOpen()) bringUp();
        if (witmotion) {
          takeCommands();
          if (!module.due(t)) continue;
        }
        if (t >= next_greeting) {  // a driver that connects late still learns the device
          const std::vector<uint8_t> hello = encoder.greeting();
          if (!hello.empty()) link->write(hello.data(), hello.size());
          next_greeting += 5.0;
        }
        std::vector<uint8_t> bytes = encoder.encode(s, t, pressure_of[i]);
        if (injector.apply(bytes)) link->write(bytes.data(), bytes.size());
      }
      offset += lap;
    } while (repeat && !g_stop);

    const pdr_sim::FaultCounters& c = injector.counters();
    std::printf(
        "imu_emulator: done: %llu periods sent, %llu dropped, %llu bytes (%llu corrupted "
        "in %llu periods), %llu bytes lost unread\n",
        static_cast<unsigned long long>(c.frames_sent),
        static_cast<unsigned long long>(c.frames_dropped),
        static_cast<unsigned long long>(c.bytes_sent),
        static_cast<unsigned long long>(c.bytes_corrupted),
        static_cast<unsigned long long>(c.frames_corrupted),
        static_cast<unsigned long long>(link->bytesLost()));
  } catch (const std::exception& e) {
    std::cerr << "imu_emulator: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
