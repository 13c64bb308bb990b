// pdr_import: converts recordings (CSV, Sensor Logger and phyphox exports, Xsens MT text, Indoor
// Location Competition traces, OxIOD sequences, GetSensorData / IPIN logfiles, WitMotion / pdr raw
// byte logs) to a bag with
// imu/data_raw (sensor_msgs/Imu), imu/mag (sensor_msgs/MagneticField), imu/pressure
// (sensor_msgs/FluidPressure, at the barometer's own stamps) and import/info (std_msgs/String
// describing the import, e.g. accel_only=true).
#include <rosbag/bag.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "pdr_driver/command_line.h"
#include "pdr_driver/ipin_log.h"
#include "pdr_driver/output_folder.h"
#include "pdr_driver/oxiod.h"
#include "pdr_driver/recording_formats.h"
#include "pdr_driver/recording_options.h"

namespace {

const char* kUsage =
    "usage: pdr_import [--format FORMAT] INPUT OUTPUT.bag [options]\n"
    "  --format %FORMATS%\n"
    "  --format may be left out for a Sensor Logger or phyphox export, whose header says so,\n"
    "  a GetSensorData logfile (ipin-log, by its tagged lines) and a .csv file (csv); the\n"
    "  import notes name what recognised an export\n"
    "  csv:            header row naming t, ax ay az, optional gx gy gz, mx my mz, p (or\n"
    "                  other names, given with --column); fields may be quoted\n"
    "  sensor-logger:  the folder of a Sensor Logger (Kelvin Choi) zipped-CSV export, unzipped:\n"
    "                  TotalAcceleration.csv or Accelerometer.csv + Gravity.csv, Gyroscope.csv,\n"
    "                  Magnetometer.csv, Barometer.csv, Metadata.csv; stamps = its Unix time\n"
    "  phyphox:        a phyphox 'CSV (Comma, decimal point)' export: one file (Raw Data.csv of\n"
    "                  Acceleration with g) or the unzipped folder of a multi-sensor experiment\n"
    "                  (Accelerometer.csv, Gyroscope.csv, Magnetometer.csv, Pressure.csv);\n"
    "                  stamps = Time (s) since the experiment's start + --time-offset\n"
    "                  (neither reads a .zip: unzip it first)\n"
    "  xsens:          Xsens MT text export (PacketCounter, Acc_*, Gyr_*, Mag_*)\n"
    "  indoor-location: a Microsoft Indoor Location Competition 2.0 trace (path_data_files/*.txt:\n"
    "                  TYPE_ACCELEROMETER, TYPE_GYROSCOPE, TYPE_MAGNETIC_FIELD, TYPE_WAYPOINT)\n"
    "    --waypoints-out FILE.csv   write the surveyed waypoints (t,x,y; map frame, metres)\n"
    "  oxiod:          an Oxford Inertial Odometry Dataset sequence's syn/imuN.csv (iPhone\n"
    "                  CoreMotion, no header); stamps = row / 100 Hz + --time-offset\n"
    "    --waypoints-out FILE.csv   write the Vicon track of viN.csv beside it as waypoints\n"
    "                               (t,x,y; Vicon frame, metres; one a second)\n"
    "  ipin-log:       a GetSensorData logfile (IPIN competitions' smartphone logfiles): ACCE,\n"
    "                  GYRO, MAGN, PRES (imu/pressure) lines; stamps = each sensor's\n"
    "                  SensorTimestamp on the app's clock (s since the recording's start)\n"
    "                  + --time-offset\n"
    "    --waypoints-out FILE.csv   write its POSI positions (t,x,y; metres east, north of\n"
    "                               the first POSI)\n"
    "  witmotion-log:  raw bytes of a WitMotion stream (0x56 frames: imu/pressure)\n"
    "  pdr-log:        raw bytes of a pdr-protocol stream (device timestamps)\n"
    "  CSV options (csv):\n"
    "%CSV%"
    "  format options:\n"
    "%FORMAT_OPTIONS%"
    "  common:\n"
    "    --frame-id ID              header frame_id (default imu_link)\n"
    "    --time-offset S            added to every stamp [s] (default 0 for csv,\n"
    "                               sensor-logger and indoor-location: stamps equal t; 1 for\n"
    "                               the others, whose time starts at 0; oxiod's waypoints get\n"
    "                               it too)\n"
    "The folders of OUTPUT.bag and --waypoints-out are created when they are not there.\n"
    "Exit status: 0 done, 1 input error (file:line: reason), 2 bad arguments.\n";

void fill(std::string& text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
}

}  // namespace

