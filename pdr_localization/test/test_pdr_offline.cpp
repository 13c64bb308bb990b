// Runs the pdr_offline executable on synthetic CSV and bag walks and checks its outputs and its
// argument errors (moved here from pdr_fusion with the runner).
#include <geometry_msgs/Vector3Stamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pdr_driver/recording_formats.h"
#include "pdr_driver/ros/testing/damaged_bag.h"
#include "pdr_driver/witmotion.h"
#include "pdr_fusion/sensor_error_model.h"
// The synthetic walks of pdr_fusion's tests (the runner's tests came from there).
#include "../../pdr_fusion/test/synthetic_walk.h"
#include "csv_outputs.h"

namespace {

using pdr_localization::testing::lines;
using pdr_localization::testing::table;

int run(const std::string& args) {
  const std::string cmd = std::string(PDR_OFFLINE_EXE) + " " + args + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// As run, with what the tool wrote on stderr in *err.
int runCapturingErrors(const std::string& args, std::string* err) {
  const std::string path = ::testing::TempDir() + "pdr_offline_stderr.txt";
  const std::string cmd = std::string(PDR_OFFLINE_EXE) + " " + args + " 2>" + path;
  const int status = std::system(cmd.c_str());
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  *err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// v in scientific notation with `digits` decimals ("9.810000000E+00"): one text for the files
// that must read back as the same numbers.
std::string scientific(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*E", digits, v);
  return b;
}

// The straight walk of the format tests, the sensor level on the walker (body axes = walker
// axes); *expected its steps.
std::vector<pdr_fusion::ImuSample> levelWalk(int* expected) {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();
  return pdr_fusion::test::makeWalk(s, expected);
}

void writeCsv(const std::vector<pdr_fusion::ImuSample>& samples, const std::string& csv,
              int digits = 12) {
  std::ofstream out(csv);
  out.precision(digits);
  out << "t,ax,ay,az,gx,gy,gz\n";
  for (const auto& x : samples) {
    out << x.t << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
        << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << '\n';
  }
}

TEST(PdrOffline, CsvWalkGivesStepsAndDeadReckonedPoses) {
  pdr_fusion::test::WalkSpec s;
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(s, &expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_test";
  const std::string csv = ::testing::TempDir() + "walk.csv";
  writeCsv(samples, csv);
  const Eigen::Vector3d fwd = s.mount.conjugate() * Eigen::Vector3d::UnitX();
  std::ostringstream axis;
  axis << fwd.x() << ',' << fwd.y() << ',' << fwd.z();
  ASSERT_EQ(run("--input " + csv + " --format csv --out " + dir +
                " --step-model height --walker-height 1.8 --forward-axis " + axis.str()),
            0);
  const auto steps = lines(dir + "/steps.csv");
  const auto poses = lines(dir + "/poses.csv");
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0], "t,length,frequency,strength,heading,vertical_p2p");
  EXPECT_EQ(poses[0], "t,x,y,yaw,var_x,var_y,var_yaw,floor");
  EXPECT_NEAR(static_cast<int>(steps.size()) - 1, expected, 1);
  EXPECT_EQ(poses.size(), steps.size() + 1);  // + the start pose
  // Straight walk along x at 1.8 Hz; pdr_fuzzy's height model (its README): L = 0.415 h
  // (f / 1.85 Hz)^0.72 for h = 1.8 m. The last pose is n such steps east.
  const double step = 0.415 * 1.8 * std::pow(1.8 / 1.85, 0.72);
  double t, x, y, yaw, vx, vy, vyaw;
  char c;
  std::istringstream last(poses.back());
  last >> t >> c >> x >> c >> y >> c >> yaw >> c >> vx >> c >> vy >> c >> vyaw;
  const double n = static_cast<double>(steps.size() - 1);
  EXPECT_NEAR(x, n * step, 0.03 * n * step);
  EXPECT_NEAR(y, 0.0, 0.05 * x);
  EXPECT_GT(vx, 0.0);
}

// A recording stamped in Unix time (phone exports, the site-1 traces: 1.6e9 s) keeps its stamps to
// the microsecond in steps.csv and poses.csv: the same walk stamped from 0 and from 1.6e9 s + 1 ms
// gives the same step times less the offset (12 significant digits wrote them to 10 ms).
TEST(PdrOffline, UnixStampsKeepTheirMicroseconds) {
  pdr_fusion::test::WalkSpec s;
  int expected = 0;
  auto samples = pdr_fusion::test::makeWalk(s, &expected);
  const Eigen::Vector3d fwd = s.mount.conjugate() * Eigen::Vector3d::UnitX();
  std::ostringstream axis;
  axis << fwd.x() << ',' << fwd.y() << ',' << fwd.z();
  const double offset = 1.6e9 + 0.001;
  std::vector<std::vector<double>> t_steps;
  for (double shift : {0.0, offset}) {
    auto shifted = samples;
    for (auto& x : shifted) x.t += shift;
    const std::string csv = ::testing::TempDir() + "unix_walk.csv";
    writeCsv(shifted, csv, 17);
    const std::string dir = ::testing::TempDir() + "pdr_offline_unix";
    ASSERT_EQ(run("--input " + csv + " --format csv --out " + dir + " --forward-axis " +
                  axis.str() + " --no-bag"),
              0);
    const auto steps = table(dir + "/steps.csv");
    std::vector<double> t;
    for (const auto& row : steps) t.push_back(row[0] - shift);
    t_steps.push_back(t);
    const auto poses = table(dir + "/poses.csv");
    ASSERT_GE(poses.size(), 1u);
    EXPECT_NEAR(poses[0][0] - shift, samples.front().t, 2e-6) << "the start's stamp";
  }
  ASSERT_EQ(t_steps[0].size(), t_steps[1].size());
  ASSERT_FALSE(t_steps[0].empty());
  for (std::size_t k = 0; k < t_steps[0].size(); ++k)
    EXPECT_NEAR(t_steps[1][k], t_steps[0][k], 2e-6) << "step " << k;
}

// --forward-axis auto: the axis from a first pass over the walk. The synthetic walk with its
// forward oscillation a quarter period ahead of the vertical one is an inverted pendulum
// (fastest where lowest): the walk east is found east. In phase (the default walk) the motion
// has no pendulum sign: exit 1, saying so. A wrong axis given is warned about.
TEST(PdrOffline, ForwardAxisAutoFromTheWalk) {
  pdr_fusion::test::WalkSpec s;
  s.walk = 30.0;
  s.forward_phase = M_PI / 2.0;
  const std::string csv = ::testing::TempDir() + "pendulum_walk.csv";
  writeCsv(pdr_fusion::test::makeWalk(s), csv);
  const std::string dir = ::testing::TempDir() + "pdr_offline_auto";
  const std::string common = " --format csv --step-model height --walker-height 1.8 --out ";
  std::string err;
  ASSERT_EQ(runCapturingErrors("--input " + csv + common + dir + " --forward-axis auto", &err), 0)
      << err;
  EXPECT_NE(err.find("--forward-axis auto: "), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  const auto poses = table(dir + "/poses.csv");
  ASSERT_GE(poses.size(), 20u);
  EXPECT_GT(poses.back()[1], 10.0);                              // east
  EXPECT_LT(std::abs(poses.back()[2]), 0.05 * poses.back()[1]);  // within 3 degrees
  // The body's lateral axis given instead: a warning naming the angle (90 degrees).
  const Eigen::Vector3d lateral = s.mount.conjugate() * Eigen::Vector3d::UnitY();
  std::ostringstream axis;
  axis << lateral.x() << ',' << lateral.y() << ',' << lateral.z();
  ASSERT_EQ(
      runCapturingErrors("--input " + csv + common + dir + " --forward-axis " + axis.str(), &err),
      0);
  EXPECT_NE(err.find("is 90 deg from the axis the walk shows"), std::string::npos) << err;
  // In phase: refused.
  const std::string flat = ::testing::TempDir() + "in_phase_walk.csv";
  pdr_fusion::test::WalkSpec in_phase;
  in_phase.walk = 30.0;
  writeCsv(pdr_fusion::test::makeWalk(in_phase), flat);
  EXPECT_EQ(runCapturingErrors("--input " + flat + common + dir + " --forward-axis auto", &err), 1);
  EXPECT_NE(err.find("the walk does not determine the forward axis"), std::string::npos) << err;
  EXPECT_EQ(runCapturingErrors("--input " + flat + common + dir + " --forward-axis up", &err), 2);
  EXPECT_NE(err.find("--forward-axis"), std::string::npos) << err;
}

// --forward-axis auto reads the input twice (the axis, then the run): what the reader says about
// it (a column ignored, no gyro) came out twice. Said once, by the first pass (where a walk that
// does not determine the axis stops).
TEST(PdrOffline, ForwardAxisAutoSaysWhatTheInputHoldsOnce) {
  pdr_fusion::test::WalkSpec s;
  s.walk = 30.0;
  s.forward_phase = M_PI / 2.0;
  const std::string tmp = ::testing::TempDir();
  const std::string plain = tmp + "pendulum_walk_plain.csv", csv = tmp + "pendulum_walk_zz.csv";
  writeCsv(pdr_fusion::test::makeWalk(s), plain);
  {
    std::ofstream out(csv);
    const auto rows = lines(plain);
    for (std::size_t k = 0; k < rows.size(); ++k) out << rows[k] << (k == 0 ? ",zz\n" : ",1\n");
  }
  const std::string args = " --format csv --step-model height --walker-height 1.8 --out " + tmp +
                           "pdr_offline_auto_once --forward-axis auto";
  std::string err;
  ASSERT_EQ(runCapturingErrors("--input " + csv + args, &err), 0) << err;
  const std::string note = "column 'zz' ignored";
  const std::size_t first = err.find(note);
  ASSERT_NE(first, std::string::npos) << err;
  EXPECT_EQ(err.find(note, first + 1), std::string::npos) << "said twice:\n" << err;
  EXPECT_LT(first, err.find("--forward-axis auto: ")) << err;  // by the first pass
  std::remove(plain.c_str());
  std::remove(csv.c_str());
}

// --mag-hard-iron walk's first pass says what the input holds, and the run does not say it
// again; with --mag-offset there is no first pass, and the run says it.
TEST(PdrOffline, HardIronSaysWhatTheInputHoldsOnce) {
  int expected = 0;
  const std::vector<pdr_fusion::ImuSample> walk = levelWalk(&expected);
  const std::string tmp = ::testing::TempDir();
  const std::string csv = tmp + "hard_iron_walk_zz.csv";
  {
    std::ofstream out(csv);
    out.precision(12);
    out << "t,ax,ay,az,gx,gy,gz,mx,my,mz,zz\n";
    for (const auto& x : walk)
      out << x.t << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
          << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << ",20,0,-40,1\n";
  }
  const std::string note = "column 'zz' ignored";
  for (const std::string option : {" --mag-hard-iron walk", " --mag-offset 1,2,3"}) {
    std::string err;
    ASSERT_EQ(runCapturingErrors("--input " + csv + " --magnetometer --out " + tmp +
                                     "pdr_offline_hard_iron_once" + option,
                                 &err),
              0)
        << err;
    const std::size_t first = err.find(note);
    ASSERT_NE(first, std::string::npos) << option << ":\n" << err;
    EXPECT_EQ(err.find(note, first + 1), std::string::npos) << option << " said twice:\n" << err;
  }
  std::remove(csv.c_str());
}

TEST(PdrOffline, BagWalkGivesTheSameSteps) {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();  // level, x forward: the waist default
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(s, &expected);
  const std::string bag_path = ::testing::TempDir() + "walk.bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (const auto& x : samples) {
      sensor_msgs::Imu m;
      m.header.stamp = ros::Time(500.0 + x.t);
      m.orientation_covariance[0] = -1.0;
      m.linear_acceleration.x = x.accel.x();
      m.linear_acceleration.y = x.accel.y();
      m.linear_acceleration.z = x.accel.z();
      m.angular_velocity.x = x.gyro->x();
      m.angular_velocity.y = x.gyro->y();
      m.angular_velocity.z = x.gyro->z();
      bag.write("imu/data_raw", m.header.stamp, m);
    }
  }
  const std::string dir = ::testing::TempDir() + "pdr_offline_bag";
  ASSERT_EQ(run("--input " + bag_path + " --format bag --out " + dir), 0);
  const auto steps = lines(dir + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(steps.size()) - 1, expected, 1);
  // t in the bag's own time base.
  ASSERT_GE(steps.size(), 2u);
  EXPECT_GT(std::stod(steps[1]), 500.0 + s.stand);
  EXPECT_LT(std::stod(steps.back()), 500.0 + s.stand + s.walk + 0.5);
}

// A damaged bag: a message whose bytes do not read as the type its connection names (here a
// std_msgs/String written under sensor_msgs/Imu's connection header) stopped the run with
// roscpp's bare "Buffer Overrun". The error names the bag, the topic and the message's time.
TEST(PdrOffline, AMessageThatDoesNotReadAsItsTypeNamesTheBag) {
  const std::string bag_path = ::testing::TempDir() + "damaged.bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(10.0);
    bag.write("imu/data_raw", m.header.stamp, m);
    auto header = boost::make_shared<ros::M_string>();
    (*header)["type"] = ros::message_traits::datatype<sensor_msgs::Imu>();
    (*header)["md5sum"] = ros::message_traits::md5sum<sensor_msgs::Imu>();
    (*header)["message_definition"] = ros::message_traits::definition<sensor_msgs::Imu>();
    (*header)["callerid"] = "/damage";
    std_msgs::String text;
    text.data = "x";
    bag.write("imu/data_raw", ros::Time(10.5), text, header);
  }
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + bag_path + " --out " + ::testing::TempDir() +
                                   "pdr_offline_damaged --no-bag",
                               &err),
            1);
  EXPECT_NE(err.find(bag_path + ": the message on imu/data_raw at 10.500000000 s does not read "
                                "as its type sensor_msgs/Imu (Buffer Overrun): is the bag "
                                "damaged? (the last good message: imu/data_raw at 10.000000000 s)"),
            std::string::npos)
      << err;
  std::remove(bag_path.c_str());
}

