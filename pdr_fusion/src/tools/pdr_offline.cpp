// pdr_offline: runs the fusion pipeline on a recording without a ROS master and writes
//   DIR/steps.csv  t,length,frequency,strength,heading,vertical_p2p   (one row per step;
//                  t in the input's own time base [s], length [m], frequency [Hz],
//                  strength [m/s], heading [rad, ENU yaw], vertical_p2p [m/s^2])
//   DIR/poses.csv  t,x,y,yaw,var_x,var_y,var_yaw  (dead reckoning from (0, 0), one row at the
//                  first sample and one per step)
// Step length: StepLengthModel (height-scaled, frequency-modulated) until pdr_fuzzy lands.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/dead_reckoning.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fusion/step_length_model.h"
#include "recording_reader.h"

namespace {

const char* kUsage =
    "usage: pdr_offline --input REC --format bag|csv --out DIR [--placement waist|handheld]\n"
    "                   [--calibration calib.yaml] [--walker-height M] [--forward-axis X,Y,Z]\n"
    "                   [--method forward_velocity|vertical_acceleration] [--imu-topic T]\n"
    "                   [--mag-topic T] [--magnetometer]\n"
    "  --input REC         a ROS bag (sensor_msgs/Imu on imu/data_raw) or a CSV file with the\n"
    "                      header t,ax,ay,az[,gx,gy,gz][,mx,my,mz] (s, m/s^2, rad/s, T)\n"
    "  --format            bag or csv (default: from the file extension)\n"
    "  --out DIR           output folder (created), gets steps.csv and poses.csv\n"
    "  --placement         waist (default; forward = body +x) or handheld (forward = +y)\n"
    "  --forward-axis      body axis whose horizontal projection is forward (overrides placement)\n"
    "  --calibration       pdr_calibrate's YAML (accelerometer:/gyroscope: sections; a missing "
    "section leaves that triad as it is, said on stderr)\n"
    "  --walker-height M   body height for the step-length model, [0.5, 2.5], default 1.70\n"
    "  --magnetometer      use magnetometer aiding (off by default)\n";

[[noreturn]] void badArgs(const std::string& msg) {
  std::fprintf(stderr, "pdr_offline: %s (see --help)\n", msg.c_str());
  std::exit(2);
}

double parseDouble(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0') badArgs(flag + " '" + v + "' is not a number");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pdr_fusion;
  std::string input, format, out_dir, placement = "waist", calibration, method;
  std::string imu_topic = "imu/data_raw", mag_topic = "imu/mag";
  double height = 1.70;
  bool use_mag = false;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) badArgs(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--input") {
      input = value();
    } else if (a == "--format") {
      format = value();
    } else if (a == "--out") {
      out_dir = value();
    } else if (a == "--placement") {
      placement = value();
    } else if (a == "--calibration") {
      calibration = value();
    } else if (a == "--walker-height") {
      height = parseDouble(a, value());
    } else if (a == "--method") {
      method = value();
    } else if (a == "--imu-topic") {
      imu_topic = value();
    } else if (a == "--mag-topic") {
      mag_topic = value();
    } else if (a == "--magnetometer") {
      use_mag = true;
    } else if (a == "--forward-axis") {
      const std::string v = value();
      double x, y, z;
      char c;
      std::istringstream ss(v);
      if (!(ss >> x >> c >> y >> c >> z)) badArgs("--forward-axis '" + v + "' is not X,Y,Z");
      forward = Eigen::Vector3d(x, y, z);
    } else {
      badArgs("unknown argument '" + a + "'");
    }
  }
  if (input.empty()) badArgs("--input is required");
  if (out_dir.empty()) badArgs("--out is required");
  if (format.empty()) {
    const std::string ext = std::filesystem::path(input).extension().string();
    format = ext == ".bag" ? "bag" : ext == ".csv" ? "csv" : "";
    if (format.empty()) badArgs("--format is required for '" + input + "'");
  }
  if (format != "bag" && format != "csv") badArgs("--format '" + format + "' is not bag or csv");

  PipelineConfig config;
  StepLengthConfig length_config;
  try {
    config.placement = placementFromString(placement, "--placement");
    if (!method.empty()) config.steps.method = stepMethodFromString(method, "--method");
    config.forward_axis = forward;
    config.heading.use_magnetometer = use_mag;
    length_config.walker_height = height;
    validate(length_config, "--walker-height (step_length.)");
    if (!calibration.empty()) {
      // The file pdr_calibrate writes (accelerometer: / gyroscope: sections).
      const auto loaded = calibration::loadCalibrationFile(calibration);
      if (!loaded) throw std::runtime_error(loaded.error().message);
      for (const std::string& missing : calibration::applyCalibration(loaded.value(), config)) {
        std::fprintf(stderr, "pdr_offline: %s has no %s section: that triad is used as it is\n",
                     calibration.c_str(), missing.c_str());
      }
    }
    validate(config);
  } catch (const ConfigError& e) {
    badArgs(e.what());
  } catch (const std::runtime_error& e) {
    badArgs(e.what());
  }

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::ofstream steps_csv(out_dir + "/steps.csv"), poses_csv(out_dir + "/poses.csv");
  if (!steps_csv || !poses_csv) {
    std::fprintf(stderr, "pdr_offline: cannot write into %s\n", out_dir.c_str());
    return 1;
  }
  steps_csv << "t,length,frequency,strength,heading,vertical_p2p\n";
  poses_csv << "t,x,y,yaw,var_x,var_y,var_yaw\n";
  steps_csv.precision(10);
  poses_csv.precision(10);

  FusionPipeline pipeline{config};
  const StepLengthModel length_model{length_config};
  DeadReckoning dr;
  bool first = true;
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [&](double f) {
    if (tty) std::fprintf(stderr, "\rpdr_offline: %3.0f %%", 100.0 * f);
  };
  auto sink = [&](const ImuSample& s) {
    const auto out = pipeline.process(s);
    if (!out) return;
    if (first) {
      poses_csv << s.t << ",0,0," << 0.0 << ",0,0,0\n";
      first = false;
    }
    for (const StepEvent& e : out->steps) {
      const double length = length_model.length(e.frequency);
      const double heading = e.heading_valid ? e.heading : 0.0;
      steps_csv << e.t << ',' << length << ',' << e.frequency << ',' << e.strength << ','
                << (e.heading_valid ? std::to_string(e.heading) : std::string("nan")) << ','
                << e.vertical_p2p << '\n';
      const auto& p = dr.addStep(e.t, length, length_model.variance(e.frequency), heading,
                                 e.heading_valid ? e.heading_variance : M_PI * M_PI);
      poses_csv << p.t << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << p.covariance(0, 0)
                << ',' << p.covariance(1, 1) << ',' << p.yaw_variance << '\n';
    }
  };
  std::size_t n = 0;
  try {
    if (format == "csv") {
      n = tools::readCsv(input, sink);
    } else {
      n = tools::readBag(input, imu_topic, mag_topic, sink, progress);
    }
  } catch (const std::runtime_error& e) {
    if (tty) std::fputc('\n', stderr);
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    return 1;
  }
  if (tty) std::fprintf(stderr, "\r");
  const PipelineCounters& c = pipeline.counters();
  std::fprintf(
      stderr,
      "pdr_offline: %zu samples, %llu steps (%llu inferred in gaps), %llu non-finite "
      "skipped, %llu gaps, %llu backward jumps -> %s/steps.csv, poses.csv\n",
      n, static_cast<unsigned long long>(c.steps), static_cast<unsigned long long>(c.bridged_steps),
      static_cast<unsigned long long>(c.non_finite), static_cast<unsigned long long>(c.gaps),
      static_cast<unsigned long long>(c.time_backwards), out_dir.c_str());
  if (pipeline.forwardAxisDegenerate()) {
    std::fprintf(stderr,
                 "pdr_offline: warning: the forward axis was vertical at start; the "
                 "walking heading is unusable (set --forward-axis)\n");
  }
  return 0;
}
