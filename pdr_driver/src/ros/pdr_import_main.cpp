// pdr_import: converts recordings (CSV, Xsens MT text, WitMotion / pdr raw byte logs) to a bag
// with imu/data_raw (sensor_msgs/Imu), imu/mag (sensor_msgs/MagneticField) and import/info
// (std_msgs/String describing the import, e.g. accel_only=true).
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/witmotion.h"

namespace {

const char* kUsage =
    "usage: pdr_import --format csv|xsens|witmotion-log|pdr-log INPUT OUTPUT.bag [options]\n"
    "  csv:            header row naming t, ax ay az, optional gx gy gz, mx my mz (or other\n"
    "                  names, given with --column); fields may be quoted\n"
    "%s"
    "  xsens:          Xsens MT text export (PacketCounter, Acc_*, Gyr_*, Mag_*)\n"
    "    --xsens-mag-field-ut F     local field strength [uT] to scale the normalised Mag_*;\n"
    "                               without it the magnetometer is not imported\n"
    "  witmotion-log:  raw bytes of a WitMotion stream\n"
    "    --rate HZ                  sample rate (needed unless the log has 0x50 time frames)\n"
    "    --accel-range-g G --gyro-range-dps D --mag-tesla-per-lsb S  (defaults 16, 2000, 1e-7)\n"
    "  pdr-log:        raw bytes of a pdr-protocol stream (device timestamps)\n"
    "  common:\n"
    "    --frame-id ID              header frame_id (default imu_link)\n"
    "    --time-offset S            added to every stamp [s] (default 0 for csv: stamps equal t;\n"
    "                               1 for the others, whose time starts at 0)\n"
    "Exit status: 0 done, 1 input error (file:line: reason), 2 bad arguments.\n";

int badArgs(const std::string& msg) {
  std::cerr << "pdr_import: " << msg << " (see --help)\n";
  return 2;
}

bool number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> opt;
  std::vector<std::string> pos;
  const std::map<std::string, bool> known = {
      {"--format", true},        {"--xsens-mag-field-ut", true}, {"--rate", true},
      {"--accel-range-g", true}, {"--gyro-range-dps", true},     {"--mag-tesla-per-lsb", true},
      {"--frame-id", true},      {"--time-offset", true}};
  pdr_driver::CsvImportOptions csv;
  std::string first_csv_option;  // for the error when the format is not csv
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf(kUsage, pdr_driver::kCsvOptionsHelp);
      return 0;
    }
    if (a.rfind("--", 0) == 0) {
      const bool csv_option = pdr_driver::isCsvOption(a);
      if (!csv_option && !known.count(a)) return badArgs("unknown option " + a);
      if (i + 1 >= argc) return badArgs(a + " needs a value");
      const std::string v = argv[++i];
      std::string error;
      if (!csv_option) {
        opt[a] = v;
      } else if (pdr_driver::applyCsvOption(a, v, csv, &error) && !error.empty()) {
        return badArgs(error);
      } else if (first_csv_option.empty()) {
        first_csv_option = a;
      }
    } else {
      pos.push_back(a);
    }
  }
  if (!opt.count("--format")) return badArgs("--format is required");
  if (pos.size() != 2) return badArgs("expected INPUT and OUTPUT.bag");
  const std::string format = opt["--format"], input = pos[0], output = pos[1];
  if (format != "csv" && format != "xsens" && format != "witmotion-log" && format != "pdr-log")
    return badArgs("--format '" + format + "' unknown (csv, xsens, witmotion-log, pdr-log)");
  auto numberOpt = [&](const char* name, double def, double lo, double hi, double& out) {
    out = def;
    if (!opt.count(name)) return true;
    if (!number(opt[name], out) || out < lo || out > hi) {
      std::cerr << "pdr_import: " << name << " '" << opt[name] << "' is not a number in [" << lo
                << ", " << hi << "] (see --help)\n";
      return false;
    }
    return true;
  };
  double offset, rate, mag_ut, accel_range, gyro_range, mag_lsb;
  if (!numberOpt("--time-offset", format == "csv" ? 0.0 : 1.0, 0.0, 4e9, offset) ||
      !numberOpt("--rate", 0.0, 0.0, 10000.0, rate) ||
      !numberOpt("--xsens-mag-field-ut", 0.0, 0.0, 1e4, mag_ut) ||
      !numberOpt("--accel-range-g", 16.0, 1.0, 1000.0, accel_range) ||
      !numberOpt("--gyro-range-dps", 2000.0, 1.0, 1e5, gyro_range) ||
      !numberOpt("--mag-tesla-per-lsb", 1e-7, 1e-12, 1e-3, mag_lsb))
    return 2;
  const std::string frame_id = opt.count("--frame-id") ? opt["--frame-id"] : "imu_link";

  pdr_driver::ReadResult r;
  if (format == "csv") {
    r = pdr_driver::readImuCsv(input, csv);
  } else {
    if (!first_csv_option.empty()) return badArgs(first_csv_option + " applies to --format csv");
    if (format == "xsens") {
      pdr_driver::XsensImportOptions o;
      o.mag_field_tesla = mag_ut * 1e-6;
      r = pdr_driver::readXsensText(input, o);
    } else if (format == "pdr-log") {
      pdr_driver::PdrParser parser;
      r = pdr_driver::readByteLog(input, parser, rate);
    } else {
      pdr_driver::WitmotionRanges ranges;
      ranges.accel_g = accel_range;
      ranges.gyro_dps = gyro_range;
      ranges.mag_tesla_per_lsb = mag_lsb;
      pdr_driver::WitmotionParser parser(ranges);
      r = pdr_driver::readByteLog(input, parser, rate);
    }
  }
  if (!r.ok) {
    std::cerr << "pdr_import: " << r.error << "\n";
    return 1;
  }
  const double first = r.samples.front().t + offset;
  if (first < 1e-9) {
    std::cerr << "pdr_import: " << input << ": the first sample's time " << first
              << " s is not a valid ROS time (must be > 0); pass --time-offset\n";
    return 1;
  }

  std::ostringstream info;
  info << "format=" << format << " source=" << input << " samples=" << r.samples.size()
       << " accel_only=" << (r.has_gyro ? "false" : "true")
       << " has_mag=" << (r.has_mag ? "true" : "false") << " gaps=" << r.gaps
       << " missing_samples=" << r.missing_samples << " time_offset=" << offset;
  if (r.rate > 0) info << " rate=" << r.rate;
  for (const auto& n : r.notes) info << "; " << n;

  try {
    rosbag::Bag bag(output, rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = info.str();
    bag.write("import/info", ros::Time(first), s);
    for (const auto& x : r.samples) {
      const ros::Time stamp(x.t + offset);
      sensor_msgs::Imu m;
      m.header.stamp = stamp;
      m.header.frame_id = frame_id;
      m.orientation_covariance[0] = -1.0;
      m.linear_acceleration.x = x.accel.x();
      m.linear_acceleration.y = x.accel.y();
      m.linear_acceleration.z = x.accel.z();
      if (x.has_gyro) {
        m.angular_velocity.x = x.gyro.x();
        m.angular_velocity.y = x.gyro.y();
        m.angular_velocity.z = x.gyro.z();
      } else {
        m.angular_velocity_covariance[0] = -1.0;  // no gyro (REP-145)
      }
      bag.write("imu/data_raw", stamp, m);
      if (x.has_mag) {
        sensor_msgs::MagneticField f;
        f.header = m.header;
        f.magnetic_field.x = x.mag.x();
        f.magnetic_field.y = x.mag.y();
        f.magnetic_field.z = x.mag.z();
        bag.write("imu/mag", stamp, f);
      }
    }
    bag.close();
  } catch (const std::exception& e) {
    std::cerr << "pdr_import: " << output << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << "pdr_import: wrote " << output << ": " << info.str() << "\n";
  return 0;
}