// A bag damaged on disk: one message's bytes overwritten (a string length that runs past the
// message), then the bag cut short. Each is named: the bag, the topic, the last good message.
TEST(PdrOffline, ADamagedOrCutBagNamesTheBagTheTopicAndTheLastGoodMessage) {
  const std::string bag_path = ::testing::TempDir() + "damaged_on_disk.bag";
  pdr_driver::testing::writeImuBag(bag_path, 300, 20.0, 0.01, 200);
  const std::uintmax_t size = std::filesystem::file_size(bag_path);
  pdr_driver::testing::damageMessageWithText(bag_path);
  const std::string out = " --out " + ::testing::TempDir() + "pdr_offline_damaged_on_disk --no-bag";
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + bag_path + out, &err), 1);
  EXPECT_NE(err.find(bag_path + ": the message on imu/data_raw at 22.000000000 s does not read "
                                "as its type sensor_msgs/Imu (Buffer Overrun): is the bag "
                                "damaged? (the last good message: imu/data_raw at 21.990000000 s)"),
            std::string::npos)
      << err;
  std::filesystem::resize_file(bag_path, size - 100);
  EXPECT_EQ(runCapturingErrors("--input " + bag_path + out, &err), 1);
  EXPECT_NE(err.find(bag_path + ": cannot read the bag (before the first message): "),
            std::string::npos)
      << err;
  std::remove(bag_path.c_str());
}

// The same walk as a CSV and as an Indoor Location Competition trace (Unix milliseconds, one
// line per sensor, other kinds between) gives the same steps, byte for byte.
TEST(PdrOffline, IndoorLocationTraceGivesTheCsvsSteps) {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(s, &expected);
  const std::string csv = ::testing::TempDir() + "walk_unix.csv";
  const std::string txt = ::testing::TempDir() + "walk_trace.txt";
  {
    std::ofstream c(csv), t(txt);
    c.precision(12);
    t.precision(12);
    c << "t,ax,ay,az,gx,gy,gz\n";
    t << "#\tstartTime:1574572522000\n#\tSiteName:test\tFloorName:F1\n";
    for (const auto& x : samples) {
      const long long ms = 1574572522000LL + std::llround(x.t * 1000.0);
      char stamp[32];
      std::snprintf(stamp, sizeof stamp, "%lld.%03lld", ms / 1000, ms % 1000);
      c << stamp << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
        << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << '\n';
      t << ms << "\tTYPE_ACCELEROMETER\t" << x.accel.x() << '\t' << x.accel.y() << '\t'
        << x.accel.z() << "\t3\n"
        << ms << "\tTYPE_GYROSCOPE\t" << x.gyro->x() << '\t' << x.gyro->y() << '\t' << x.gyro->z()
        << "\t3\n"
        << ms << "\tTYPE_WIFI\tssid\t0a:1b:2c:3d:4e:5f\t-70\t2412\t" << ms << '\n';
    }
  }
  const std::string a = ::testing::TempDir() + "pdr_offline_unix_csv";
  const std::string b = ::testing::TempDir() + "pdr_offline_trace";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  ASSERT_EQ(run("--input " + txt + " --format indoor-location --out " + b + " --no-bag"), 0);
  const auto steps_csv = lines(a + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(steps_csv.size()) - 1, expected, 1);
  EXPECT_EQ(lines(b + "/steps.csv"), steps_csv);
  EXPECT_EQ(lines(b + "/poses.csv"), lines(a + "/poses.csv"));
  EXPECT_EQ(run("--input " + txt + " --format trace --out " + b), 2);
}

