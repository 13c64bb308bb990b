// pdr_simulate writes a bag; `rosbag play` publishes it through the master; the topics arrive
// with their types, frames, stamps at the sensor rate, and every message.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace {

int runCommand(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BagPlayback, SimulatedWalkPlaysWithAllTopicsAtOneHundredHertz) {
  const std::string dir = "/tmp/pdr_sim_playback_" + std::to_string(getpid());
  ASSERT_EQ(runCommand("mkdir -p " + dir), 0);
  const std::string bag_path = dir + "/walk.bag", csv_path = dir + "/steps.csv";
  ASSERT_EQ(runCommand(std::string(PDR_SIMULATE) + " --scenario straight_60cm --seed 3 --out " +
                       bag_path + " --truth " + csv_path + " > " + dir + "/simulate.log"),
            0);

  // The truth CSV: 50 steps of 0.60 m.
  std::ifstream csv(csv_path);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,length,heading,x,y,z");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const double length = std::stod(line.substr(line.find(',') + 1));
    EXPECT_NEAR(length, 0.60, 1e-4);
  }
  EXPECT_EQ(rows, 50);

  size_t imu_in_bag = 0;
  {
    rosbag::Bag bag(bag_path);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"imu/data_raw"}));
    imu_in_bag = view.size();
  }
  ASSERT_GT(imu_in_bag, 3000u);  // 5 s still + ~28 s walking + 3 s still, at 100 Hz

  ros::NodeHandle nh;
  std::vector<sensor_msgs::Imu> imu;
  size_t mags = 0, poses = 0, steps = 0, models = 0;
  auto imu_sub = nh.subscribe<sensor_msgs::Imu>(
      "imu/data_raw", 100000, [&](const sensor_msgs::Imu::ConstPtr& m) { imu.push_back(*m); });
  auto mag_sub = nh.subscribe<sensor_msgs::MagneticField>(
      "imu/mag", 100000, [&](const sensor_msgs::MagneticField::ConstPtr&) { ++mags; });
  auto pose_sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "truth/pose", 100000, [&](const geometry_msgs::PoseStamped::ConstPtr&) { ++poses; });
  auto step_sub = nh.subscribe<pdr_msgs::Step>("truth/steps", 1000,
                                               [&](const pdr_msgs::Step::ConstPtr&) { ++steps; });
  auto model_sub = nh.subscribe<std_msgs::String>(
      "truth/sensor_model", 10, [&](const std_msgs::String::ConstPtr&) { ++models; });

  const pid_t player = fork();
  ASSERT_GE(player, 0);
  if (player == 0) {
    execlp("rosbag", "rosbag", "play", "-q", "--wait-for-subscribers", "-r", "10", bag_path.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90.0);
  while (waitpid(player, &status, WNOHANG) == 0 && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "rosbag play failed";
  // Drain what is still queued.
  for (int i = 0; i < 100; ++i) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }

  EXPECT_EQ(imu.size(), imu_in_bag);
  EXPECT_EQ(mags, imu_in_bag);
  EXPECT_EQ(poses, imu_in_bag);
  EXPECT_EQ(steps, 50u);
  EXPECT_EQ(models, 1u);
  ASSERT_GT(imu.size(), 2u);
  for (size_t i = 1; i < imu.size(); ++i) {
    EXPECT_NEAR((imu[i].header.stamp - imu[i - 1].header.stamp).toSec(), 0.01, 1e-6);
  }
  EXPECT_EQ(imu.front().header.frame_id, "imu_link");
  EXPECT_EQ(imu.front().orientation_covariance[0], -1.0);
  // Standing still at the start: the raw accelerometer norm is about g (raw: with the errors).
  EXPECT_NEAR(std::hypot(imu.front().linear_acceleration.x, imu.front().linear_acceleration.y,
                         imu.front().linear_acceleration.z),
              9.80665, 0.1);
  runCommand("rm -rf " + dir);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bag_playback");
  return RUN_ALL_TESTS();
}
