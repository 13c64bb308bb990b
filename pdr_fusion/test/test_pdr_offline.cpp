// Runs the pdr_offline executable on a synthetic CSV walk and checks its outputs and its
// argument errors.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pdr_fusion/sensor_error_model.h"
#include "synthetic_walk.h"

namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

int run(const std::string& args) {
  const std::string cmd = std::string(PDR_OFFLINE_EXE) + " " + args + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PdrOffline, CsvWalkGivesStepsAndDeadReckonedPoses) {
  pdr_fusion::test::WalkSpec s;
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(s, &expected);
  const std::string dir = ::testing::TempDir() + "pdr_offline_test";
  const std::string csv = ::testing::TempDir() + "walk.csv";
  {
    std::ofstream out(csv);
    out.precision(12);
    out << "t,ax,ay,az,gx,gy,gz\n";
    for (const auto& x : samples) {
      out << x.t << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
          << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << '\n';
    }
  }
  const Eigen::Vector3d fwd = s.mount.conjugate() * Eigen::Vector3d::UnitX();
  std::ostringstream axis;
  axis << fwd.x() << ',' << fwd.y() << ',' << fwd.z();
  ASSERT_EQ(run("--input " + csv + " --format csv --out " + dir + " --walker-height 1.8" +
                " --forward-axis " + axis.str()),
            0);
  const auto steps = lines(dir + "/steps.csv");
  const auto poses = lines(dir + "/poses.csv");
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0], "t,length,frequency,strength,heading,vertical_p2p");
  EXPECT_EQ(poses[0], "t,x,y,yaw,var_x,var_y,var_yaw");
  EXPECT_NEAR(static_cast<int>(steps.size()) - 1, expected, 1);
  EXPECT_EQ(poses.size(), steps.size() + 1);  // + the start pose
  // Straight walk along x at 1.8 Hz: each step 0.415 * 1.8 m; the last pose is n steps east.
  double t, x, y, yaw, vx, vy, vyaw;
  char c;
  std::istringstream last(poses.back());
  last >> t >> c >> x >> c >> y >> c >> yaw >> c >> vx >> c >> vy >> c >> vyaw;
  const double n = static_cast<double>(steps.size() - 1);
  EXPECT_NEAR(x, n * 0.415 * 1.8, 0.03 * n * 0.415 * 1.8);
  EXPECT_NEAR(y, 0.0, 0.05 * x);
  EXPECT_GT(vx, 0.0);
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

  // A file in another layout is refused, naming it; a malformed field is refused too.
  const std::string old_layout = ::testing::TempDir() + "old_calib.yaml";
  std::ofstream(old_layout) << "accel:\n  scale: [1, 1, 1]\n";
  EXPECT_EQ(run("--input " + csv + " --format csv --out " + dir + " --calibration " + old_layout),
            2);
  const std::string broken = ::testing::TempDir() + "broken_calib.yaml";
  std::ofstream(broken) << "accelerometer:\n  scale: [1, 1]\n";
  EXPECT_EQ(run("--input " + csv + " --format csv --out " + dir + " --calibration " + broken), 2);
}