TEST(PdrOffline, BadArgumentsExitWithTwo) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run("--format csv"), 2);
  EXPECT_EQ(run("--input a.csv --format xml --out /tmp/x"), 2);
  EXPECT_EQ(run("--input a.csv --out /tmp/x --walker-height 7"), 2);
  EXPECT_EQ(run("--input a.csv --out /tmp/x --placement pocket"), 2);
  EXPECT_EQ(run("--input /nonexistent.csv --out " + ::testing::TempDir() + "x"), 1);
}

}  // namespace

// Heading [rad] of the last step in a steps.csv (column 5).
double lastHeading(const std::string& path) {
  const auto l = lines(path);
  std::istringstream in(l.back());
  std::string field;
  for (int i = 0; i < 5; ++i) std::getline(in, field, ',');
  return std::stod(field);
}

// The calibration file is the one pdr_calibrate writes (accelerometer: / gyroscope: sections,
// see CALIBRATION.md): a walk with a 90 degree left turn, recorded by a gyro whose z scale is
// 1.2, turns by 90 degrees with the file applied and by about 108 without.
TEST(PdrOffline, AppliesTheCalibrateToolsYaml) {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();
  s.turn_start = 8.0;
  s.turn_angle = M_PI / 2.0;
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(s, &expected);
  pdr_fusion::SensorErrorModel accel, gyro;
  accel.scale = {0.9968, 0.9991, 1.0025};
  accel.bias = {0.0506, 0.0006, 0.0019};
  accel.nonorthogonality = {-0.0207, 0.0004, -0.0505};
  gyro.scale = {1.0139, 0.9704, 1.2};
  gyro.nonorthogonality = {-0.0050, 0.0007, 0.0054};
  const std::string csv = ::testing::TempDir() + "raw_walk.csv";
  {
    std::ofstream out(csv);
    out.precision(12);
    out << "t,ax,ay,az,gx,gy,gz\n";
    for (const auto& x : samples) {
      const Eigen::Vector3d a = accel.distort(x.accel), g = gyro.distort(*x.gyro);
      out << x.t << ',' << a.x() << ',' << a.y() << ',' << a.z() << ',' << g.x() << ',' << g.y()
          << ',' << g.z() << '\n';
    }
  }
  auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream o;
    o.precision(10);
    o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return o.str();
  };
  const std::string yaml = ::testing::TempDir() + "calib.yaml";
  std::ofstream(yaml) << "accelerometer:\n  scale: " << vec(accel.scale)
                      << "\n  bias: " << vec(accel.bias)
                      << "\n  nonorthogonality: " << vec(accel.nonorthogonality)
                      << "\ngyroscope:\n  scale: " << vec(gyro.scale)
                      << "\n  bias: " << vec(gyro.bias)
                      << "\n  nonorthogonality: " << vec(gyro.nonorthogonality) << "\n";
  const std::string dir = ::testing::TempDir() + "pdr_offline_calibrated";
  ASSERT_EQ(run("--input " + csv + " --format csv --out " + dir + " --calibration " + yaml), 0);
  EXPECT_NEAR(static_cast<int>(lines(dir + "/steps.csv").size()) - 1, expected, 1);
  EXPECT_NEAR(lastHeading(dir + "/steps.csv"), M_PI / 2.0, 3.0 * M_PI / 180.0);
  const std::string raw_dir = ::testing::TempDir() + "pdr_offline_uncalibrated";
  ASSERT_EQ(run("--input " + csv + " --format csv --out " + raw_dir), 0);
  EXPECT_NEAR(lastHeading(raw_dir + "/steps.csv"), 1.2 * M_PI / 2.0, 3.0 * M_PI / 180.0);

  // A file in another layout is refused, naming it; a malformed field is refused too. Both are
  // bad input files (exit 1, as a bad --map), not bad arguments (2).
  std::string err;
  const std::string old_layout = ::testing::TempDir() + "old_calib.yaml";
  std::ofstream(old_layout) << "accel:\n  scale: [1, 1, 1]\n";
  EXPECT_EQ(
      runCapturingErrors(
          "--input " + csv + " --format csv --out " + dir + " --calibration " + old_layout, &err),
      1);
  EXPECT_NE(err.find("--calibration: " + old_layout + ": neither"), std::string::npos) << err;
  const std::string broken = ::testing::TempDir() + "broken_calib.yaml";
  std::ofstream(broken) << "accelerometer:\n  scale: [1, 1]\n";
  EXPECT_EQ(runCapturingErrors(
                "--input " + csv + " --format csv --out " + dir + " --calibration " + broken, &err),
            1);
  EXPECT_NE(err.find(broken + ": accelerometer.scale: expected a list of 3 numbers"),
            std::string::npos)
      << err;
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --format csv --out " + dir +
                                   " --calibration /nonexistent/calib.yaml",
                               &err),
            1);
  EXPECT_NE(err.find("/nonexistent/calib.yaml: cannot open"), std::string::npos) << err;
}

namespace {

std::vector<double> lastRow(const std::string& path) {
  const auto l = lines(path);
  std::vector<double> v;
  std::istringstream in(l.back());
  std::string f;
  while (std::getline(in, f, ',')) v.push_back(std::stod(f));
  return v;
}

// A level waist walk east for 10 s (18 steps of about 0.73 m), as CSV.
std::string corridorWalkCsv(int* expected) {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();
  s.walk = 10.0;
  const auto samples = pdr_fusion::test::makeWalk(s, expected);
  const std::string csv = ::testing::TempDir() + "corridor_walk.csv";
  std::ofstream out(csv);
  out.precision(12);
  out << "t,ax,ay,az,gx,gy,gz\n";
  for (const auto& x : samples) {
    out << x.t + 100.0 << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
        << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << '\n';
  }
  return csv;
}

const std::string kCorridor = std::string(PDR_LOCALIZATION_TEST_DIR) + "/data/corridor.yaml";

// The 20 x 4 m corridor (free for y in [1, 3], closed at x = 0 and x = 20): with the start pose
// the filter follows the walk east; the outputs for rviz are all there.
TEST(PdrOffline, MapRunWritesFilterPosesBagAndPlot) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_map";
  ASSERT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor +
                " --initial-pose 2,2,0 --particles 1000 --seed 3 --step-model height"
                " --walker-height 1.8"),
            0);
  const auto steps = lines(dir + "/steps.csv");
  const auto poses = lines(dir + "/poses.csv");
  const int n = static_cast<int>(steps.size()) - 1;
  EXPECT_NEAR(n, expected, 1);
  ASSERT_EQ(poses.size(), steps.size() + 1);
  const auto fin = lastRow(dir + "/poses.csv");
  const double step = 0.415 * 1.8 * std::pow(1.8 / 1.85, 0.72);
  EXPECT_NEAR(fin[1], 2.0 + n * step, 0.05 * n * step);
  EXPECT_GT(fin[2], 1.0);
  EXPECT_LT(fin[2], 3.0);
  EXPECT_GT(fin[4], 0.0);  // a covariance from the particles

  rosbag::Bag bag(dir + "/result.bag", rosbag::bagmode::Read);
  std::map<std::string, int> count;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) ++count[m.getTopic()];
  EXPECT_EQ(count["map"], 1);
  EXPECT_GT(count["imu/data_raw"], 1000);
  // imu/data for every sample after the attitude's initialisation (0.5 s of still samples).
  EXPECT_GT(count["imu/data"], count["imu/data_raw"] - 100);
  EXPECT_LE(count["imu/data"], count["imu/data_raw"]);
  EXPECT_EQ(count["pdr/steps"], n);
  EXPECT_EQ(count["pdr/pose"], n);
  EXPECT_EQ(count["particlecloud"], n);
  EXPECT_EQ(count["/tf"], n);
  EXPECT_GE(count["pdr/path"], 1);
  std::ifstream png(dir + "/trajectory.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// Start 2 m from the corridor's closed west end with the heading unknown: the particles heading
// west, north or south meet a wall within 3 steps, those heading east survive: the estimate ends
// east of the start by about the distance walked.
TEST(PdrOffline, UnknownStartHeadingResolvedByTheWalls) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_unknown_heading";
  ASSERT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor +
                " --initial-pose 2,2 --particles 3000 --seed 5 --step-model height"
                " --walker-height 1.8 --no-bag"),
            0);
  const auto fin = lastRow(dir + "/poses.csv");
  const int n = static_cast<int>(lines(dir + "/steps.csv").size()) - 1;
  const double step = 0.415 * 1.8 * std::pow(1.8 / 1.85, 0.72);
  EXPECT_NEAR(fin[1], 2.0 + n * step, 0.1 * n * step);
  EXPECT_NEAR(std::remainder(fin[3], 2.0 * M_PI), 0.0, 0.2);  // facing east
  EXPECT_FALSE(std::ifstream(dir + "/result.bag").good());
}

