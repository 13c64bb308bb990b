// The demo end to end: waits for the emulated walk (60 simulated seconds of the loop, seed 3)
// to go through driver, attitude, steps, step length and particle filter, then compares the
// filter's last pose with the simulator's truth (the same scenario and seed simulated here),
// checks that every node reported OK diagnostics while the walk streamed and that tf reaches the
// walker's base_link from map. With ~walkers, several walkers side by side on one master, each
// in its own namespace with its own emulator (two_walkers.test).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <string>
#include <vector>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

// One walker of the test: its namespace and frame prefix ("" for the plain demo) and the
// emulator's seed.
struct Walker {
  std::string ns;
  int seed = 3;
  Eigen::Vector3d true_end;
  std::size_t true_steps = 0;
  geometry_msgs::PoseWithCovarianceStamped last_pose;
  std::size_t poses = 0, steps = 0;
  ros::Subscriber pose_sub, step_sub;
};

// ~walkers: ["ns:seed", ...] (default [":3"], the demo itself). Every walker streams 60 s of the
// loop from its own emulator; each pipeline runs in its namespace with frame_prefix "ns/".
std::vector<Walker> walkersFromParam() {
  std::vector<std::string> spec{":3"};
  ros::NodeHandle("~").getParam("walkers", spec);
  std::vector<Walker> out;
  for (const std::string& w : spec) {
    const std::size_t colon = w.find(':');
    Walker x;
    x.ns = w.substr(0, colon);
    if (colon != std::string::npos) x.seed = std::stoi(w.substr(colon + 1));
    out.push_back(x);
  }
  return out;
}

TEST(DemoEndToEnd, FinalPoseWithinOneAndAHalfMetresAndDiagnosticsOk) {
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.duration = 60.0;
  std::vector<Walker> walkers = walkersFromParam();
  ros::NodeHandle nh;
  double walk = 0.0;
  for (Walker& w : walkers) {
    const pdr_sim::SimulationResult truth = pdr_sim::simulate(sc, w.seed);
    w.true_end = truth.body_truth.back().position;
    w.true_steps = truth.steps.size();
    walk = std::max(walk, truth.trajectory->duration());
    const std::string prefix = w.ns.empty() ? "" : w.ns + "/";
    Walker* wp = &w;
    w.pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        prefix + "pdr/pose", 100,
        [wp](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          wp->last_pose = *m;
          ++wp->poses;
        });
    w.step_sub = nh.subscribe<pdr_msgs::Step>(
        prefix + "pdr/steps", 1000, [wp](const pdr_msgs::Step::ConstPtr&) { ++wp->steps; });
  }
  std::map<std::string, int> worst_level;  // while the walk streamed
  bool walking = false;
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 1000, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        if (!walking) return;
        for (const auto& s : m->status) {
          int& w = worst_level[s.name];
          w = std::max(w, static_cast<int>(s.level));
        }
      });
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);

  // Streaming starts 4 s after launch and lasts the walk's duration; diagnostics are read from
  // 15 s into the walk (every node has data by then) until 5 s before its end (when the
  // emulator stops, the driver rightly reports the link lost).
  const ros::WallTime start = ros::WallTime::now();
  std::map<std::string, bool> tf_seen;
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < 4.0 + walk + 8.0) {
    const double t = (ros::WallTime::now() - start).toSec();
    walking = t > 4.0 + 15.0 && t < 4.0 + walk - 5.0;
    if (walking) {
      // Each walker's base_link is reachable from the shared map frame (map -> odom -> base_link).
      for (const Walker& w : walkers) {
        const std::string base = w.ns.empty() ? "base_link" : w.ns + "/base_link";
        if (tf_buffer.canTransform("map", base, ros::Time(0))) tf_seen[base] = true;
      }
    }
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  for (const Walker& w : walkers) {
    const std::string name = w.ns.empty() ? "demo" : w.ns;
    ASSERT_GT(w.poses, 0u) << name << ": no pdr/pose received";
    const double error = std::hypot(w.last_pose.pose.pose.position.x - w.true_end.x(),
                                    w.last_pose.pose.pose.position.y - w.true_end.y());
    std::printf(
        "[ FIGURE ] end to end, %s (60 s of the loop, seed %d): %zu steps (%zu true), "
        "final error %.2f m\n",
        name.c_str(), w.seed, w.steps, w.true_steps, error);
    EXPECT_LT(error, 1.5) << name;
    EXPECT_NEAR(static_cast<double>(w.steps), static_cast<double>(w.true_steps), 3.0) << name;
    const std::string base = w.ns.empty() ? "base_link" : w.ns + "/base_link";
    EXPECT_TRUE(tf_seen[base]) << "no tf map -> " << base << " while walking";
  }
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
