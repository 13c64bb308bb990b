// pdr_calibrate: fits the accelerometer or gyroscope calibration of a recording and writes it to
// a YAML file (merged when it exists). See pdr_fusion/CALIBRATION.md.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/calibration/gyro_calibration.h"
#include "pdr_fusion/calibration/norm_error_plot.h"

namespace pc = pdr_fusion::calibration;

namespace {

const char* kUsage =
    "usage: pdr_calibrate accel|gyro --input REC --format csv|imu_tk|bag --output calib.yaml\n"
    "                     [--gravity G] [--rate DEG_S] [--method turntable|poses]\n"
    "                     [--accel-input REC] [--still S] [--loss huber|cauchy|none]\n"
    "                     [--range LO,HI] [--fit-frame-rotation] [--plot out.png]\n"
    "\n"
    "  accel          static poses: 9 or more still orientations after a still start\n"
    "  gyro           --method turntable (default): still start, then 6+ rotations at --rate\n"
    "                 --method poses: turntable-free (IMU-TK), the accelerometer recording of\n"
    "                 the same poses is needed (same file for csv/bag, --accel-input for imu_tk)\n"
    "  --input        the recording; units are whatever the sensor gives (counts included)\n"
    "  --format       csv: t,ax,ay,az,gx,gy,gz; imu_tk: 'time x y z' per line;\n"
    "                 bag: sensor_msgs/Imu on imu/data_raw\n"
    "  --output       YAML with accelerometer:/gyroscope: sections (other sections kept)\n"
    "  --gravity      local gravity [m/s^2], default 9.80665\n"
    "  --rate         turntable rate [deg/s], default 300\n"
    "  --still        still start [s], default 50 (accel, poses) or 10 (turntable)\n"
    "  --loss         robust loss of the fit, default huber\n"
    "  --range        raw saturation limits; default 0,65535 for imu_tk, none otherwise\n"
    "  --fit-frame-rotation  poses: also fit the gyro frame's rotation against the accelerometer\n"
    "  --plot         PNG of the norm error per interval before and after (paper Fig. 4 / 6)\n"
    "Exit: 0 done, 1 the data do not allow a calibration (message says why), 2 bad arguments.\n";

int badArgs(const std::string& msg) {
  std::cerr << "pdr_calibrate: " << msg << " (see --help)\n";
  return 2;
}

int fail(const pc::CalibrationError& e) {
  std::cerr << "pdr_calibrate: " << e.message << "\n";
  return 1;
}

bool parseDouble(const std::string& s, double* v) {
  try {
    std::size_t used = 0;
    *v = std::stod(s, &used);
    return used == s.size() && std::isfinite(*v);
  } catch (...) {
    return false;
  }
}

pc::Outcome<pc::ImuRecording> readBag(const std::string& path) {
  pc::ImuRecording rec;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(
        bag, rosbag::TopicQuery(std::vector<std::string>{"imu/data_raw", "/imu/data_raw"}));
    for (const rosbag::MessageInstance& m : view) {
      const sensor_msgs::Imu::ConstPtr imu = m.instantiate<sensor_msgs::Imu>();
      if (!imu) {
        return pc::makeError(pc::CalibrationErrorCode::kBadFile,
                             path + ": topic " + m.getTopic() + " is not sensor_msgs/Imu");
      }
      const double t = imu->header.stamp.toSec();
      rec.accel.push_back(
          {t, Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y,
                              imu->linear_acceleration.z)});
      rec.gyro.push_back({t, Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y,
                                             imu->angular_velocity.z)});
    }
  } catch (const std::exception& e) {
    return pc::makeError(pc::CalibrationErrorCode::kBadFile, path + ": " + e.what());
  }
  if (rec.accel.empty()) {
    return pc::makeError(pc::CalibrationErrorCode::kBadFile,
                         path + ": no sensor_msgs/Imu messages on imu/data_raw");
  }
  return rec;
}

// Progress line on a terminal only (a pipe or log file gets the summary alone).
std::function<void(const pc::FitProgress&)> progressPrinter() {
  if (!::isatty(STDOUT_FILENO)) return nullptr;
  return [](const pc::FitProgress& p) {
    std::printf("\r  fitting: reweighting round %d, iteration %3d, cost %.6g   ", p.irls_round,
                p.iteration, p.cost);
    std::fflush(stdout);
  };
}

void endProgress() {
  if (::isatty(STDOUT_FILENO)) std::printf("\r%78s\r", "");
}