// --initial-cov sets the start cloud's spread as the node's ~initial_cov_xx, _yy, _aa do: the
// start row of poses.csv (the estimate of the cloud drawn before the first step) has the given
// variances, to the sampling error of 4000 draws (a variance's relative standard error
// sqrt(2 / 4000) = 2.2 %); without it amcl's 0.25 m^2. The cloud lies 5 sigma or more inside the
// corridor (x 10 m from its ends, y 1 m from its walls), so no wall truncates it.
TEST(PdrOffline, InitialCovSetsTheStartSpread) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_initial_cov";
  const std::string args = "--input " + csv + " --out " + dir + " --map " + kCorridor +
                           " --particles 4000 --seed 2 --step-model height --walker-height 1.8"
                           " --no-bag --initial-pose 10,2,0";
  ASSERT_EQ(run(args + " --initial-cov 1,0.04,0.01"), 0);
  const auto start = table(dir + "/poses.csv").front();
  EXPECT_NEAR(start[4], 1.0, 0.1);
  EXPECT_NEAR(start[5], 0.04, 0.004);
  EXPECT_NEAR(start[6], 0.01, 0.001);
  // Two values: the position's, the yaw's variance stays the default 0.07 rad^2.
  ASSERT_EQ(run(args + " --initial-cov 1,0.04"), 0);
  EXPECT_NEAR(table(dir + "/poses.csv").front()[6], 0.07, 0.007);
  ASSERT_EQ(run(args), 0);
  EXPECT_NEAR(table(dir + "/poses.csv").front()[4], 0.25, 0.025);
}

// --smooth on the corridor walk (due east along y = 2 from x = 2) started with a wrong heading:
// the start pose says 0.5 rad (north-east; the prior's sigma is sqrt(0.07) = 0.26 rad), so the
// causal estimate first drifts north until the wall at y = 3 ends those particles; the smoothed
// track gives the first steps the heading the walls settled on. Both are scored against the
// walk's truth (the line y = 2, walking direction 0) over the first 6 steps.
TEST(PdrOffline, SmoothedTrackCorrectsAWrongStartHeading) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  for (int seed : {3, 4, 5}) {
    const std::string dir = ::testing::TempDir() + "pdr_offline_smooth_" + std::to_string(seed);
    std::string err;
    ASSERT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --map " + kCorridor +
                                     " --initial-pose 2,2,0.5 --particles 3000 --seed " +
                                     std::to_string(seed) +
                                     " --step-model height --walker-height 1.8 --smooth",
                                 &err),
              0)
        << err;
    EXPECT_NE(err.find("--smooth: "), std::string::npos) << err;  // the lineage's memory
    EXPECT_EQ(lines(dir + "/smoothed.csv").front(), "t,x,y,yaw,floor");
    const auto poses = table(dir + "/poses.csv"), smoothed = table(dir + "/smoothed.csv");
    ASSERT_EQ(smoothed.size(), poses.size());  // the start, then one row per step
    ASSERT_GE(poses.size(), 8u);
    double causal_cross = 0.0, smooth_cross = 0.0, causal_yaw = 0.0, smooth_yaw = 0.0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      ASSERT_EQ(smoothed[k].size(), 5u);
      EXPECT_EQ(smoothed[k][0], poses[k][0]) << "row " << k;  // the same stamps
      if (k < 1 || k > 6) continue;
      causal_cross += std::fabs(poses[k][2] - 2.0);
      smooth_cross += std::fabs(smoothed[k][2] - 2.0);
      causal_yaw += std::fabs(std::remainder(poses[k][3], 2 * M_PI));
      smooth_yaw += std::fabs(std::remainder(smoothed[k][3], 2 * M_PI));
    }
    std::printf(
        "seed %d: first 6 steps, cross-track error causal %.3f m, smoothed %.3f m; "
        "|yaw| causal %.3f rad, smoothed %.3f rad (means)\n",
        seed, causal_cross / 6, smooth_cross / 6, causal_yaw / 6, smooth_yaw / 6);
    EXPECT_LT(smooth_cross, 0.5 * causal_cross) << "seed " << seed;
    EXPECT_LT(smooth_yaw, 0.5 * causal_yaw) << "seed " << seed;
    // At the last step the smoothed point is today's mean: it is where the estimate is.
    EXPECT_NEAR(smoothed.back()[1], poses.back()[1], 0.3);
    EXPECT_NEAR(smoothed.back()[2], poses.back()[2], 0.3);

    // result.bag: the smoothed track once, as a nav_msgs/Path with one pose per row.
    rosbag::Bag bag(dir + "/result.bag", rosbag::bagmode::Read);
    int paths = 0;
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery("pdr/smoothed_path"))) {
      auto path = m.instantiate<nav_msgs::Path>();
      ASSERT_TRUE(path);
      ++paths;
      ASSERT_EQ(path->poses.size(), smoothed.size());
      EXPECT_EQ(path->header.frame_id, "map");
      EXPECT_NEAR(path->poses[3].pose.position.y, smoothed[3][2], 1e-6);
    }
    EXPECT_EQ(paths, 1);
  }
}

// --smooth where it cannot apply: no map (no filter) is refused, naming the option; it takes no
// value; without --smooth there is no smoothed.csv, and with --no-bag it is still written.
TEST(PdrOffline, SmoothOptionErrors) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_smooth_errors";
  std::filesystem::remove_all(dir);
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --smooth", &err), 2);
  EXPECT_NE(err.find("--smooth needs --map"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;        // one line
  EXPECT_FALSE(std::ifstream(dir + "/poses.csv").good());  // refused before any output
  EXPECT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor + " --smooth=1"), 2);
  EXPECT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor + " --smooth yes"), 2);
  EXPECT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor +
                " --initial-pose 2,2 --particles 500 --no-bag"),
            0);
  EXPECT_FALSE(std::ifstream(dir + "/smoothed.csv").good());
  const auto poses = lines(dir + "/poses.csv");
  EXPECT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor +
                " --initial-pose 2,2 --particles 500 --no-bag --smooth"),
            0);
  EXPECT_EQ(lines(dir + "/poses.csv"), poses);  // the filter's own output unchanged
  EXPECT_EQ(table(dir + "/smoothed.csv").size(), table(dir + "/poses.csv").size());
  EXPECT_FALSE(std::ifstream(dir + "/result.bag").good());
  // A later run into the same folder without --smooth, or with --no-bag, leaves no smoothed.csv
  // or result.bag of the earlier run behind to be taken for its own, and says so.
  ASSERT_EQ(run("--input " + csv + " --out " + dir + " --map " + kCorridor +
                " --initial-pose 2,2 --particles 500 --smooth"),
            0);
  ASSERT_TRUE(std::ifstream(dir + "/result.bag").good());
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --map " + kCorridor +
                                   " --initial-pose 2,2 --particles 500 --no-bag",
                               &err),
            0);
  EXPECT_FALSE(std::ifstream(dir + "/smoothed.csv").good());
  EXPECT_FALSE(std::ifstream(dir + "/result.bag").good());
  EXPECT_NE(err.find("removed " + dir + "/smoothed.csv of an earlier run"), std::string::npos)
      << err;
  EXPECT_NE(err.find("removed " + dir + "/result.bag of an earlier run"), std::string::npos) << err;
}

TEST(PdrOffline, NewOptionsRejectBadValues) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string out = " --out " + ::testing::TempDir() + "pdr_offline_bad";
  EXPECT_EQ(run("--input " + csv + out + " --step-model magic"), 2);
  EXPECT_EQ(run("--input " + csv + out + " --initial-pose 1"), 2);
  EXPECT_EQ(run("--input " + csv + out + " --initial-pose 1,2,x"), 2);
  EXPECT_EQ(run("--input " + csv + out + " --forward-axis 0,0,0"), 2);  // not "the default"
  EXPECT_EQ(run("--input " + csv + out + " --seed 1 --seed 2"), 2);     // which one?
  EXPECT_EQ(run("--input " + csv + out + " --particles 0 --map " + kCorridor), 2);
  EXPECT_EQ(run("--input " + csv + out + " --particles 100"), 2);  // needs --map
  EXPECT_EQ(run("--input " + csv + out + " --accel-unit furlong"), 2);
  EXPECT_EQ(run("--input x.bag --format bag" + out + " --gyro-unit degs"), 2);
  EXPECT_EQ(run("--input " + csv + out + " --map /nonexistent/map.yaml"), 1);
  EXPECT_EQ(run("--input " + csv + out + " --step-length /nonexistent/base.yaml"), 1);
  EXPECT_EQ(run("--input " + csv + out + " --map " + kCorridor + " --floor 1"), 2);
}

