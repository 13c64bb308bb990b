// Runs the pdr_import executable and reads the bag it wrote.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "datasets_test_util.h"
#include "pdr_driver/recording_formats.h"
#include "pdr_driver/witmotion.h"
#include "pdr_import_test_util.h"

using pdr_import_test::readBag;
using pdr_import_test::run;
using pdr_import_test::tempPath;
using pdr_import_test::ToolRun;

TEST(PdrImport, CsvStampsEqualTAndAccelOnlyFlagged) {
  const std::string in = tempPath(".csv"), out = tempPath(".bag");
  std::ofstream(in) << "t,ax,ay,az\n100.25,0.1,0.2,9.8\n100.5,0.1,0.2,9.7\n101.125,0,0,1\n";
  const ToolRun r = run("--format csv --accel-unit g " + in + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  std::vector<double> stamps;
  std::string info;
  for (const auto& m : rosbag::View(bag)) {
    if (auto imu = m.instantiate<sensor_msgs::Imu>()) {
      EXPECT_EQ(m.getTopic(), "imu/data_raw");
      EXPECT_EQ(m.getTime(), imu->header.stamp);
      EXPECT_EQ(imu->angular_velocity_covariance[0], -1.0);
      EXPECT_EQ(imu->orientation_covariance[0], -1.0);
      stamps.push_back(imu->header.stamp.toSec());
      if (stamps.size() == 3) {
        EXPECT_NEAR(imu->linear_acceleration.z, 9.80665, 1e-9);
      }
    } else if (auto s = m.instantiate<std_msgs::String>()) {
      EXPECT_EQ(m.getTopic(), "import/info");
      info = s->data;
    }
  }
  ASSERT_EQ(stamps.size(), 3u);
  EXPECT_DOUBLE_EQ(stamps[0], 100.25);
  EXPECT_DOUBLE_EQ(stamps[1], 100.5);
  EXPECT_DOUBLE_EQ(stamps[2], 101.125);
  EXPECT_NE(info.find("accel_only=true"), std::string::npos) << info;
  bag.close();
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(PdrImport, XsensWithGapsAndMag) {
  const std::string in = tempPath(".txt"), out = tempPath(".bag");
  std::ofstream(in)
      << "Acquisition frequency: 100 Hz\n"
         "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\n"
         "0.0\t8.2\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n"
         "1.0\t8.2\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n"
         "4.0\t8.2\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n";
  const ToolRun r = run("--format xsens --xsens-mag-field-ut 50 " + in + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  std::vector<double> stamps;
  int mags = 0;
  std::string info;
  for (const auto& m : rosbag::View(bag)) {
    if (auto imu = m.instantiate<sensor_msgs::Imu>()) stamps.push_back(imu->header.stamp.toSec());
    if (auto f = m.instantiate<sensor_msgs::MagneticField>()) {
      ++mags;
      EXPECT_NEAR(f->magnetic_field.z, -0.8 * 50e-6, 1e-12);
    }
    if (auto s = m.instantiate<std_msgs::String>()) info = s->data;
  }
  ASSERT_EQ(stamps.size(), 3u);
  EXPECT_EQ(mags, 3);
  EXPECT_NEAR(stamps[0], 1.00, 1e-9);  // default --time-offset 1 s for xsens
  EXPECT_NEAR(stamps[2], 1.04, 1e-9);  // the gap is kept
  EXPECT_NE(info.find("missing_samples=2"), std::string::npos) << info;
  EXPECT_NE(info.find("accel_only=false"), std::string::npos) << info;
  bag.close();
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(PdrImport, IndoorLocationTraceWithWaypoints) {
  const std::string in = tempPath(".txt"), out = tempPath(".bag"), wp = tempPath(".csv");
  std::ofstream(in) << "#\tSiteName:Mall\tFloorName:F1\n"
                       "1574572522291\tTYPE_WAYPOINT\t208.5\t216.25\n"
                       "1574572522400\tTYPE_ACCELEROMETER\t0.5\t-0.25\t9.75\t2\n"
                       "1574572522400\tTYPE_GYROSCOPE\t0.1\t0.2\t-0.3\t3\n"
                       "1574572522400\tTYPE_MAGNETIC_FIELD\t-31.0\t-5.0\t-24.0\t3\n"
                       "1574572522420\tTYPE_ACCELEROMETER\t1.5\t0.75\t8.75\t2\n"
                       "1574572522420\tTYPE_GYROSCOPE\t0.3\t0.4\t-0.1\t3\n"
                       "1574572522420\tTYPE_MAGNETIC_FIELD\t-33.0\t-7.0\t-22.0\t3\n"
                       "1574572522420\tTYPE_WIFI\tssid\tbssid\t-80\t2412\t1574572522000\n";
  const ToolRun r = run("--format indoor-location --waypoints-out " + wp + " " + in + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("TYPE_WIFI: 1 lines not imported"), std::string::npos) << r.output;
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  std::vector<double> stamps;
  int mags = 0;
  for (const auto& m : rosbag::View(bag)) {
    if (auto imu = m.instantiate<sensor_msgs::Imu>()) {
      stamps.push_back(imu->header.stamp.toSec());
      EXPECT_NE(imu->angular_velocity_covariance[0], -1.0);  // it has a gyro
    }
    if (auto f = m.instantiate<sensor_msgs::MagneticField>()) {
      if (++mags == 2) {
        EXPECT_NEAR(f->magnetic_field.y, -7e-6, 1e-15);
      }
    }
  }
  ASSERT_EQ(stamps.size(), 2u);
  EXPECT_EQ(mags, 2);
  EXPECT_NEAR(stamps[0], 1574572522.400, 1e-6);  // Unix stamps kept (time offset 0)
  bag.close();
  std::ifstream w(wp);
  std::string header, row;
  std::getline(w, header);
  std::getline(w, row);
  EXPECT_EQ(header, "t,x,y");
  EXPECT_EQ(row, "1574572522.291,208.5,216.25");
  // A time offset moves the waypoints with the samples' stamps (they share the trace's clock).
  ASSERT_EQ(
      run("--format indoor-location --time-offset 10 --waypoints-out " + wp + " " + in + " " + out)
          .status,
      0);
  std::ifstream shifted(wp);
  std::getline(shifted, header);
  std::getline(shifted, row);
  EXPECT_EQ(row, "1574572532.291,208.5,216.25");
  EXPECT_EQ(run("--format csv --waypoints-out " + wp + " " + in + " " + out).status, 2);
  for (const std::string& p : {in, out, wp}) std::remove(p.c_str());
}

// OUTPUT.bag and --waypoints-out in folders that are not there: "Error opening file" and
// "cannot write" (exit 1); the folders are created, as ./pdr offline --out DIR creates its own,
// and one that cannot be (under a file) is named.
TEST(PdrImport, TheOutputsFoldersAreCreated) {
  const std::string dir = tempPath("_folders"), in = dir + "/trace.txt";
  std::filesystem::create_directories(dir);
  std::ofstream(in) << "1574572522291\tTYPE_WAYPOINT\t208.5\t216.25\n"
                       "1574572522400\tTYPE_ACCELEROMETER\t0.5\t-0.25\t9.75\t2\n"
                       "1574572522420\tTYPE_ACCELEROMETER\t1.5\t0.75\t8.75\t2\n";
  const std::string bag = dir + "/new/bag/walk.bag", wp = dir + "/other/wp/waypoints.csv";
  const ToolRun r = run("--format indoor-location --waypoints-out " + wp + " " + in + " " + bag);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readBag(bag).imu.size(), 2u);
  std::ifstream w(wp);
  const std::string text((std::istreambuf_iterator<char>(w)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "t,x,y\n1574572522.291,208.5,216.25\n");
  std::ofstream(dir + "/file") << "x";
  const ToolRun refused = run("--format indoor-location " + in + " " + dir + "/file/walk.bag");
  EXPECT_EQ(refused.status, 1);
  EXPECT_EQ(refused.output,
            "pdr_import: " + dir + "/file: cannot create the folder (Not a directory)\n");
  std::filesystem::remove_all(dir);
}

// A GetSensorData logfile, recognised without --format: imu/data_raw, imu/mag, imu/pressure at
// the app's clock + the 1 s offset; its POSI positions, on the same clock, shifted with them.
TEST(PdrImport, IpinLogWithPressureAndWaypoints) {
  const std::string in = tempPath(".txt"), out = tempPath(".bag"), wp = tempPath(".csv");
  std::ofstream(in) << "% LogFile created by the 'GetSensorData' App for Android.\n%\n\n"
                       "ACCE;2.000;700.000;0.5;-0.25;9.75;3\n"
                       "GYRO;2.000;700.000;0.1;0.2;-0.3;3\n"
                       "MAGN;2.000;700.000;-31.0;-5.0;-24.0;3\n"
                       "PRES;2.003;700.002;1000.5;0\n"
                       "WIFI;2.004;8051.234;portal;00:0b:86:27:36:c1;2412;-71\n"
                       "POSI;2.010;1;40.41234567;-3.70123456;0;0\n"
                       "ACCE;2.022;700.020;1.5;0.75;8.75;3\n"
                       "GYRO;2.021;700.020;0.3;0.4;-0.1;3\n"
                       "MAGN;2.025;700.020;-33.0;-7.0;-22.0;3\n"
                       "POSI;2.015;2;40.41234567;-3.70123456;1;0\n";
  const ToolRun r = run("--waypoints-out " + wp + " " + in + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("recognised as a GetSensorData logfile"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("WIFI: 1 lines not imported"), std::string::npos) << r.output;
  const pdr_import_test::Bag b = readBag(out);
  ASSERT_EQ(b.imu.size(), 2u);
  ASSERT_EQ(b.mag.size(), 2u);
  ASSERT_EQ(b.pressure.size(), 1u);
  EXPECT_TRUE(b.stamps_are_bag_times);
  // Sensor clock 700 s, app 2 s: the samples at 2.00 and 2.02 s, + 1 s.
  EXPECT_NEAR(b.imu[0].header.stamp.toSec(), 3.000, 1e-6);
  EXPECT_NEAR(b.imu[1].header.stamp.toSec(), 3.020, 1e-6);
  EXPECT_NEAR(b.imu[1].angular_velocity.x, 0.3, 1e-12);
  EXPECT_NEAR(b.mag[1].magnetic_field.y, -7e-6, 1e-15);
  // One barometer reading: its own delivery sets its clock's offset, so it is at its app time.
  EXPECT_NEAR(b.pressure[0].header.stamp.toSec(), 3.003, 1e-6);
  EXPECT_NEAR(b.pressure[0].fluid_pressure, 100050.0, 1e-9);  // mbar -> Pa
  EXPECT_NE(b.info.find("format=ipin-log"), std::string::npos) << b.info;
  std::ifstream w(wp);
  std::string header, row1, row2;
  std::getline(w, header);
  std::getline(w, row1);
  std::getline(w, row2);
  EXPECT_EQ(header, "t,x,y");
  EXPECT_EQ(row1, "3.01,0,0");
  EXPECT_EQ(row2, "3.015,0,0");
  for (const std::string& p : {in, out, wp}) std::remove(p.c_str());
}

TEST(PdrImport, ErrorsAndExitCodes) {
  EXPECT_EQ(run("--help").status, 0);
  ToolRun r = run("--format csv only_one_arg");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("expected INPUT and OUTPUT.bag"), std::string::npos) << r.output;
  r = run("--format bvh a b");
  EXPECT_EQ(r.status, 2);
  r = run("--format csv --gyro-unit rpm a b");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--gyro-unit 'rpm'"), std::string::npos) << r.output;
  const std::string in = tempPath(".csv"), out = tempPath(".bag");
  std::ofstream(in) << "t,ax,ay,az\n1,0,0,9.8\n2,0,0\n";
  r = run("--format csv " + in + " " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(in + ":3: expected 4 fields"), std::string::npos) << r.output;
  std::remove(in.c_str());
  std::remove(out.c_str());
}

// An output naming a file that is read (the recording, its --gyro-file, by any path) is refused:
// the bag was written over the recording it came from.
TEST(PdrImport, AnOutputOverAnInputIsRefused) {
  const std::string in = tempPath(".csv"), gyro = tempPath(".csv"), out = tempPath(".bag");
  const std::string text = "t,ax,ay,az\n1,0,0,9.8\n1.01,0,0,9.8\n";
  std::ofstream(in) << text;
  std::ofstream(gyro) << "t,gx,gy,gz\n1,0,0,0\n1.01,0,0,0\n";
  ToolRun r = run("--format csv " + in + " " + in);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("OUTPUT.bag '" + in + "' would overwrite the input '" + in + "'"),
            std::string::npos)
      << r.output;
  const std::string dotted = "/tmp/./" + in.substr(5);  // the same file by another path
  r = run("--format csv --gyro-file " + gyro + " " + in + " " + dotted);
  EXPECT_EQ(r.status, 2) << r.output;
  r = run("--format csv --gyro-file " + gyro + " " + in + " " + gyro);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("would overwrite the input '" + gyro + "'"), std::string::npos)
      << r.output;
  r = run("--format indoor-location --waypoints-out " + in + " " + in + " " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--waypoints-out '" + in + "' would overwrite the input"),
            std::string::npos)
      << r.output;
  std::ifstream f(in);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), text);  // untouched
  r = run("--format csv --gyro-file " + gyro + " " + in + " " + out);   // a new file is fine
  EXPECT_EQ(r.status, 0) << r.output;
  for (const std::string& p : {in, gyro, out}) std::remove(p.c_str());
}

