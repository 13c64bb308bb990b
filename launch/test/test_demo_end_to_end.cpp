// The demo end to end: waits for the emulated walk (60 simulated seconds of the loop, seed 3)
// to go through driver, attitude, steps, step length and particle filter, then compares the
// filter's last pose with the simulator's truth (the same scenario and seed simulated here) and
// checks that every node reported OK diagnostics while the walk streamed.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>

#include <map>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

TEST(DemoEndToEnd, FinalPoseWithinOneAndAHalfMetresAndDiagnosticsOk) {
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.duration = 60.0;
  const pdr_sim::SimulationResult truth = pdr_sim::simulate(sc, 3);
  const Eigen::Vector3d end = truth.body_truth.back().position;

  ros::NodeHandle nh;
  geometry_msgs::PoseWithCovarianceStamped last_pose;
  size_t poses = 0, steps = 0;
  std::map<std::string, int> worst_level;  // while the walk streamed
  bool walking = false;
  auto pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pdr/pose", 100, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        last_pose = *m;
        ++poses;
      });
  auto step_sub = nh.subscribe<pdr_msgs::Step>("pdr/steps", 1000,
                                               [&](const pdr_msgs::Step::ConstPtr&) { ++steps; });
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 1000, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        if (!walking) return;
        for (const auto& s : m->status) {
          int& w = worst_level[s.name];
          w = std::max(w, static_cast<int>(s.level));
        }
      });

  // Streaming starts 4 s after launch and lasts the walk's duration; diagnostics are read from
  // 15 s into the walk (every node has data by then) until 5 s before its end (when the
  // emulator stops, the driver rightly reports the link lost).
  const ros::WallTime start = ros::WallTime::now();
  const double walk = truth.trajectory->duration();
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < 4.0 + walk + 8.0) {
    const double t = (ros::WallTime::now() - start).toSec();
    walking = t > 4.0 + 15.0 && t < 4.0 + walk - 5.0;
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_GT(poses, 0u) << "no pdr/pose received";
  const double error = std::hypot(last_pose.pose.pose.position.x - end.x(),
                                  last_pose.pose.pose.position.y - end.y());
  std::printf(
      "[ FIGURE ] demo end to end (60 s of the loop, seed 3): %zu steps (%zu true), final "
      "error %.2f m\n",
      steps, truth.steps.size(), error);
  EXPECT_LT(error, 1.5);
  EXPECT_NEAR(static_cast<double>(steps), static_cast<double>(truth.steps.size()), 3.0);
  ASSERT_FALSE(worst_level.empty()) << "no diagnostics while walking";
  for (const auto& [name, level] : worst_level) {
    std::printf("[ FIGURE ] diagnostics while walking: %s worst level %d\n", name.c_str(), level);
    EXPECT_EQ(level, diagnostic_msgs::DiagnosticStatus::OK) << name;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_demo_end_to_end");
  return RUN_ALL_TESTS();
}