// CSV units as ./pdr import reads them: the same walk in g and deg/s gives the same steps.
// pdr_offline's own range checks word their messages as CommandLine words an option's value
// ("<option>: '<value>' is outside <range>"), one line each.
TEST(PdrOffline, RangeMessagesAreWordedAsTheOptionsOthers) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string args =
      "--input " + csv + " --out " + ::testing::TempDir() + "pdr_offline_ranges --no-bag ";
  const std::string map = " --map " + kCorridor;
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      // CommandLine's own wording, for reference.
      {"--walker-height 7", "--walker-height: '7' is outside [0.5, 2.5]"},
      {"--wall-crossing-weight 1" + map,
       "--wall-crossing-weight: '1' is outside [0, 1) (1 would be no walls)"},
      {"--wall-crossing-weight -0.5" + map,
       "--wall-crossing-weight: '-0.5' is outside [0, 1) (1 would be no walls)"},
      {"--heading-prior 4,0.1" + map, "--heading-prior: mean 4 is outside [-pi, pi] rad"},
      {"--heading-prior 0,0" + map, "--heading-prior: sigma 0 is outside (0, pi] rad"},
      {"--mag-observation 5,0.5" + map, "--mag-observation: north yaw 5 is outside [-pi, pi] rad"},
      {"--mag-observation 1.5,-0.25" + map,
       "--mag-observation: sigma -0.25 is outside (0, inf) rad"},
      {"--floor 1" + map, "--floor: '1' is outside [0, 0] (--floor-bounds gives 1 floor)"},
      {"--floor 3 --floor-bounds 0,4,8" + map,
       "--floor: '3' is outside [0, 1] (--floor-bounds gives 2 floors)"},
      {"--initial-pose 1,2 --initial-cov -1,1" + map,
       "--initial-cov: XX -1 is outside [0, inf) m^2"},
      {"--initial-pose 1,2,0 --initial-cov 1,1,-0.5" + map,
       "--initial-cov: AA -0.5 is outside [0, inf) rad^2"},
      {"--initial-cov 1,1" + map,
       "--initial-cov needs --initial-pose or --start-at-waypoint (without them the filter "
       "starts uniformly over free space)"},
      {"--initial-pose 1,2 --start-at-waypoint" + map,
       "--start-at-waypoint and --initial-pose both set the start: give one"},
      {"--start-at-waypoint --no-waypoints" + map,
       "--start-at-waypoint needs the surveyed points --no-waypoints turns off"},
      {"--initial-pose 1,2 --initial-cov 1,1,0.1" + map,
       "--initial-cov's third value (the yaw variance) needs --initial-pose X,Y,YAW (without YAW "
       "the start heading is unknown)"},
      {"--initial-pose 1,2 --initial-cov 1,1",
       "--floor, --particles, --initial-cov, --heading-prior and --mag-observation need --map"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(runCapturingErrors(args + c.args, &err), 2) << c.args << ": " << err;
    EXPECT_EQ(err, "pdr_offline: " + c.message + " (see --help)\n") << c.args;
  }
}

TEST(PdrOffline, CsvUnitsAsImport) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string g_csv = ::testing::TempDir() + "corridor_walk_g.csv";
  {
    std::ifstream in(csv);
    std::ofstream out(g_csv);
    out.precision(12);
    std::string line;
    std::getline(in, line);
    out << line << '\n';
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string f;
      std::vector<double> v;
      while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
      out << v[0];
      for (int k = 1; k <= 3; ++k) out << ',' << v[k] / 9.80665;
      for (int k = 4; k <= 6; ++k) out << ',' << v[k] * 180.0 / M_PI;
      out << '\n';
    }
  }
  const std::string a = ::testing::TempDir() + "pdr_offline_units_a";
  const std::string b = ::testing::TempDir() + "pdr_offline_units_b";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  ASSERT_EQ(run("--input " + g_csv + " --out " + b + " --no-bag --accel-unit g --gyro-unit degs"),
            0);
  EXPECT_EQ(lines(a + "/steps.csv").size(), lines(b + "/steps.csv").size());
  EXPECT_NEAR(lastRow(a + "/poses.csv")[1], lastRow(b + "/poses.csv")[1], 0.01);
}

}  // namespace

namespace {

// The shipped two-floor OctoMap (maps/exhibition_hall_2floors.bt, floors 4 m high): the runner
// slices the floor asked for; a floor beyond --floor-bounds is refused.
TEST(PdrOffline, OctomapFloorOfTheShippedBuilding) {
  const std::string bt = std::string(PDR_MAPS_DIR) + "/exhibition_hall_2floors.bt";
  if (!std::ifstream(bt).good()) GTEST_SKIP() << "no " << bt;
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_bt";
  ASSERT_EQ(run("--input " + csv + " --out " + dir + " --map " + bt +
                " --floor 1 --floor-bounds 0,4,8 --initial-pose 20,3,1.5708 --particles 500"
                " --no-bag"),
            0);
  EXPECT_EQ(lines(dir + "/poses.csv").size(), lines(dir + "/steps.csv").size() + 1);
  EXPECT_EQ(run("--input " + csv + " --out " + dir + " --map " + bt +
                " --floor 2 --floor-bounds 0,4,8 --no-bag"),
            2);
}

}  // namespace

TEST(PdrOffline, OutputErrorsNameTheFileAndFail) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  std::string err;
  // An output folder that cannot be made (under a regular file): the folder named (it was its
  // first file, "cannot write .../out/steps.csv").
  const std::string blocker = ::testing::TempDir() + "pdr_offline_blocker";
  std::ofstream(blocker) << "not a folder\n";
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + blocker + "/out --no-bag", &err), 1);
  EXPECT_NE(
      err.find("pdr_offline: " + blocker + "/out: cannot create the folder (Not a directory)"),
      std::string::npos)
      << err;
  // A full disk: steps.csv is /dev/full, so the rows are lost when the table is flushed; the run
  // must say so and fail instead of leaving a truncated table behind as its result.
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const std::string dir = ::testing::TempDir() + "pdr_offline_full";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir + "/steps.csv");
  std::filesystem::create_symlink("/dev/full", dir + "/steps.csv");
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --no-bag", &err), 1);
  EXPECT_NE(err.find("writing " + dir + "/steps.csv failed"), std::string::npos) << err;
  std::filesystem::remove(dir + "/steps.csv");
}

// --magnetometer on an input without a field ran on the gyro alone, without a word, and a bag's
// field of another type (geometry_msgs/Vector3Stamped on imu/mag) was dropped uncounted: the
// run now fails naming the input and the option, and says what it skipped.
TEST(PdrOffline, MagnetometerWithoutAFieldIsAnError) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);  // t, accel, gyro: no mx my mz
  const std::string dir = ::testing::TempDir() + "pdr_offline_no_field";
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --magnetometer", &err), 1);
  EXPECT_NE(err.find(csv + ": no magnetometer (--magnetometer needs the field)"), std::string::npos)
      << err;
  const std::string bag_path = ::testing::TempDir() + "walk_vector_field.bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (int k = 0; k < 200; ++k) {
      sensor_msgs::Imu m;
      m.header.stamp = ros::Time(500.0 + 0.01 * k);
      m.orientation_covariance[0] = -1.0;
      m.linear_acceleration.z = 9.80665;
      bag.write("imu/data_raw", m.header.stamp, m);
      geometry_msgs::Vector3Stamped v;
      v.header.stamp = m.header.stamp;
      v.vector.x = 20e-6;
      bag.write("imu/mag", m.header.stamp, v);
    }
  }
  EXPECT_EQ(runCapturingErrors("--input " + bag_path + " --out " + dir + " --magnetometer", &err),
            1);
  EXPECT_NE(err.find(bag_path + ": 200 messages on imu/mag are not sensor_msgs/MagneticField, "
                                "skipped"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find(bag_path + ": no sensor_msgs/MagneticField on imu/mag (--magnetometer needs "
                                "the field)"),
            std::string::npos)
      << err;
  EXPECT_EQ(run("--input " + bag_path + " --out " + dir), 0);  // without it the field is not read
}