int main(int argc, char** argv) {
  std::string usage = kUsage;
  fill(usage, "%FORMATS%", pdr_driver::recordingFormatNames("|"));
  fill(usage, "%CSV%", pdr_driver::kCsvOptionsHelp);
  fill(usage, "%FORMAT_OPTIONS%", pdr_driver::kRecordingOptionsHelp);
  pdr_driver::CommandLine cli("pdr_import", argc, argv, usage);
  cli.repeatable({"--column"});
  std::string format, frame_id = "imu_link";
  std::vector<std::string> pos;
  pdr_driver::RecordingCommandLine reading;
  std::string waypoints_out;
  while (cli.next()) {
    if (cli.is("--format")) {
      format = cli.value();
    } else if (cli.is("--waypoints-out")) {
      waypoints_out = cli.value();
    } else if (cli.is("--frame-id")) {
      frame_id = cli.value();
    } else if (reading.take(cli)) {
      continue;  // a format's option, checked against the format below
    } else if (!cli.isOption()) {
      pos.push_back(cli.arg());
    } else {
      cli.unknown();
    }
  }
  if (pos.size() != 2) cli.fail("expected INPUT and OUTPUT.bag");
  const std::string input = pos[0], output = pos[1];
  std::string recognised;  // what identified the format when --format was left out
  if (format.empty()) format = pdr_driver::recogniseRecordingFormat(input, &recognised);
  if (format.empty() || format == "bag")
    cli.fail("--format is required (" + input +
             " is not a .csv, nor recognised as a Sensor Logger or phyphox export or a "
             "GetSensorData logfile; a .zip must be unzipped first)");
  const pdr_driver::RecordingFormat* known = pdr_driver::findRecordingFormat(format);
  if (known == nullptr)
    cli.fail("--format '" + format + "' unknown (" + pdr_driver::recordingFormatNames() + ")");
  reading.check(format, cli);
  if (!waypoints_out.empty()) {
    const std::string mismatch =
        pdr_driver::optionMismatch(format, pdr_driver::kWaypointsOption, "--waypoints-out");
    if (!mismatch.empty()) cli.fail(mismatch);
  }
  const double offset = reading.timeOffset(known->own_clock ? 0.0 : 1.0);
  // The files read; an output written over one would destroy the recording.
  const pdr_driver::CsvImportOptions& csv = reading.options().csv;
  std::vector<std::string> inputs = {input, csv.gyro_file, csv.mag_file, csv.pressure_file};
  if (format == pdr_driver::kOxiodFormat) inputs.push_back(pdr_driver::oxiodViconPath(input));
  cli.refuseOverwriting("OUTPUT.bag", output, inputs);
  if (!waypoints_out.empty()) cli.refuseOverwriting("--waypoints-out", waypoints_out, inputs);
  cli.refuseSameFile({{"OUTPUT.bag", output}, {"--waypoints-out", waypoints_out}});

  std::vector<pdr_driver::Waypoint> waypoints;
  pdr_driver::RecordingReadOptions read_options = reading.options();
  if (!waypoints_out.empty()) read_options.waypoints = &waypoints;
  pdr_driver::ReadResult r = pdr_driver::readRecording(format, input, read_options);
  if (r.ok && !recognised.empty()) r.notes.insert(r.notes.begin(), recognised);
  // The folders of the outputs, created when they are not there.
  std::string folder_error;
  for (const std::string& file : {output, waypoints_out}) {
    if (r.ok && !pdr_driver::createParentFolder(file, &folder_error)) {
      std::cerr << "pdr_import: " << folder_error << "\n";
      return 1;
    }
  }
  if (r.ok && !waypoints_out.empty()) {
    std::ofstream w(waypoints_out);
    w.precision(15);
    w << "t,x,y\n";
    // The waypoints are on the samples' clock (a trace's TYPE_WAYPOINT, OxIOD's track, a
    // logfile's POSI), so they move with the stamps: steps found in the bag meet them.
    for (const auto& p : waypoints) w << p.t + offset << "," << p.x << "," << p.y << "\n";
    w.close();  // flushes: a full disk shows here
    if (!w) {
      std::cerr << "pdr_import: " << waypoints_out << ": cannot write\n";
      return 1;
    }
    r.notes.push_back(std::to_string(waypoints.size()) + " waypoints written to " + waypoints_out);
  }
  if (!r.ok) {
    std::cerr << "pdr_import: " << pdr_driver::RecordingCommandLine::errorOf(r, format) << "\n";
    return 1;
  }
  const double first = r.samples.front().t + offset;
  const bool pressure_first = !r.pressures.empty() && r.pressures.front().t < r.samples.front().t;
  const double earliest = pressure_first ? r.pressures.front().t + offset : first;
  if (earliest < 1e-9) {
    std::cerr << "pdr_import: "
              << (pressure_first && !read_options.csv.pressure_file.empty()
                      ? read_options.csv.pressure_file
                      : input)
              << ": the first " << (pressure_first ? "pressure reading" : "sample") << "'s time "
              << earliest << " s is not a valid ROS time (must be > 0); pass --time-offset\n";
    return 1;
  }

  std::ostringstream info;
  info << "format=" << format << " source=" << input << " samples=" << r.samples.size()
       << " accel_only=" << (r.has_gyro ? "false" : "true")
       << " has_mag=" << (r.has_mag ? "true" : "false") << " pressures=" << r.pressures.size()
       << " gaps=" << r.gaps << " missing_samples=" << r.missing_samples
       << " time_offset=" << offset;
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
    for (const auto& p : r.pressures) {
      sensor_msgs::FluidPressure m;
      m.header.stamp = ros::Time(p.t + offset);
      m.header.frame_id = frame_id;
      m.fluid_pressure = p.pressure;
      m.variance = 0.0;  // unknown (the recording does not say)
      bag.write("imu/pressure", m.header.stamp, m);
    }
    bag.close();
  } catch (const std::exception& e) {
    std::cerr << "pdr_import: " << output << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << "pdr_import: wrote " << output << ": " << info.str() << "\n";
  return 0;
}