// --waypoints-out naming OUTPUT.bag (by another path) wrote the waypoints CSV over the bag, or the
// bag over them, with status 0: refused, naming both, before anything is written.
TEST(PdrImport, WaypointsOutOverTheBagIsRefused) {
  const std::string in = tempPath(".txt"), out = tempPath(".bag");
  std::ofstream(in) << "1574000000000\tTYPE_ACCELEROMETER\t0\t0\t9.8\t3\n"
                       "1574000000010\tTYPE_ACCELEROMETER\t0\t0\t9.8\t3\n"
                       "1574000000005\tTYPE_WAYPOINT\t1.5\t2.5\n";
  const std::string dotted = "/tmp/./" + out.substr(5);
  ToolRun r = run("--format indoor-location --waypoints-out " + dotted + " " + in + " " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(
      r.output.find("OUTPUT.bag '" + out + "' and --waypoints-out '" + dotted + "' are one file"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(std::ifstream(out).good());
  const std::string wp = tempPath(".csv");
  r = run("--format indoor-location --waypoints-out " + wp + " " + in + " " + out);
  EXPECT_EQ(r.status, 0) << r.output;
  for (const std::string& p : {in, out, wp}) std::remove(p.c_str());
}

// The first trial of the folder (sorted names): any trial of the format must import.
TEST(PdrImport, RealIpolTrial) {
  const std::string dir = pdr_driver_test::datasetsDir() + "/ipol-gait-dev";
  const std::string trial = pdr_driver_test::firstWithSuffix(dir, "_lb.txt");
  if (trial.empty()) {
    std::printf("[ SKIP ] pdr_import on a real trial: no <trial>_lb.txt in %s\n", dir.c_str());
    GTEST_SKIP() << "dataset absent: " << dir;
  }
  const std::string path = dir + "/" + trial + "_lb.txt";
  const std::string out = tempPath(".bag");
  const ToolRun r = run("--format xsens " + path + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  rosbag::Bag bag(out, rosbag::bagmode::Read);
  rosbag::View imu(bag, rosbag::TopicQuery("imu/data_raw"));
  const std::size_t n = imu.size();
  double last = 0.0;
  bool increasing = true;
  for (const auto& m : imu) {
    const double t = m.getTime().toSec();
    increasing = increasing && t > last;
    last = t;
  }
  std::printf("[ FIGURE ] pdr_import xsens %s_lb: %zu imu messages; %s", trial.c_str(), n,
              r.output.c_str());
  EXPECT_GT(n, 1000u);  // a 20 m walk at 100 Hz lasts more than 10 s
  EXPECT_TRUE(increasing);
  bag.close();
  std::remove(out.c_str());
}

// A phone export with the barometer in a file of its own (hPa): imu/pressure at the barometer's
// stamps, in Pa, with the IMU's frame_id; the count in import/info and on stdout.
TEST(PdrImport, CsvPressureFileToImuPressure) {
  const std::string acc = tempPath(".csv"), baro = tempPath(".csv"), out = tempPath(".bag");
  {
    std::ofstream a(acc), p(baro);
    a << "Time (s),ax,ay,az\n";
    for (int k = 0; k < 50; ++k) a << 10.0 + 0.02 * k << ",0,0,9.8\n";
    p << "Time (s),Pressure (hPa)\n10.013,1001.5\n10.513,1001.25\n11.013,1001\n";
  }
  const ToolRun r =
      run("--format csv --frame-id phone --column 't=Time (s)' "
          "--column 'p=Pressure (hPa)' --pressure-file " +
          baro + " " + acc + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pressures=3"), std::string::npos) << r.output;
  const pdr_import_test::Bag b = readBag(out);
  EXPECT_EQ(b.imu.size(), 50u);
  ASSERT_EQ(b.pressure.size(), 3u);
  EXPECT_EQ(b.topics.at("imu/pressure"), 3u);
  EXPECT_TRUE(b.stamps_are_bag_times);
  const double t[] = {10.013, 10.513, 11.013}, pa[] = {100150.0, 100125.0, 100100.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.pressure[k].header.stamp.toSec(), t[k], 1e-6) << k;
    EXPECT_NEAR(b.pressure[k].fluid_pressure, pa[k], 1e-9) << k;
    EXPECT_EQ(b.pressure[k].header.frame_id, "phone");
    EXPECT_EQ(b.pressure[k].variance, 0.0);  // unknown
  }
  EXPECT_NE(b.info.find("pressures=3"), std::string::npos) << b.info;
  EXPECT_NE(b.info.find("3 pressure readings"), std::string::npos) << b.info;
  // The same barometer read as Pa: an error naming the file, the line and the option; no bag.
  std::remove(out.c_str());
  const ToolRun bad =
      run("--format csv --column 't=Time (s)' --column 'p=Pressure (hPa)' "
          "--pressure-unit Pa --pressure-file " +
          baro + " " + acc + " " + out);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find(baro + ":2: p = 1001.5 read as Pa is 10.015 hPa"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("--pressure-unit"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::ifstream(out).good());
  const ToolRun unit = run("--format csv --pressure-unit atm " + acc + " " + out);
  EXPECT_EQ(unit.status, 2);
  EXPECT_NE(unit.output.find("--pressure-unit 'atm' unknown (Pa, hPa, kPa, mbar)"),
            std::string::npos)
      << unit.output;
  const ToolRun wrong_format =
      run("--format xsens --pressure-file " + baro + " " + acc + " " + out);
  EXPECT_EQ(wrong_format.status, 2);
  EXPECT_NE(wrong_format.output.find("--pressure-file applies to --format csv"), std::string::npos)
      << wrong_format.output;
  for (const std::string& f : {acc, baro, out}) std::remove(f.c_str());
}

// A WitMotion log with 0x56 frames: imu/pressure stamped as the imu/data_raw sample of its
// period (as imu_driver stamps it live).
TEST(PdrImport, WitmotionLogPressureStampedAsItsPeriod) {
  const std::string in = tempPath(".bin"), out = tempPath(".bag");
  {
    std::ofstream f(in, std::ios::binary);
    for (int i = 0; i < 20; ++i) {
      pdr_driver::ImuSample s;
      s.accel = {0, 0, 9.80665};
      s.has_gyro = true;
      const auto b = pdr_driver::encodeWitmotionSample(s, pdr_driver::WitmotionRanges{});
      f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
      const auto p = pdr_driver::encodeWitmotionPressure(99000 + 10 * i, 0);
      f.write(reinterpret_cast<const char*>(p.data()), static_cast<std::streamsize>(p.size()));
    }
  }
  const ToolRun r = run("--format witmotion-log --rate 50 " + in + " " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pressures=20"), std::string::npos) << r.output;
  const pdr_import_test::Bag b = readBag(out);
  ASSERT_EQ(b.imu.size(), 20u);
  ASSERT_EQ(b.pressure.size(), 20u);
  EXPECT_EQ(b.topics.at("imu/pressure"), 20u);
  EXPECT_TRUE(b.stamps_are_bag_times);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(b.pressure[i].header.stamp, b.imu[i].header.stamp) << i;
    EXPECT_NEAR(b.pressure[i].header.stamp.toSec(), 1.0 + i / 50.0, 1e-9) << i;  // offset 1 s
    EXPECT_EQ(b.pressure[i].fluid_pressure, 99000.0 + 10 * i) << i;
    EXPECT_EQ(b.pressure[i].header.frame_id, "imu_link");
  }
  for (const std::string& f : {in, out}) std::remove(f.c_str());
}

// The usage names the formats of the one table, each with a section of its own; an option of one
// format given for another is refused as the table says.
TEST(PdrImport, UsageAndOptionChecksFollowTheFormatTable) {
  const ToolRun help = run("--help");
  ASSERT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("--format " + pdr_driver::recordingFormatNames("|")),
            std::string::npos)
      << help.output;
  for (const pdr_driver::RecordingFormat& f : pdr_driver::recordingFormats())
    EXPECT_NE(help.output.find(std::string("\n  ") + f.name + ":"), std::string::npos) << f.name;
  const std::string in = tempPath(".csv"), out = tempPath(".bag");
  std::ofstream(in) << "t,ax,ay,az\n1,0,0,9.8\n2,0,0,9.8\n";
  ToolRun r = run("--rate 50 " + in + " " + out);  // a .csv: read as csv
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--rate applies to --format witmotion-log"), std::string::npos)
      << r.output;
  r = run("--format pdr-log --accel-range-g 8 " + in + " " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--accel-range-g applies to --format witmotion-log"), std::string::npos)
      << r.output;
  r = run("--format oxiod --uncalibrated " + in + " " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--uncalibrated applies to --format indoor-location"), std::string::npos)
      << r.output;
  r = run("--format bvh " + in + " " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--format 'bvh' unknown (" + pdr_driver::recordingFormatNames() + ")"),
            std::string::npos)
      << r.output;
  r = run(in + " " + out);  // recognised by its extension
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("format=csv"), std::string::npos) << r.output;
  // A WitMotion log without time frames and without --rate: the reader's error, and the option.
  const std::string log = tempPath(".bin");
  {
    std::ofstream f(log, std::ios::binary);
    pdr_driver::ImuSample s;
    s.accel = {0, 0, 9.80665};
    const auto b = pdr_driver::encodeWitmotionSample(s, pdr_driver::WitmotionRanges{});
    f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }
  r = run("--format witmotion-log " + log + " " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(log + ": the samples carry no device time (no 0x50 time frames); give "
                                "the module's output rate to place them: --rate HZ"),
            std::string::npos)
      << r.output;
  for (const std::string& f : {in, out, log}) std::remove(f.c_str());
}