// --mag-hard-iron walk's first pass: a field nothing reads, an input without one, and one too
// short to fit (120 still samples, of which the attitude's start takes the first).
TEST(PdrOffline, HardIronWalkNeedsAFieldToFitAndToUse) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);  // t, accel, gyro: no mx my mz
  const std::string dir = ::testing::TempDir() + "pdr_offline_hard_iron";
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --mag-hard-iron walk", &err),
            2);
  EXPECT_NE(err.find("--mag-hard-iron walk: nothing in the run reads the field (give "
                     "--magnetometer or --mag-observation)"),
            std::string::npos)
      << err;
  // --mag-offset: three numbers, the field read, not with none; --mag-prior-time only to weigh
  // it as the running estimate's start; --mag-offset-file: a good file (in tesla), not with
  // --mag-offset.
  const std::string in_ut = ::testing::TempDir() + "pdr_offline_mag_offset_ut.yaml";
  std::ofstream(in_ut) << "heading:\n  mag_offset: [12.0, -3.0, 0.0]\n";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {" --mag-offset-file " + in_ut,
            "--mag-offset-file: " + in_ut +
                ": field 'heading.mag_offset' (line 2): 12.0 T is beyond any magnetometer's "
                "range"},
           {" --mag-offset 1,2,3 --mag-offset-file " + in_ut,
            "--mag-offset and --mag-offset-file: give one"},
           {" --magnetometer --mag-hard-iron running --mag-offset-keep 2",
            "--mag-offset-keep applies to --mag-offset-out"},
           {" --mag-offset 1,2", "--mag-offset"},
           {" --mag-offset 1,2,3", "--mag-offset: nothing in the run reads the field"},
           {" --magnetometer --mag-prior-time 30",
            "--mag-prior-time weighs --mag-offset as the start of --mag-hard-iron running: give "
            "both"},
           {" --magnetometer --mag-offset 1,2,3 --mag-prior-time 30",
            "--mag-prior-time weighs --mag-offset as the start of --mag-hard-iron running"},
           {" --magnetometer --mag-offset 1,2,3 --mag-hard-iron running --mag-prior-time -1",
            "--mag-prior-time"},
           {" --magnetometer --mag-offset 1,2,3 --mag-hard-iron none",
            "--mag-offset and --mag-hard-iron none contradict each other"}}) {
    EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + args, &err), 2) << args;
    EXPECT_NE(err.find(message), std::string::npos) << args << ": " << err;
  }
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --mag-hard-iron yes", &err),
            2);
  EXPECT_NE(err.find("--mag-hard-iron 'yes' is not none, walk or running"), std::string::npos)
      << err;
  EXPECT_EQ(runCapturingErrors(
                "--input " + csv + " --out " + dir + " --magnetometer --mag-hard-iron walk", &err),
            1);
  EXPECT_NE(err.find(csv + ": no magnetometer (--magnetometer needs the field)"), std::string::npos)
      << err;
  const std::string still = ::testing::TempDir() + "pdr_offline_still_field.csv";
  {
    std::ofstream out(still);
    out << "t,ax,ay,az,gx,gy,gz,mx,my,mz\n";
    for (int k = 0; k < 120; ++k) out << 0.01 * k << ",0,0,9.80665,0,0,0,20e-6,0,-40e-6\n";
  }
  // Too short to fit: the field read as recorded, and said (pdr_fit_building reads such a walk
  // so too). The poses those of the run without the option.
  EXPECT_EQ(
      runCapturingErrors(
          "--input " + still + " --out " + dir + " --magnetometer --mag-hard-iron walk", &err),
      0)
      << err;
  EXPECT_NE(err.find("--mag-hard-iron walk: " + still +
                     ": 71 of its 120 samples are oriented with a field reading, at least 100 "
                     "needed for the fit: the field is read as recorded"),
            std::string::npos)
      << err;
  const std::vector<std::string> poses = lines(dir + "/poses.csv");
  EXPECT_EQ(runCapturingErrors("--input " + still + " --out " + dir + " --magnetometer", &err), 0)
      << err;
  EXPECT_EQ(lines(dir + "/poses.csv"), poses);
  // No field at all where --mag-observation wants one: exit 1 by the first pass.
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + dir + " --map " + kCorridor +
                                   " --mag-observation 1,0.5 --mag-hard-iron walk",
                               &err),
            1);
  EXPECT_NE(err.find(csv + ": no magnetometer (--mag-observation needs the field)"),
            std::string::npos)
      << err;
}

// A run on an earlier run's result.bag into the same folder truncated the bag before reading it
// (rosbag: "Bag unindexed"), and with --no-bag removed it as a stale output: the recording was
// lost. Refused naming both, the bag left as it was.
TEST(PdrOffline, AnOutputOverTheInputIsRefused) {
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_rerun";
  ASSERT_EQ(run("--input " + csv + " --out " + dir), 0);
  const std::string bag = dir + "/result.bag";
  const auto size = std::filesystem::file_size(bag);
  std::string err;
  for (const char* extra : {"", " --no-bag"}) {
    EXPECT_EQ(runCapturingErrors("--input " + bag + " --out " + dir + extra, &err), 2) << extra;
    EXPECT_NE(err.find("pdr_offline: --out " + dir + "'s '" + bag +
                       "' would overwrite the input '" + bag + "'"),
              std::string::npos)
        << err;
    ASSERT_TRUE(std::filesystem::exists(bag)) << extra;
    EXPECT_EQ(std::filesystem::file_size(bag), size) << extra;
  }
  // Into another folder it runs.
  EXPECT_EQ(run("--input " + bag + " --out " + dir + "_again --no-bag"), 0);
}

// A folder given as the bag (or as a .bt map): our wording, naming the path, not rosbag's
// ("Error opening file") or octomap's.
TEST(PdrOffline, AFolderGivenAsTheBagOrTheMapIsNamedAsOne) {
  const std::string folder = ::testing::TempDir() + "pdr_offline_folder.bag";
  const std::string map = ::testing::TempDir() + "pdr_offline_folder.bt";
  std::filesystem::create_directories(folder);
  std::filesystem::create_directories(map);
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + folder + " --out " + ::testing::TempDir() + "x", &err),
            1);
  EXPECT_NE(err.find(folder + ": cannot read the bag: is a folder, not a bag file"),
            std::string::npos)
      << err;
  int expected = 0;
  const std::string csv = corridorWalkCsv(&expected);
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + ::testing::TempDir() +
                                   "pdr_offline_folder_map --map " + map,
                               &err),
            1);
  EXPECT_NE(err.find(map + ": is a folder, not an OctoMap file"), std::string::npos) << err;
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(map);
}

// A phone app's export read directly, as ./pdr import reads it: the same walk as a phyphox
// multi-sensor folder and as a CSV with the same numbers gives the same steps and poses, with
// --format phyphox and recognised without it; as a Sensor Logger folder (Unix ns, the app's z, y,
// x column order) the walk's steps.
TEST(PdrOffline, PhoneAppExportsAreReadAsImportReadsThem) {
  int expected = 0;
  const auto samples = levelWalk(&expected);
  const std::string tmp = ::testing::TempDir();
  const std::string phyphox = tmp + "pdr_offline_phyphox", logger = tmp + "pdr_offline_logger";
  std::filesystem::remove_all(phyphox);
  std::filesystem::remove_all(logger);
  std::filesystem::create_directories(phyphox);
  std::filesystem::create_directories(logger);
  const std::string csv = tmp + "pdr_offline_phyphox_numbers.csv";
  {
    std::ofstream c(csv), pa(phyphox + "/Accelerometer.csv"), pg(phyphox + "/Gyroscope.csv");
    std::ofstream la(logger + "/TotalAcceleration.csv"), lg(logger + "/Gyroscope.csv");
    c << "t,ax,ay,az,gx,gy,gz\n";
    pa << "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\","
          "\"Acceleration z (m/s^2)\"\n";
    pg << "\"Time (s)\",\"Gyroscope x (rad/s)\",\"Gyroscope y (rad/s)\",\"Gyroscope z (rad/s)\"\n";
    la << "time,seconds_elapsed,z,y,x\n";
    lg << "time,seconds_elapsed,z,y,x\n";
    auto num = [](double v) { return scientific(v, 9); };  // as phyphox writes numbers
    for (const auto& x : samples) {
      const std::string t = num(x.t);
      const std::string a = num(x.accel.x()) + ',' + num(x.accel.y()) + ',' + num(x.accel.z());
      const std::string g = num(x.gyro->x()) + ',' + num(x.gyro->y()) + ',' + num(x.gyro->z());
      c << t << ',' << a << ',' << g << '\n';
      pa << t << ',' << a << '\n';
      pg << t << ',' << g << '\n';
      const long long ns = 1700000000000000000LL + std::llround(x.t * 1e9);
      const std::string l = std::to_string(ns) + ',' + num(x.t) + ',';
      la << l << num(x.accel.z()) << ',' << num(x.accel.y()) << ',' << num(x.accel.x()) << '\n';
      lg << l << num(x.gyro->z()) << ',' << num(x.gyro->y()) << ',' << num(x.gyro->x()) << '\n';
    }
    std::ofstream(logger + "/Metadata.csv")
        << "version,device name,platform,standardisation\n3,Test Phone,android,false\n";
  }
  const std::string a = tmp + "pdr_offline_phone_csv", b = tmp + "pdr_offline_phone_phyphox",
                    c = tmp + "pdr_offline_phone_recognised", d = tmp + "pdr_offline_phone_logger";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  ASSERT_EQ(run("--input " + phyphox + " --format phyphox --out " + b + " --no-bag"), 0);
  std::string err;
  ASSERT_EQ(runCapturingErrors("--input " + phyphox + " --out " + c + " --no-bag", &err), 0);
  EXPECT_NE(err.find("phyphox"), std::string::npos) << err;  // the note of what recognised it
  const auto steps = lines(a + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(steps.size()) - 1, expected, 1);
  EXPECT_EQ(lines(b + "/steps.csv"), steps);
  EXPECT_EQ(lines(b + "/poses.csv"), lines(a + "/poses.csv"));
  EXPECT_EQ(lines(c + "/poses.csv"), lines(a + "/poses.csv"));

  ASSERT_EQ(runCapturingErrors("--input " + logger + " --out " + d + " --no-bag", &err), 0);
  EXPECT_NE(err.find("Sensor Logger"), std::string::npos) << err;
  const auto logger_steps = table(d + "/steps.csv");
  const auto csv_steps = table(a + "/steps.csv");
  ASSERT_EQ(logger_steps.size(), csv_steps.size());
  for (std::size_t k = 0; k < csv_steps.size(); ++k)
    EXPECT_NEAR(logger_steps[k][0] - 1.7e9, csv_steps[k][0], 1e-5) << "step " << k;

  // Bad input names the file, the line and the column; a pressure asked of an export without.
  { std::ofstream(phyphox + "/Gyroscope.csv", std::ios::app) << "9.0E0,abc,0,0\n"; }
  EXPECT_EQ(runCapturingErrors("--input " + phyphox + " --out " + b + " --no-bag", &err), 1);
  EXPECT_NE(err.find(phyphox + "/Gyroscope.csv:" + std::to_string(samples.size() + 2)),
            std::string::npos)
      << err;
  std::filesystem::remove_all(phyphox);
  std::filesystem::remove_all(logger);
}

