// pdr_calibrate on a bag (sensor_msgs/Imu on imu/data_raw): a simulated 300 deg/s turntable run
// with the Table 2 gyroscope; the YAML it writes, applied independently, gives the stated rate
// residual, below 0.2% of the rate.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/LU>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "calibration_synthetic.h"
#include "pdr_driver/ros/testing/damaged_bag.h"

namespace pdr_fusion {
namespace calibration {
namespace {

int runTool(const std::string& args, std::string* out) {
  FILE* p = ::popen((std::string(PDR_CALIBRATE_EXE) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  out->clear();
  while (std::fgets(buf, sizeof buf, p)) *out += buf;
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(CalibrateToolBag, TurntableGyroFromABag) {
  const double rate = 300.0 * M_PI / 180.0;
  std::vector<Eigen::Vector3d> axes;
  for (double s : {1.0, -1.0})
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
          Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1)})
      axes.push_back(s * d.normalized());
  const SensorErrorModel truth = testing::table2();
  const TriadSeries gyro = testing::turntableRecording(axes, rate, truth, 0.003, 7);
  const std::string dir = ::testing::TempDir();
  const std::string bag_path = dir + "pdr_calib_turntable.bag", yaml = dir + "pdr_calib_bag.yaml";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (std::size_t i = 0; i < gyro.size(); ++i) {
      sensor_msgs::Imu m;
      m.header.stamp = ros::Time(1000.0 + gyro[i].t);
      m.header.frame_id = "imu_link";
      m.angular_velocity.x = gyro[i].y.x();
      m.angular_velocity.y = gyro[i].y.y();
      m.angular_velocity.z = gyro[i].y.z();
      m.linear_acceleration.z = 9.81;
      bag.write("imu/data_raw", m.header.stamp, m);
    }
  }
  std::remove(yaml.c_str());
  std::string out;
  ASSERT_EQ(
      runTool("gyro --input " + bag_path + " --format bag --output " + yaml + " --rate 300", &out),
      0)
      << out;
  const YAML::Node g = YAML::LoadFile(yaml)["gyroscope"];
  ASSERT_TRUE(g);
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero(), t = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    k(i, i) = g["scale"][i].as<double>();
    b[i] = g["bias"][i].as<double>();
    EXPECT_NEAR(k(i, i), truth.scale[i], 0.001) << i;
    EXPECT_NEAR(b[i], truth.bias[i], 0.005) << i;
    EXPECT_NEAR(g["nonorthogonality"][i].as<double>(), truth.nonorthogonality[i], 0.002) << i;
  }
  t(1, 0) = g["nonorthogonality"][2].as<double>();
  t(2, 0) = -g["nonorthogonality"][1].as<double>();
  t(2, 1) = g["nonorthogonality"][0].as<double>();
  const Eigen::Matrix3d inv = t.inverse() * k.inverse();
  std::istringstream lines(out);
  std::string line;
  double ss = 0.0, worst = 0.0;
  int n = 0;
  while (std::getline(lines, line)) {
    double t0, t1;
    std::size_t idx, samples;
    if (std::sscanf(line.c_str(), " %zu t = %lf .. %lf s (%zu samples)", &idx, &t0, &t1,
                    &samples) != 4)
      continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t m = 0;
    for (const TriadSample& s : gyro)
      if (1000.0 + s.t >= t0 - 5e-4 && 1000.0 + s.t <= t1 + 5e-4) sum += s.y, ++m;
    ASSERT_EQ(m, samples) << line;
    const double e = (inv * (sum / m - b)).norm() - rate;
    ss += e * e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  ASSERT_EQ(n, 12);
  EXPECT_EQ(g["intervals_used"].as<int>(), 12);
  EXPECT_NEAR(std::sqrt(ss / n), g["residual_rms_after"].as<double>(),
              1e-6 * g["residual_rms_after"].as<double>() + 1e-12);
  EXPECT_LT(worst / rate, 0.002);
  std::printf(
      "[ FIGURE ] pdr_calibrate gyro (bag, turntable 300 deg/s): worst rate error "
      "%.4f%% of the rate with the written YAML\n",
      100 * worst / rate);
  // --output and --plot in folders that are not there: "cannot write ....tmp" / "cannot write
  // the PNG" (exit 1) after the fit; created, the same calibration written.
  const std::string folders = dir + "pdr_calib_folders";
  std::filesystem::remove_all(folders);
  const std::string yaml2 = folders + "/new/calib.yaml", png = folders + "/other/plot.png";
  ASSERT_EQ(runTool("gyro --input " + bag_path + " --format bag --output " + yaml2 +
                        " --rate 300 --plot " + png,
                    &out),
            0)
      << out;
  const YAML::Node g2 = YAML::LoadFile(yaml2)["gyroscope"];
  ASSERT_TRUE(g2);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(g2["scale"][i].as<double>(), k(i, i)) << i;
  EXPECT_GT(std::filesystem::file_size(png), 0u);
  std::filesystem::remove_all(folders);
  std::remove(bag_path.c_str());
  std::remove(yaml.c_str());
}

// A folder given as the bag: named as one (rosbag's wording, "Error opening file", is not).
TEST(CalibrateToolBag, AFolderGivenAsTheBagIsNamedAsOne) {
  const std::string folder = ::testing::TempDir() + "pdr_calibrate_folder.bag";
  std::filesystem::create_directories(folder);
  std::string out;
  EXPECT_EQ(runTool("gyro --input " + folder + " --format bag --output " + ::testing::TempDir() +
                        "x.yaml --rate 300",
                    &out),
            1)
      << out;
  EXPECT_NE(out.find(folder + ": cannot read the bag: is a folder, not a bag file"),
            std::string::npos)
      << out;
  std::filesystem::remove(folder);
}

// A damaged bag: one message whose bytes no longer read as sensor_msgs/Imu stopped the tool with
// "BAG: Buffer Overrun", naming neither the topic nor where; a bag cut short (its index is at the
// end) is refused before the first message.
TEST(CalibrateToolBag, ADamagedBagIsNamedWithTheTopicAndTheLastGoodMessage) {
  const std::string bag_path = ::testing::TempDir() + "pdr_calibrate_damaged.bag";
  const std::string yaml = ::testing::TempDir() + "pdr_calibrate_damaged.yaml";
  pdr_driver::testing::writeImuBag(bag_path, 100, 1000.0, 0.01, 60);
  const std::uintmax_t size = std::filesystem::file_size(bag_path);
  pdr_driver::testing::damageMessageWithText(bag_path);
  std::string out;
  EXPECT_EQ(runTool("accel --input " + bag_path + " --format bag --output " + yaml, &out), 1)
      << out;
  EXPECT_NE(out.find(bag_path + ": the message on imu/data_raw at 1000.600000000 s does not read "
                                "as its type sensor_msgs/Imu (Buffer Overrun): is the bag damaged? "
                                "(the last good message: imu/data_raw at 1000.590000000 s)"),
            std::string::npos)
      << out;
  std::filesystem::resize_file(bag_path, size / 2);
  EXPECT_EQ(runTool("accel --input " + bag_path + " --format bag --output " + yaml, &out), 1)
      << out;
  EXPECT_NE(out.find(bag_path + ": cannot read the bag (before the first message): "),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(yaml));
  std::remove(bag_path.c_str());
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion
