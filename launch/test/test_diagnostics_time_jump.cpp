// rostest: with use_sim_time, each node's diagnostics when the clock goes back (a bag that
// loops). diagnostic_updater::Updater::update() waits for ros::Time::now() to pass the time it
// planned for its next publication; after a jump back that lies a whole pass ahead. The test
// plays the clock (and still IMU samples at 100 Hz for the sample-driven nodes) for 4 s from
// t = 1000 s, then again from t = 100 s, and expects every node's diagnostics stamped in the
// second pass.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>

#include <map>
#include <mutex>
#include <string>

namespace {

const char* const kNodes[] = {"attitude_node", "step_node", "step_length_node", "dead_reckoning",
                              "particle_filter"};

class DiagnosticsTimeJump : public ::testing::Test {
 protected:
  void SetUp() override {
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex_);
          for (const auto& s : m->status) {
            for (const char* node : kNodes) {
              if (s.name.rfind(std::string(node) + ":", 0) == 0) latest_[node] = m->header.stamp;
            }
          }
        });
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu/data_raw", 200);
    spinner_.start();
  }

  // Plays `seconds` of sim time from `start` at about real time: the clock and a still IMU
  // sample every 10 ms.
  void play(double start, double seconds) {
    for (int k = 0; k * 0.01 < seconds; ++k) {
      const ros::Time t(start + 0.01 * k);
      rosgraph_msgs::Clock c;
      c.clock = t;
      clock_pub_.publish(c);
      sensor_msgs::Imu imu;
      imu.header.stamp = t;
      imu.header.frame_id = "imu_link";
      imu.linear_acceleration.z = 9.80665;
      imu.orientation_covariance[0] = -1.0;
      imu_pub_.publish(imu);
      ros::WallDuration(0.01).sleep();
    }
  }

  // The stamp of each node's newest diagnostics (zero: none yet).
  ros::Time latest(const std::string& node) {
    std::lock_guard<std::mutex> l(mutex_);
    return latest_[node];
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber diag_sub_;
  ros::Publisher clock_pub_, imu_pub_;
  std::mutex mutex_;
  std::map<std::string, ros::Time> latest_;
};

TEST_F(DiagnosticsTimeJump, EveryNodeGoesOnPublishingAfterTheClockWentBack) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::WallTime::now() < until &&
         (clock_pub_.getNumSubscribers() < 5 || imu_pub_.getNumSubscribers() < 1)) {
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_GE(clock_pub_.getNumSubscribers(), 5u) << "the nodes did not come up";
  play(1000.0, 4.0);
  for (const char* node : kNodes) {
    EXPECT_GE(latest(node).toSec(), 1000.0) << node << ": no diagnostics in the first pass";
  }
  play(100.0, 4.0);
  for (const char* node : kNodes) {
    const double t = latest(node).toSec();
    EXPECT_TRUE(t >= 100.0 && t < 105.0)
        << node << ": newest diagnostics stamped " << t << " s, none after the clock went back";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_diagnostics_time_jump");
  return RUN_ALL_TESTS();
}