// An OxIOD sequence's imuN.csv (no header; its Time one rounded value; CoreMotion's gravity and
// user acceleration in g, of the opposite sign) holding the walk gives the steps of the same walk
// as a CSV (stamped at its rows at 100 Hz, as the importer stamps the OxIOD file).
TEST(PdrOffline, OxiodSequenceIsReadAsImportReadsIt) {
  int expected = 0;
  const auto samples = levelWalk(&expected);
  const std::string tmp = ::testing::TempDir();
  const std::string csv = tmp + "pdr_offline_oxiod_numbers.csv", imu = tmp + "imu1.csv";
  {
    std::ofstream c(csv), o(imu);
    c << "t,ax,ay,az,gx,gy,gz\n";
    auto num = [](double v) { return scientific(v, 12); };
    const Eigen::Vector3d user(0.01, -0.02, 0.03);  // [g], any split of the sum will do
    int row = 0;
    for (const auto& x : samples) {
      const std::string t = num(row++ / 100.0);  // OxIOD's stamps: the row at 100 Hz
      const std::string g = num(x.gyro->x()) + ',' + num(x.gyro->y()) + ',' + num(x.gyro->z());
      c << t << ',' << num(x.accel.x()) << ',' << num(x.accel.y()) << ',' << num(x.accel.z()) << ','
        << g << '\n';
      const Eigen::Vector3d gravity = -x.accel / 9.81 - user;  // CoreMotion's, in g
      o << "1.4955e+11,0,0,0," << g << ',' << num(gravity.x()) << ',' << num(gravity.y()) << ','
        << num(gravity.z()) << ',' << num(user.x()) << ',' << num(user.y()) << ',' << num(user.z())
        << ",20,0,-40\n";
    }
  }
  const std::string a = tmp + "pdr_offline_oxiod_csv", b = tmp + "pdr_offline_oxiod";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  std::string err;
  ASSERT_EQ(runCapturingErrors("--input " + imu + " --format oxiod --out " + b + " --no-bag", &err),
            0);
  EXPECT_NE(err.find("OxIOD imu file"), std::string::npos) << err;
  const auto csv_steps = table(a + "/steps.csv");
  const auto oxiod_steps = table(b + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(csv_steps.size()) - 1, expected, 1);
  ASSERT_EQ(oxiod_steps.size(), csv_steps.size());
  for (std::size_t k = 0; k < csv_steps.size(); ++k)
    for (std::size_t j = 0; j < csv_steps[k].size(); ++j)
      EXPECT_NEAR(oxiod_steps[k][j], csv_steps[k][j], 1e-6) << "step " << k << " column " << j;
  // A bad number names the file, the line and the column.
  { std::ofstream(imu, std::ios::app) << "1000000,0,0,0,abc,0,0,0,-1,0,0,0,0,20,0,-40\n"; }
  EXPECT_EQ(runCapturingErrors("--input " + imu + " --format oxiod --out " + b + " --no-bag", &err),
            1);
  EXPECT_NE(err.find(imu + ":" + std::to_string(samples.size() + 1) +
                     ": column rotation_rate_x(radians/s): 'abc'"),
            std::string::npos)
      << err;
  std::remove(imu.c_str());
  std::remove(csv.c_str());
}

// --time-offset S moves a recording's clock as ./pdr import moves its stamps: steps.csv and
// poses.csv are the run without it, S later (import's default for OxIOD, phyphox, ... is 1 s, so
// steps meet the waypoints import wrote). A bag's stamps are its own: refused there.
TEST(PdrOffline, TimeOffsetMovesTheOutputsAsImportMovesTheStamps) {
  int expected = 0;
  const auto samples = levelWalk(&expected);
  const std::string tmp = ::testing::TempDir();
  const std::string csv = tmp + "pdr_offline_offset.csv";
  writeCsv(samples, csv);
  const std::string a = tmp + "pdr_offline_no_offset", b = tmp + "pdr_offline_offset";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  ASSERT_EQ(run("--input " + csv + " --out " + b + " --no-bag --time-offset 1000"), 0);
  for (const char* file : {"/steps.csv", "/poses.csv"}) {
    const auto own = table(a + file), moved = table(b + file);
    ASSERT_GE(own.size(), 10u) << file;
    ASSERT_EQ(moved.size(), own.size()) << file;
    for (std::size_t k = 0; k < own.size(); ++k) {
      EXPECT_NEAR(moved[k][0], own[k][0] + 1000.0, 1e-6) << file << " row " << k;
      // steps.csv's vertical_p2p [m/s^2] (column 5) moves by up to 4e-5 (seen: the pipeline's
      // arithmetic on t + 1000 rounds otherwise than on t); every other column within 1e-6.
      for (std::size_t j = 1; j < own[k].size(); ++j) {
        const double tolerance = std::string(file) == "/steps.csv" && j == 5 ? 1e-4 : 1e-6;
        EXPECT_NEAR(moved[k][j], own[k][j], tolerance) << file << " row " << k << " column " << j;
      }
    }
  }
  std::string err;
  EXPECT_EQ(runCapturingErrors("--input " + csv + " --out " + b + " --time-offset -1", &err), 2);
  EXPECT_NE(err.find("--time-offset: '-1' is outside [0, 4e+09]"), std::string::npos) << err;
  EXPECT_EQ(runCapturingErrors("--input " + tmp + "walk.bag --out " + b + " --time-offset 1", &err),
            2);
  EXPECT_NE(err.find("--time-offset applies to a recording file, not a bag"), std::string::npos)
      << err;
  std::remove(csv.c_str());
}

