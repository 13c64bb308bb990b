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
#include <optional>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_driver/ros/bag_input.h"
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
    "The folders of --output and --plot are created when they are not there.\n"
    "Exit: 0 done, 1 the data do not allow a calibration (message says why), 2 bad arguments.\n";

int fail(const pc::CalibrationError& e) {
  std::cerr << "pdr_calibrate: " << e.message << "\n";
  return 1;
}

// The folder `file` is written into, created when it is not there; false (the folder named on
// stderr) when it cannot be.
bool outputFolder(const std::string& file) {
  std::string error;
  if (pdr_driver::createParentFolder(file, &error)) return true;
  std::cerr << "pdr_calibrate: " << error << "\n";
  return false;
}

pc::Outcome<pc::ImuRecording> readBag(const std::string& path) {
  pc::ImuRecording rec;
  try {
    rosbag::Bag bag;
    pdr_driver::openBagForReading(bag, path);
    rosbag::View view(
        bag, rosbag::TopicQuery(std::vector<std::string>{"imu/data_raw", "/imu/data_raw"}));
    pdr_driver::BagMessageReader reader(path);
    for (const rosbag::MessageInstance& m : view) {
      const sensor_msgs::Imu::ConstPtr imu = reader.as<sensor_msgs::Imu>(m);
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
  } catch (const pdr_driver::BagReadError& e) {  // names the bag, and where it is damaged
    return pc::makeError(pc::CalibrationErrorCode::kBadFile, e.what());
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
  pdr_driver::CommandLine cli("pdr_calibrate", argc, argv, kUsage);
  std::string sensor, input, format, output, method, accel_input, plot;
  double gravity = 9.80665, rate_deg = 300.0;
  std::optional<double> still;
  bool fit_rotation = false;
  pc::RobustFitConfig fit;
  fit.progress = progressPrinter();
  std::optional<double> sat_lo, sat_hi;
  bool range_given = false, rate_given = false;
  while (cli.next()) {
    if (cli.is("--input")) {
      input = cli.value();
    } else if (cli.is("--format")) {
      format = cli.value();
    } else if (cli.is("--output")) {
      output = cli.value();
    } else if (cli.is("--gravity")) {
      gravity = cli.number(9.7, 9.9);
    } else if (cli.is("--rate")) {
      rate_deg = cli.number(1e-3, 10000.0);
      rate_given = true;
    } else if (cli.is("--method")) {
      method = cli.value();
      if (method != "turntable" && method != "poses")
        cli.fail("--method must be turntable or poses, got '" + method + "'");
    } else if (cli.is("--accel-input")) {
      accel_input = cli.value();
    } else if (cli.is("--still")) {
      still = cli.number(1e-3, 3600.0);
    } else if (cli.is("--loss")) {
      const std::string l = cli.value();
      if (l == "huber") {
        fit.loss = pc::RobustLoss::kHuber, fit.tuning = 1.345;
      } else if (l == "cauchy") {
        fit.loss = pc::RobustLoss::kCauchy, fit.tuning = 2.385;
      } else if (l == "none") {
        fit.loss = pc::RobustLoss::kNone;
      } else {
        cli.fail("--loss must be huber, cauchy or none, got '" + l + "'");
      }
    } else if (cli.is("--range")) {
      const std::vector<double> r = cli.numbers(2);
      if (!(r[0] < r[1])) cli.fail("--range must be LO,HI with LO < HI");
      sat_lo = r[0], sat_hi = r[1];
      range_given = true;
    } else if (cli.is("--plot")) {
      plot = cli.value();
    } else if (cli.is("--fit-frame-rotation")) {
      fit_rotation = true;
    } else if (!cli.isOption() && sensor.empty()) {
      sensor = cli.arg();
      if (sensor != "accel" && sensor != "gyro")
        cli.fail("first argument must be accel or gyro, got '" + sensor + "'");
    } else {
      cli.unknown();
    }
  }
  if (sensor.empty()) cli.fail("missing accel|gyro");
  if (input.empty()) cli.fail("missing --input");
  if (format.empty()) cli.fail("missing --format");
  if (output.empty()) cli.fail("missing --output");
  if (format != "csv" && format != "imu_tk" && format != "bag")
    cli.fail("--format must be csv, imu_tk or bag, got '" + format + "'");
  // The calibration file and the plot: neither over a recording read, nor over each other.
  cli.refuseOverwriting("--output", output, {input, accel_input});
  if (!plot.empty()) cli.refuseOverwriting("--plot", plot, {input, accel_input});
  cli.refuseSameFile({{"--output", output}, {"--plot", plot}});
  if (sensor == "accel" && !method.empty()) cli.fail("--method is for gyro only");
  if (method.empty()) method = "turntable";
  // An option the chosen fit does not read would be ignored without a word.
  const bool poses = sensor == "gyro" && method == "poses";
  if (rate_given && !(sensor == "gyro" && method == "turntable"))
    cli.fail("--rate applies to gyro --method turntable");
  if (fit_rotation && !poses) cli.fail("--fit-frame-rotation applies to gyro --method poses");
  if (!accel_input.empty() && !(poses && format == "imu_tk"))
    cli.fail("--accel-input applies to gyro --method poses --format imu_tk");
  if (!still) still = (sensor == "gyro" && method == "turntable") ? 10.0 : 50.0;
  if (format == "imu_tk" && !range_given) sat_lo = 0.0, sat_hi = 65535.0;

  // Read.
  pc::TriadSeries accel, gyro;
  if (format == "imu_tk") {
    const bool need_accel = sensor == "accel" || method == "poses";
    if (sensor == "gyro") {
      auto g = pc::readImuTkFile(input);
      if (!g.ok()) return fail(g.error());
      gyro = g.value();
    }
    if (need_accel) {
      const std::string apath = sensor == "accel" ? input : accel_input;
      if (apath.empty()) cli.fail("gyro --method poses with --format imu_tk needs --accel-input");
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
  dc.initial_still_duration = *still;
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
    tc.initial_still_duration = *still;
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
  if (!outputFolder(output)) return 1;
  const auto w = pc::writeCalibrationSection(output, section, result, info);
  if (!w.ok()) return fail(w.error());
  std::printf("wrote %s: section %s\n", output.c_str(), section.c_str());
  if (!plot.empty()) {
    if (!outputFolder(plot)) return 1;
    const auto p = pc::writeNormErrorPlot(plot, result, percent_of > 0 ? percent_of : 0.0);
    if (!p.ok()) return fail(p.error());
    std::printf("wrote %s\n", plot.c_str());
  }
  return 0;
}
