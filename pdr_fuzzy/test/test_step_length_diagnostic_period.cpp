// rostest: step_length_node publishes its diagnostics every ~diagnostic_period (4 s) of ROS
// time. The test plays the clock over 24 s of sim time and counts the node's diagnostics by
// their stamps: a count, not a timing (the clock is the test's own).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace {

TEST(StepLengthDiagnostics, PublishedEveryDiagnosticPeriod) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<double> stamps;  // [s] of the node's diagnostics
  auto sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.rfind("step_length_node:", 0) == 0) {
            std::lock_guard<std::mutex> l(mutex);
            stamps.push_back(m->header.stamp.toSec());
            break;
          }
        }
      });
  auto clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::WallTime::now() < until && clock.getNumSubscribers() < 1) {
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_GE(clock.getNumSubscribers(), 1u) << "step_length_node did not come up";

  const double start = 100.0, seconds = 24.0, period = 4.0;
  for (int k = 0; k * 0.02 <= seconds; ++k) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(start + 0.02 * k);
    clock.publish(c);
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.5).sleep();  // the last diagnostics arrive
  spinner.stop();

  std::size_t n = 0;
  for (double t : stamps) n += t >= start ? 1 : 0;
  // roscpp's timer fires once per period of ROS time and catches up at most once after the jump
  // from 0 to 100 s or a stall: 24 / 4 = 6 publications, 6 + 3 at the very most. At the 1 s of
  // the old fixed timer it would be about 24.
  const std::size_t expected = static_cast<std::size_t>(seconds / period);
  std::printf(
      "[ FIGURE ] step_length_node: %zu diagnostics over %.0f s of ROS time, "
      "~diagnostic_period %.0f s\n",
      n, seconds, period);
  EXPECT_LE(n, expected + 3) << "diagnostics more often than every " << period << " s";
  EXPECT_GE(n, expected - 3) << "diagnostics less often than every " << period << " s";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_step_length_diagnostic_period");
  return RUN_ALL_TESTS();
}