// A GetSensorData logfile (IPIN competitions' smartphone logfiles) holding the walk, its
// accelerometer and gyro on clocks of their own (SensorTimestamp 1000 s and 2000 s ahead of the
// app's) and delivered a few ms late (AppTimestamp), with comment lines, Wi-Fi and POSI lines,
// gives the steps and poses of a CSV of the same samples: the sensors' clocks put onto the app's
// by the fastest delivery, the gyro onto the accelerometer's stamps (the walk turns by 90 deg, so
// a gyro misread moves the poses).
TEST(PdrOffline, IpinLogIsReadAsImportReadsIt) {
  int expected = 0;
  pdr_fusion::test::WalkSpec spec;  // level, with a quarter turn: the gyro's reading shows
  spec.mount = Eigen::Quaterniond::Identity();
  spec.turn_start = 8.0;
  spec.turn_angle = M_PI / 2;
  const auto samples = pdr_fusion::test::makeWalk(spec, &expected);
  const std::string tmp = ::testing::TempDir();
  const std::string log = tmp + "pdr_offline_logfile.txt", csv = tmp + "pdr_offline_ipin.csv";
  {
    std::ofstream l(log), c(csv);
    c << "t,ax,ay,az,gx,gy,gz\n";
    l << "% LogFile created by the 'GetSensorData' App for Android.\n% Version 2.1\n%\n";
    auto num = [](double v) { return scientific(v, 16); };
    auto ms = [](double v) {  // the app's %.3f timestamps
      char b[32];
      std::snprintf(b, sizeof b, "%.3f", v);
      return std::string(b);
    };
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& x = samples[k];
      const double delay = k == 0 ? 0.0 : 0.001 * (1 + k % 3);
      const std::string a = num(x.accel.x()) + ';' + num(x.accel.y()) + ';' + num(x.accel.z());
      const std::string g = num(x.gyro->x()) + ';' + num(x.gyro->y()) + ';' + num(x.gyro->z());
      // The CSV's t: the accelerometer's stamp as the logfile gives it (its SensorTimestamp in
      // ms, on the app's clock), so both runs see the same sample times to the last bit.
      c << num(std::stod(ms(x.t + 1000.0)) - 1000.0) << ',' << num(x.accel.x()) << ','
        << num(x.accel.y()) << ',' << num(x.accel.z()) << ',' << num(x.gyro->x()) << ','
        << num(x.gyro->y()) << ',' << num(x.gyro->z()) << '\n';
      l << "ACCE;" << ms(x.t + delay) << ';' << ms(x.t + 1000.0) << ';' << a << ";3\n";
      l << "GYRO;" << ms(x.t + delay) << ';' << ms(x.t + 2000.0) << ';' << g << ";3\n";
      if (k % 100 == 0) l << "WIFI;" << ms(x.t) << ";8051.234;portal;00:0b:86:27:36:c1;2412;-71\n";
      if (k % 500 == 0) l << "POSI;" << ms(x.t) << ';' << k / 500 << ";40.3;-3.7;0;0\n";
    }
  }
  const std::string a = tmp + "pdr_offline_ipin_csv", b = tmp + "pdr_offline_ipin";
  ASSERT_EQ(run("--input " + csv + " --out " + a + " --no-bag"), 0);
  std::string err;
  ASSERT_EQ(runCapturingErrors("--input " + log + " --out " + b + " --no-bag", &err), 0) << err;
  EXPECT_NE(err.find("recognised as a GetSensorData logfile"), std::string::npos) << err;
  EXPECT_NE(err.find("WIFI: "), std::string::npos) << err;
  const auto csv_steps = table(a + "/steps.csv"), log_steps = table(b + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(csv_steps.size()), expected, 1);
  ASSERT_EQ(log_steps.size(), csv_steps.size());
  for (std::size_t k = 0; k < csv_steps.size(); ++k)
    for (std::size_t j = 0; j < csv_steps[k].size(); ++j)
      EXPECT_NEAR(log_steps[k][j], csv_steps[k][j], 1e-6) << "step " << k << " column " << j;
  const auto csv_poses = table(a + "/poses.csv"), log_poses = table(b + "/poses.csv");
  ASSERT_EQ(log_poses.size(), csv_poses.size());
  for (std::size_t k = 0; k < csv_poses.size(); ++k)
    for (std::size_t j = 0; j < csv_poses[k].size(); ++j)
      EXPECT_NEAR(log_poses[k][j], csv_poses[k][j], 1e-6) << "pose " << k << " column " << j;
  ASSERT_FALSE(csv_poses.empty());
  EXPECT_GT(csv_poses.back()[2], 3.0);  // turned left: north of the start after the turn
  // A field that is not a number names the file, the line and the field.
  { std::ofstream(log, std::ios::app) << "GYRO;999.000;2999.000;abc;0;0;3\n"; }
  EXPECT_EQ(
      runCapturingErrors("--input " + log + " --format ipin-log --out " + b + " --no-bag", &err),
      1);
  EXPECT_NE(err.find(log + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("GYRO field 4 (Gyr_X): 'abc' is not a finite number"), std::string::npos)
      << err;
  std::remove(log.c_str());
  std::remove(csv.c_str());
}

// Formats ./pdr offline did not read before the format table: an Xsens MT text export and a
// WitMotion byte log holding the walk give the steps and poses of a CSV of the same samples. The
// byte log's numbers are the walk's on the module's grid (raw / 32768 * range, WitMotion's
// published scale) at --accel-range-g 8 --gyro-range-dps 1000, so the CSV holds what the log
// does; a range not passed on, or a sample placed at another time than row / --rate, shows.
TEST(PdrOffline, XsensExportAndWitmotionLogAreReadAsImportReadsThem) {
  int expected = 0;
  const auto samples = levelWalk(&expected);
  const std::string tmp = ::testing::TempDir();
  const std::string xsens = tmp + "pdr_offline_xsens.txt", xsens_csv = tmp + "pdr_offline_xs.csv";
  const std::string log = tmp + "pdr_offline_witmotion.bin", log_csv = tmp + "pdr_offline_wm.csv";
  const double accel_g = 8.0, gyro_dps = 1000.0, g = 9.80665;  // the module's g
  auto grid = [](double v, double range) {
    return std::round(v / range * 32768.0) / 32768.0 * range;
  };
  {
    std::ofstream x(xsens), xc(xsens_csv), w(log, std::ios::binary), wc(log_csv);
    x << "Acquisition frequency: 100 Hz\n"
         "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
    xc << "t,ax,ay,az,gx,gy,gz\n";
    wc << "t,ax,ay,az,gx,gy,gz\n";
    auto num = [](double v) { return scientific(v, 16); };  // reads back as the same double
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Eigen::Vector3d a = samples[k].accel, r = *samples[k].gyro;
      const std::string t = num(k / 100.0);  // both formats' stamps: the row at 100 Hz
      x << k;
      xc << t;
      for (double v : {a.x(), a.y(), a.z(), r.x(), r.y(), r.z()}) {
        x << '\t' << num(v);
        xc << ',' << num(v);
      }
      x << '\n';
      xc << '\n';
      pdr_driver::ImuSample q;
      for (int i = 0; i < 3; ++i) {
        q.accel[i] = grid(a[i] / g, accel_g) * g;
        q.gyro[i] = grid(r[i] * 180.0 / M_PI, gyro_dps) * (M_PI / 180.0);
      }
      q.has_gyro = true;
      wc << t;
      for (double v : {q.accel.x(), q.accel.y(), q.accel.z(), q.gyro.x(), q.gyro.y(), q.gyro.z()})
        wc << ',' << num(v);
      wc << '\n';
      pdr_driver::WitmotionRanges ranges;
      ranges.accel_g = accel_g;
      ranges.gyro_dps = gyro_dps;
      const auto bytes = pdr_driver::encodeWitmotionSample(q, ranges);
      w.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    }
  }
  const std::string a = tmp + "pdr_offline_xsens_csv", b = tmp + "pdr_offline_xsens",
                    c = tmp + "pdr_offline_wm_csv", d = tmp + "pdr_offline_wm";
  ASSERT_EQ(run("--input " + xsens_csv + " --out " + a + " --no-bag"), 0);
  std::string err;
  ASSERT_EQ(
      runCapturingErrors("--input " + xsens + " --format xsens --out " + b + " --no-bag", &err), 0)
      << err;
  const auto steps = lines(a + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(steps.size()) - 1, expected, 1);
  EXPECT_EQ(lines(b + "/steps.csv"), steps);
  EXPECT_EQ(lines(b + "/poses.csv"), lines(a + "/poses.csv"));

  const std::string wit = "--input " + log + " --format witmotion-log ";
  const std::string ranges = " --accel-range-g 8 --gyro-range-dps 1000";
  ASSERT_EQ(run("--input " + log_csv + " --out " + c + " --no-bag"), 0);
  ASSERT_EQ(runCapturingErrors(wit + "--rate 100" + ranges + " --out " + d + " --no-bag", &err), 0)
      << err;
  const auto log_steps = lines(c + "/steps.csv");
  EXPECT_NEAR(static_cast<int>(log_steps.size()) - 1, expected, 1);
  EXPECT_EQ(lines(d + "/steps.csv"), log_steps);
  EXPECT_EQ(lines(d + "/poses.csv"), lines(c + "/poses.csv"));

  // Without its rate the log cannot be placed in time: the error names the file and the option.
  EXPECT_EQ(runCapturingErrors(wit + ranges + " --out " + d + " --no-bag", &err), 1);
  EXPECT_NE(err.find(log + ": the samples carry no device time"), std::string::npos) << err;
  EXPECT_NE(err.find("--rate HZ"), std::string::npos) << err;
  // A format's option given for another format is refused, naming the format it applies to.
  EXPECT_EQ(runCapturingErrors("--input " + xsens_csv + " --rate 100 --out " + d, &err), 2);
  EXPECT_NE(err.find("--rate applies to --format witmotion-log"), std::string::npos) << err;
  EXPECT_EQ(runCapturingErrors(
                "--input " + xsens + " --format xsens --barometer --map m.bt --out " + d, &err),
            2);
  EXPECT_NE(err.find("--barometer: --format xsens recordings have no pressure"), std::string::npos)
      << err;
  for (const std::string& f : {xsens, xsens_csv, log, log_csv}) std::remove(f.c_str());
}

// The usage lists every format of pdr_driver's table with its description.
TEST(PdrOffline, UsageListsEveryRecordingFormat) {
  std::string help;
  FILE* p = popen((std::string(PDR_OFFLINE_EXE) + " --help").c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) help += buf;
  pclose(p);
  EXPECT_NE(help.find("--format bag|" + pdr_driver::recordingFormatNames("|")), std::string::npos)
      << help;
  for (const pdr_driver::RecordingFormat& f : pdr_driver::recordingFormats()) {
    const std::size_t at = help.find(std::string("\n    ") + f.name + " ");
    ASSERT_NE(at, std::string::npos) << f.name << " not listed:\n" << help;
    const std::string line = help.substr(at + 1, help.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(f.description), std::string::npos) << f.name << ": " << line;
  }
  EXPECT_NE(help.find("--rate HZ"), std::string::npos);  // the format options
}