void printIntervals(const std::vector<pc::StaticInterval>& iv, const char* what) {
  std::printf("%zu %s found:\n", iv.size(), what);
  for (std::size_t i = 0; i < iv.size(); ++i)
    std::printf("  %3zu  t = %9.3f .. %9.3f s  (%zu samples)\n", i, iv[i].t_begin, iv[i].t_end,
                iv[i].size());
}

void printResult(const char* name, const pc::TriadCalibration& c, const std::string& unit,
                 double percent_of) {
  const pdr_fusion::SensorErrorModel& m = c.model;
  std::printf("%s calibration (%zu used, %zu rejected):\n", name, c.intervals_used,
              c.intervals_rejected);
  for (int a = 0; a < 3; ++a) {
    std::printf("  %c: scale %.8g +- %.2g  bias %.8g +- %.2g  nonorthogonality %.6f +- %.2g rad\n",
                "xyz"[a], m.scale[a], c.scale_stddev[a], m.bias[a], c.bias_stddev[a],
                m.nonorthogonality[a], c.nonorthogonality_stddev[a]);
  }
  if (c.frame_rotation.squaredNorm() > 0.0)
    std::printf("  frame rotation [%.6f %.6f %.6f] rad\n", c.frame_rotation.x(),
                c.frame_rotation.y(), c.frame_rotation.z());
  std::printf("  residual rms: before %.6g %s (%s), after %.6g %s", c.residual_rms_before,
              unit.c_str(), c.before_reference.c_str(), c.residual_rms_after, unit.c_str());
  if (percent_of > 0.0)
    std::printf("  (%.4f%% -> %.4f%% of the reference)", 100 * c.residual_rms_before / percent_of,
                100 * c.residual_rms_after / percent_of);
  std::printf("\n");
  for (const std::string& n : c.notes) std::printf("  note: %s\n", n.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  if (args.empty()) return badArgs("missing accel|gyro");
  const std::string sensor = args[0];
  if (sensor != "accel" && sensor != "gyro")
    return badArgs("first argument must be accel or gyro, got '" + sensor + "'");
  std::map<std::string, std::string> opt;
  bool fit_rotation = false;
  static const std::vector<std::string> kValued = {
      "--input",       "--format", "--output", "--gravity", "--rate", "--method",
      "--accel-input", "--still",  "--loss",   "--range",   "--plot"};
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--fit-frame-rotation") {
      fit_rotation = true;
      continue;
    }
    if (std::find(kValued.begin(), kValued.end(), args[i]) == kValued.end())
      return badArgs("unknown argument '" + args[i] + "'");
    if (i + 1 >= args.size()) return badArgs(args[i] + " needs a value");
    opt[args[i]] = args[i + 1];
    ++i;
  }
  for (const char* req : {"--input", "--format", "--output"})
    if (!opt.count(req)) return badArgs(std::string("missing ") + req);
  const std::string format = opt["--format"];
  if (format != "csv" && format != "imu_tk" && format != "bag")
    return badArgs("--format must be csv, imu_tk or bag, got '" + format + "'");
  double gravity = 9.80665, rate_deg = 300.0;
  if (opt.count("--gravity") &&
      (!parseDouble(opt["--gravity"], &gravity) || gravity < 9.7 || gravity > 9.9))
    return badArgs("--gravity must be a number in [9.7, 9.9] m/s^2, got '" + opt["--gravity"] +
                   "'");
  if (opt.count("--rate") &&
      (!parseDouble(opt["--rate"], &rate_deg) || rate_deg <= 0.0 || rate_deg > 10000.0))
    return badArgs("--rate must be a number in (0, 10000] deg/s, got '" + opt["--rate"] + "'");
  const std::string method = opt.count("--method") ? opt["--method"] : "turntable";
  if (method != "turntable" && method != "poses")
    return badArgs("--method must be turntable or poses, got '" + method + "'");
  if (sensor == "accel" && opt.count("--method")) return badArgs("--method is for gyro only");
  double still = (sensor == "gyro" && method == "turntable") ? 10.0 : 50.0;
  if (opt.count("--still") &&
      (!parseDouble(opt["--still"], &still) || still <= 0.0 || still > 3600.0))
    return badArgs("--still must be a number in (0, 3600] s, got '" + opt["--still"] + "'");
  pc::RobustFitConfig fit;
  fit.progress = progressPrinter();
  if (opt.count("--loss")) {
    const std::string l = opt["--loss"];
    if (l == "huber") {
      fit.loss = pc::RobustLoss::kHuber, fit.tuning = 1.345;
    } else if (l == "cauchy") {
      fit.loss = pc::RobustLoss::kCauchy, fit.tuning = 2.385;
    } else if (l == "none") {
      fit.loss = pc::RobustLoss::kNone;
    } else {
      return badArgs("--loss must be huber, cauchy or none, got '" + l + "'");
    }
  }
  std::optional<double> sat_lo, sat_hi;
  if (format == "imu_tk") sat_lo = 0.0, sat_hi = 65535.0;
  if (opt.count("--range")) {
    const std::string r = opt["--range"];
    const auto comma = r.find(',');
    double lo, hi;
    if (comma == std::string::npos || !parseDouble(r.substr(0, comma), &lo) ||
        !parseDouble(r.substr(comma + 1), &hi) || !(lo < hi))
      return badArgs("--range must be LO,HI with LO < HI, got '" + r + "'");
    sat_lo = lo, sat_hi = hi;
  }

  // Read.
  pc::TriadSeries accel, gyro;
  const std::string input = opt["--input"];
  if (format == "imu_tk") {
    const bool need_accel = sensor == "accel" || method == "poses";
    if (sensor == "gyro") {
      auto g = pc::readImuTkFile(input);
      if (!g.ok()) return fail(g.error());
      gyro = g.value();
    }
    if (need_accel) {
      const std::string apath = sensor == "accel" ? input : opt["--accel-input"];
      if (apath.empty())
        return badArgs("gyro --method poses with --format imu_tk needs --accel-input");
      auto a = pc::readImuTkFile(apath);
      if (!a.ok()) return fail(a.error());
      accel = a.value();
    }
  } else {
    auto rec = format == "csv" ? pc::readImuCsvFile(input) : readBag(input);
    if (!rec.ok()) return fail(rec.error());
    accel = rec.value().accel;
    gyro = rec.value().gyro;
  }

  pc::StaticDetectorConfig dc;
  dc.initial_still_duration = still;
  pc::AccelCalibrationConfig ac;
  ac.gravity = gravity;
  ac.saturation_low = sat_lo;
  ac.saturation_high = sat_hi;
  ac.fit = fit;
  pc::TriadCalibration result;
  pc::CalibrationFileInfo info;
  std::string section;
  double percent_of = 0.0;
  if (sensor == "accel" || method == "poses") {
    pc::StaticDetection det;
    auto a = pc::calibrateAccelerometerFromRecording(accel, dc, ac, &det);
    endProgress();
    if (!a.ok()) return fail(a.error());
    printIntervals(det.intervals, "static intervals");
    printResult("accelerometer", a.value(), "m/s^2", gravity);
    if (sensor == "accel") {
      result = a.value();
      section = "accelerometer";
      info = {"static poses", "m/s^2"};
      percent_of = gravity;
    } else {
      const auto bias = pc::estimateGyroBias(gyro, det.intervals.front());
      if (!bias.ok()) return fail(bias.error());
      pc::GyroPosesConfig gc;
      gc.fit = fit;
      gc.fit_frame_rotation = fit_rotation;
      gc.saturation_low = sat_lo;
      gc.saturation_high = sat_hi;
      auto g =
          pc::calibrateGyroFromPoses(gyro, accel, det.intervals, a.value().model, bias.value(), gc);
      endProgress();
      if (!g.ok()) return fail(g.error());
      result = g.value();
      section = "gyroscope";
      info = {"turntable-free (poses)", "rad"};
      printResult("gyroscope (turntable-free; residual = gravity direction error)", result, "rad",
                  0.0);
    }
  } else {
    pc::GyroTurntableConfig tc;
    tc.rate = rate_deg * M_PI / 180.0;
    tc.initial_still_duration = still;
    tc.fit = fit;
    std::vector<pc::StaticInterval> segments;
    auto g = pc::calibrateGyroTurntableFromRecording(gyro, tc, &segments);
    endProgress();
    if (!g.ok()) return fail(g.error());
    printIntervals(segments, "constant-rate rotations");
    result = g.value();
    section = "gyroscope";
    info = {"turntable", "rad/s"};
    percent_of = tc.rate;
    printResult("gyroscope (turntable)", result, "rad/s", percent_of);
  }
  const auto w = pc::writeCalibrationSection(opt["--output"], section, result, info);
  if (!w.ok()) return fail(w.error());
  std::printf("wrote %s: section %s\n", opt["--output"].c_str(), section.c_str());
  if (opt.count("--plot")) {
    const auto p = pc::writeNormErrorPlot(opt["--plot"], result, percent_of > 0 ? percent_of : 0.0);
    if (!p.ok()) return fail(p.error());
    std::printf("wrote %s\n", opt["--plot"].c_str());
  }
  return 0;
}
