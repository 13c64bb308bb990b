// Node interface: map_loader -> map, initialpose and steps in, pdr/pose, particlecloud, pdr/path,
// pdr/odom and tf map -> odom -> base_link out, global_localization and a floor switch of
// map_loader (tf following both). Without ~smooth (these launch files leave it at its default,
// false) nothing on pdr/smoothed_path and no publish_smoothed_path service.
// particle_filter_long_stand.test runs the last test alone, with use_sim_time: re-estimates after
// a long stand in tf at once. particle_filter_time_jump.test runs TimeGoingBack alone
// (--gtest_filter): when the input's time goes back (rosbag play --loop, or a bag played again)
// the steps of the new pass are filtered as at the node's start (~initial_mode, the same seed),
// so the same steps give the same poses, and neither pdr/pose, pdr/path nor pdr/smoothed_path
// joins the new pass onto the end of the old one.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ros_wait.h"
#include "sim_clock.h"
#include "tf2_warnings.h"

namespace {

template <typename M>
struct Latest {
  boost::shared_ptr<const M> msg;
  int count = 0;
  void cb(const boost::shared_ptr<const M>& m) {
    msg = m;
    ++count;
  }
};

using pdr_localization::testing::FilterInputs;
using pdr_localization::testing::waitFor;

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Where a listener puts the walker now: tf's newest map -> odom composed with its newest
// odom -> base_link (x, y). Waits up to 10 s of wall time until that is p's position within
// 1e-6 m; false if it never is.
bool tfReaches(const tf2_ros::Buffer& buffer, const geometry_msgs::Pose& p, double& x, double& y) {
  return waitFor(
      [&] {
        try {
          const auto mo = buffer.lookupTransform("map", "odom", ros::Time(0));
          const auto ob = buffer.lookupTransform("odom", "base_link", ros::Time(0));
          const double a = yawOf(mo.transform.rotation);
          const double bx = ob.transform.translation.x, by = ob.transform.translation.y;
          x = mo.transform.translation.x + std::cos(a) * bx - std::sin(a) * by;
          y = mo.transform.translation.y + std::sin(a) * bx + std::cos(a) * by;
          return std::abs(x - p.position.x) < 1e-6 && std::abs(y - p.position.y) < 1e-6;
        } catch (const tf2::TransformException&) {
          return false;
        }
      },
      10);
}

// After an estimate changed between steps: a pdr/pose after the `poses_before` ones, dated after
// `before` and moved from it, which tf's newest map -> base_link is (tfReaches).
void expectNewPoseInTf(const std::string& what,
                       const Latest<geometry_msgs::PoseWithCovarianceStamped>& pose,
                       const int poses_before,
                       const geometry_msgs::PoseWithCovarianceStamped& before,
                       const tf2_ros::Buffer& buffer) {
  ASSERT_TRUE(waitFor([&] { return pose.count > poses_before; }, 10)) << what << ": no pdr/pose";
  const auto& p = pose.msg->pose.pose;
  EXPECT_GT(pose.msg->header.stamp, before.header.stamp) << what;
  const double moved = std::hypot(p.position.x - before.pose.pose.position.x,
                                  p.position.y - before.pose.pose.position.y) +
                       std::abs(std::remainder(
                           yawOf(p.orientation) - yawOf(before.pose.pose.orientation), 2.0 * M_PI));
  ASSERT_GT(moved, 1e-3) << what << ": the estimate did not change (tf could not show it)";
  double x = 0.0, y = 0.0;
  EXPECT_TRUE(tfReaches(buffer, p, x, y))
      << what << ": tf's newest map -> base_link is (" << x << ", " << y << "), the pose ("
      << p.position.x << ", " << p.position.y << ")";
}

// `count` steps east of `length` [m], 0.5 s apart from t0 + 0.5 s, published 20 ms apart.
void walkEast(ros::Publisher& pub, const ros::Time& t0, int count, double length) {
  for (int k = 0; k < count; ++k) {
    pdr_msgs::Step s;
    s.event.header.stamp = t0 + ros::Duration(0.5 * (k + 1));
    s.event.index = k;
    s.event.period = 0.5;
    s.event.heading = 0.0;
    s.event.heading_variance = 0.001;
    s.event.heading_valid = true;
    s.length = length;
    s.length_variance = 0.0025;
    pub.publish(s);
    ros::WallDuration(0.02).sleep();
  }
}

TEST(ParticleFilterNode, InitialPoseAndStepsGivePoseAndTf) {
  ros::NodeHandle nh;
  const auto map =
      ros::topic::waitForMessage<nav_msgs::OccupancyGrid>("map", nh, ros::Duration(20));
  ASSERT_TRUE(map) << "no latched map from map_loader";
  EXPECT_EQ(map->info.width, 200u);
  EXPECT_EQ(map->info.height, 40u);
  EXPECT_NEAR(map->info.resolution, 0.1, 1e-6);

  Latest<geometry_msgs::PoseWithCovarianceStamped> pose;
  Latest<geometry_msgs::PoseArray> cloud;
  Latest<nav_msgs::Path> path;
  Latest<nav_msgs::Odometry> odom;
  auto s1 = nh.subscribe("pdr/pose", 10, &decltype(pose)::cb, &pose);
  auto s2 = nh.subscribe("particlecloud", 10, &decltype(cloud)::cb, &cloud);
  auto s3 = nh.subscribe("pdr/path", 10, &decltype(path)::cb, &path);
  auto s4 = nh.subscribe("pdr/odom", 10, &decltype(odom)::cb, &odom);
  Latest<nav_msgs::Path> smoothed;
  pdr_localization::testing::ConsoleBridgeRecorder tf2_warnings;  // before the listener
  auto s5 = nh.subscribe("pdr/smoothed_path", 10, &decltype(smoothed)::cb, &smoothed);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  FilterInputs inputs(nh);  // the steps go to the filter and to dead_reckoning
  ASSERT_TRUE(inputs.ready(2, 20)) << "the filter has no map or is not subscribed";

  geometry_msgs::PoseWithCovarianceStamped init;
  init.header.frame_id = "map";
  init.header.stamp = ros::Time::now();
  init.pose.pose.position.x = 2.0;
  init.pose.pose.position.y = 2.0;
  init.pose.pose.orientation.w = 1.0;
  init.pose.covariance[0] = init.pose.covariance[7] = 0.01;
  init.pose.covariance[35] = 0.001;
  // With ~unknown_heading the filter ignores the yaw: give a wrong one (west) to show it.
  const bool unknown_heading = ros::NodeHandle("~").param("unknown_heading", false);
  if (unknown_heading) init.pose.pose.orientation.z = 1.0, init.pose.pose.orientation.w = 0.0;
  inputs.init_pub.publish(init);
  ASSERT_TRUE(waitFor([&] { return pose.msg != nullptr; }, 10)) << "no pdr/pose after initialpose";
  EXPECT_NEAR(pose.msg->pose.pose.position.x, 2.0, 0.1);
  EXPECT_EQ(pose.msg->header.frame_id, "map");
  ASSERT_TRUE(cloud.msg);
  EXPECT_EQ(cloud.msg->poses.size(), 2000u);
  {
    // Heading spread of the cloud: mean resultant length of the particle yaws.
    double c = 0.0, s = 0.0;
    for (const auto& p : cloud.msg->poses) {
      const double yaw = 2.0 * std::atan2(p.orientation.z, p.orientation.w);
      c += std::cos(yaw);
      s += std::sin(yaw);
    }
    const double r = std::hypot(c, s) / cloud.msg->poses.size();
    if (unknown_heading) {
      EXPECT_LT(r, 0.1) << "headings should be spread over the circle";
    } else {
      EXPECT_GT(r, 0.99);
    }
  }

  const ros::Time t0 = ros::Time::now();
  const ros::Time last = t0 + ros::Duration(0.5 * 10);
  walkEast(inputs.step_pub, t0, 10, 0.5);
  ASSERT_TRUE(waitFor([&] { return path.msg && path.msg->poses.size() == 11; }, 10))
      << "pdr/path has " << (path.msg ? path.msg->poses.size() : 0) << " poses";
  ASSERT_TRUE(waitFor([&] { return odom.count == 10; }, 10));
  EXPECT_NEAR(odom.msg->pose.pose.position.x, 5.0, 1e-9);
  EXPECT_EQ(odom.msg->header.frame_id, "odom");
  EXPECT_EQ(odom.msg->child_frame_id, "base_link");
  EXPECT_NEAR(pose.msg->pose.pose.position.x, 7.0, 0.6);
  EXPECT_NEAR(pose.msg->pose.pose.position.y, 2.0, 0.4);
  {
    // Walking east in the corridor: the estimate heads east (the west hypotheses hit x = 0).
    const auto& q = pose.msg->pose.pose.orientation;
    EXPECT_NEAR(2.0 * std::atan2(q.z, q.w), 0.0, 0.15);
  }
  EXPECT_EQ(pose.msg->header.stamp, last);
  EXPECT_GT(pose.msg->pose.covariance[0], 0.0);

  // tf: map -> odom dated ahead by transform_tolerance, and map -> base_link = the estimate.
  geometry_msgs::TransformStamped map_odom, odom_base;
  ASSERT_TRUE(waitFor(
      [&] {
        try {
          map_odom = buffer.lookupTransform("map", "odom", ros::Time(0));
          odom_base = buffer.lookupTransform("odom", "base_link", last);
          return map_odom.header.stamp >= last;
        } catch (const tf2::TransformException&) {
          return false;
        }
      },
      10))
      << "no tf map -> odom -> base_link";
  EXPECT_NEAR((map_odom.header.stamp - last).toSec(), 0.25, 1e-6);
  // The latest map -> odom composed with odom -> base_link at the step is the published estimate
  // (a lookup of map -> base_link at the step time would interpolate between two map -> odom).
  const double yaw = yawOf(map_odom.transform.rotation);
  const double bx = odom_base.transform.translation.x, by = odom_base.transform.translation.y;
  EXPECT_NEAR(map_odom.transform.translation.x + std::cos(yaw) * bx - std::sin(yaw) * by,
              pose.msg->pose.pose.position.x, 1e-6);
  EXPECT_NEAR(map_odom.transform.translation.y + std::sin(yaw) * bx + std::cos(yaw) * by,
              pose.msg->pose.pose.position.y, 1e-6);
  EXPECT_NEAR(odom_base.transform.translation.x, 5.0, 1e-9);
  EXPECT_NEAR(map_odom.transform.translation.x, 2.0, 0.6);

  // global_localization spreads the particles over the corridor.
  std_srvs::Empty srv;
  ASSERT_TRUE(ros::service::waitForService("global_localization", 5000));
  const int clouds = cloud.count;
  const int poses_before_global = pose.count;
  const geometry_msgs::PoseWithCovarianceStamped before_global = *pose.msg;
  ASSERT_TRUE(ros::service::call("global_localization", srv));
  ASSERT_TRUE(waitFor([&] { return cloud.count > clouds; }, 10));
  double min_x = 1e9, max_x = -1e9;
  for (const auto& p : cloud.msg->poses) {
    min_x = std::min(min_x, p.position.x);
    max_x = std::max(max_x, p.position.x);
    EXPECT_GT(p.position.y, 1.0);
    EXPECT_LT(p.position.y, 3.0);
  }
  EXPECT_LT(min_x, 2.0);
  EXPECT_GT(max_x, 18.0);

  // global_localization, then a new map (map_loader switched floors: the corridor again, with a
  // new stamp; the filter restarts around its estimate) change the estimate between steps. tf
  // already holds the last step's map -> odom at its stamp, and a tf2 buffer keeps the first
  // transform at a stamp: each change is a pdr/pose dated after the last one, and the newest
  // map -> odom composed with the newest odom -> base_link is that pose.
  auto floor_pub = nh.advertise<std_msgs::Int32>("floor", 1, true);
  const auto changedBetweenSteps = [&](const std::string& what, const int poses_before,
                                       const geometry_msgs::PoseWithCovarianceStamped& before) {
    expectNewPoseInTf(what, pose, poses_before, before, buffer);
  };
  changedBetweenSteps("global_localization", poses_before_global, before_global);
  {
    const auto before = *pose.msg;
    const int poses_before = pose.count;
    ASSERT_TRUE(waitFor([&] { return floor_pub.getNumSubscribers() > 0; }, 10));
    std_msgs::Int32 floor;
    floor.data = 1;
    floor_pub.publish(floor);
    changedBetweenSteps("a new map", poses_before, before);
  }
  {
    // A step stamped one transform_tolerance after the last: its own stamp is the one the last
    // step's map -> odom was dated ahead to. Not sent again (a listener would drop it).
    const int poses_before = pose.count;
    pdr_msgs::Step s;
    s.event.header.stamp = last + ros::Duration(0.25);
    s.event.index = 10;
    s.event.period = 0.25;
    s.event.heading_valid = true;
    s.event.heading_variance = 0.001;
    s.length = 0.3;
    s.length_variance = 0.0025;
    inputs.step_pub.publish(s);
    ASSERT_TRUE(waitFor([&] { return pose.count > poses_before; }, 10)) << "no pose for the step";
    waitFor([] { return false; }, 0.5);  // its transforms have reached the listener
  }
  EXPECT_TRUE(tf2_warnings.containing("TF_REPEATED_DATA").empty())
      << tf2_warnings.containing("TF_REPEATED_DATA").front();

  // ~smooth off: no smoothed track, neither at the steps nor when they stopped (the idle
  // publication would come within ~smooth_idle = 1 s), and no service to ask for one.
  waitFor([] { return false; }, 2.0);
  EXPECT_EQ(smoothed.count, 0) << "pdr/smoothed_path published without ~smooth";
  EXPECT_EQ(s5.getNumPublishers(), 0u);
  EXPECT_FALSE(ros::service::exists("publish_smoothed_path", false));
}

// A step that cannot be integrated (a NaN length or heading, a negative length: a replayed bag
// or another publisher) was taken by the filter and by dead_reckoning: the estimate and the
// odometry were NaN from then on, without a word. Both refuse it, count it in their diagnostics,
// and go on with the next step.
TEST(ParticleFilterNode, AStepThatCannotBeIntegratedIsRefusedAndCounted) {
  ros::NodeHandle nh;
  Latest<geometry_msgs::PoseWithCovarianceStamped> pose;
  Latest<nav_msgs::Odometry> odom;
  auto s1 = nh.subscribe("pdr/pose", 10, &decltype(pose)::cb, &pose);
  auto s2 = nh.subscribe("pdr/odom", 10, &decltype(odom)::cb, &odom);
  std::map<std::string, std::string> refused;  // node's task -> its count of refused steps
  auto s3 = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& st : m->status) {
          for (const auto& kv : st.values) {
            if (kv.key == "steps refused (not finite, negative length)")
              refused[st.name] = kv.value;
          }
        }
      });
  FilterInputs inputs(nh);
  ASSERT_TRUE(inputs.ready(2, 20)) << "the filter has no map or is not subscribed";
  // Stamps after those of any test before (their steps run ahead of the clock): no time reset.
  const ros::Time t0 = ros::Time::now() + ros::Duration(1000.0);
  inputs.initialPose(t0, 2.0);
  ASSERT_TRUE(waitFor([&] { return pose.msg && pose.msg->header.stamp == t0; }, 10))
      << "no pdr/pose after initialpose";
  ASSERT_TRUE(waitFor([&] { return s2.getNumPublishers() > 0; }, 10)) << "no pdr/odom";
  const int odom_before = odom.count;
  pdr_msgs::Step s;
  s.event.period = 0.5;
  s.event.heading_valid = true;
  s.length_variance = 0.0025;
  s.event.heading_variance = 0.001;
  const double bad[3][2] = {{NAN, 0.0}, {0.5, NAN}, {-0.5, 0.0}};  // length, heading
  for (int k = 0; k < 3; ++k) {
    s.event.header.stamp = t0 + ros::Duration(0.5 * (k + 1));
    s.event.index = k;
    s.length = bad[k][0];
    s.event.heading = bad[k][1];
    inputs.step_pub.publish(s);
  }
  s.event.header.stamp = t0 + ros::Duration(2.0);
  s.event.index = 3;
  s.length = 0.5;
  s.event.heading = 0.0;
  inputs.step_pub.publish(s);
  ASSERT_TRUE(waitFor([&] { return pose.msg->header.stamp == s.event.header.stamp; }, 10))
      << "no pdr/pose for the good step";
  ASSERT_TRUE(waitFor([&] { return odom.count == odom_before + 1; }, 10))
      << odom.count - odom_before << " odometry messages for one good step";
  EXPECT_TRUE(std::isfinite(pose.msg->pose.pose.position.x)) << pose.msg->pose.pose.position.x;
  // One 0.5 m step from (2, 2) (in any direction: the unknown_heading variant runs this too).
  EXPECT_LT(std::hypot(pose.msg->pose.pose.position.x - 2.0, pose.msg->pose.pose.position.y - 2.0),
            0.8);
  EXPECT_TRUE(std::isfinite(odom.msg->pose.pose.position.x)) << odom.msg->pose.pose.position.x;
  // Both nodes' diagnostics (published every second) come to count the three.
  waitFor(
      [&] {
        return refused.size() == 2 && std::all_of(refused.begin(), refused.end(),
                                                  [](auto& kv) { return kv.second == "3"; });
      },
      10);
  ASSERT_EQ(refused.size(), 2u);
  for (const auto& [task, count] : refused) EXPECT_EQ(count, "3") << task;
}

// Runs a node by itself (at most 30 s) and returns its exit status (-1 if it did not exit),
// its output in *out.
int runToExit(const std::string& command, std::string* out) {
  FILE* pipe = popen(("timeout 30 " + command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buf[512];
  out->clear();
  while (std::fgets(buf, sizeof buf, pipe)) *out += buf;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The node started by itself (its own name, so its private parameters are its own) with a bad
// ~smooth or stairs parameter: it exits 1 naming the parameter, its value and the range.
TEST(ParticleFilterNode, BadSmoothParametersStopTheNodeNamingThem) {
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"__name:=bad_pf1 _smooth:=1", "parameter /bad_pf1/smooth has the wrong type"},
      {"__name:=bad_pf2 _smooth:=true _smooth_period:=-1",
       "parameter /bad_pf2/smooth_period = -1 is outside [0, 86400]"},
      {"__name:=bad_pf3 _smooth:=true _smooth_idle:=4000",
       "parameter /bad_pf3/smooth_idle = 4000 is outside [0, 3600]"},
      {"__name:=bad_pf4 _smooth_idle:=soon", "parameter /bad_pf4/smooth_idle has the wrong type"},
      // The steps on stairs (~barometer, climb_detector.h).
      {"__name:=bad_pf5 _barometer:=true _climb_window:=0",
       "parameter /bad_pf5/climb_window = 0 is outside (0, 60]"},
      {"__name:=bad_pf6 _climb_rate_threshold:=-0.1",
       "parameter /bad_pf6/climb_rate_threshold = -0.1 is outside (0, 10)"},
      {"__name:=bad_pf7 _climb_length_sigma:=20",
       "parameter /bad_pf7/climb_length_sigma = 20 is outside [0, 10]"},
      {"__name:=bad_pf8 _air_temperature:=60",
       "parameter /bad_pf8/air_temperature = 60 is outside (-50, 60)"},
  };
  for (const Case& c : cases) {
    std::string out;
    EXPECT_EQ(runToExit(PDR_PARTICLE_FILTER_EXE " " + c.args, &out), 1) << c.args << ": " << out;
    EXPECT_NE(out.find(c.expect), std::string::npos) << c.args << ": " << out;
  }
}

// An empty tf frame was taken by each node, which then sent its map, odometry and transforms
// without a frame (every tf listener refusing them, naming no parameter): each exits 1 naming it.
TEST(ParticleFilterNode, EmptyFramesStopTheNodesNamingThem) {
  struct Case {
    std::string exe, node, frame;
  };
  const Case cases[] = {
      {PDR_PARTICLE_FILTER_EXE, "frameless_pf1", "global_frame_id"},
      {PDR_PARTICLE_FILTER_EXE, "frameless_pf2", "odom_frame_id"},
      {PDR_DEAD_RECKONING_EXE, "frameless_dr1", "odom_frame"},
      {PDR_DEAD_RECKONING_EXE, "frameless_dr2", "base_frame"},
      {PDR_MAP_LOADER_EXE, "frameless_map", "frame_id"},
  };
  for (const Case& c : cases) {
    const std::string param = "/" + c.node + "/" + c.frame;
    ros::param::set(param, std::string());
    std::string out;
    EXPECT_EQ(
        runToExit(c.exe + " __name:=" + c.node + " _map_file:=" PDR_TEST_DATA_DIR "/corridor.yaml",
                  &out),
        1)
        << param << ": " << out;
    EXPECT_NE(out.find("parameter " + param + " is empty (allowed: a non-empty tf frame name)"),
              std::string::npos)
        << param << ": " << out;
  }
}

TEST(ParticleFilterNode, TimeGoingBackRestartsTheFilterAsAtTheStart) {
  ros::NodeHandle nh;
  // The start pose is latched, and this test may connect while it is queued: counted once.
  pdr_localization::testing::Published<geometry_msgs::PoseWithCovarianceStamped> published;
  std::vector<geometry_msgs::PoseWithCovarianceStamped>& poses = published.msgs;
  nav_msgs::Path::ConstPtr path, smoothed;
  auto pose_sub = nh.subscribe("pdr/pose", 100, &decltype(published)::cb, &published);
  auto path_sub = nh.subscribe<nav_msgs::Path>("pdr/path", 10, [&](const auto& m) { path = m; });
  auto smoothed_sub =
      nh.subscribe<nav_msgs::Path>("pdr/smoothed_path", 10, [&](const auto& m) { smoothed = m; });
  auto step_pub = nh.advertise<pdr_msgs::Step>("pdr/steps", 100);
  // The latched start pose (~initial_mode pose, once the map is in).
  ASSERT_TRUE(waitFor([&] { return !poses.empty() && step_pub.getNumSubscribers() > 0; }, 30))
      << "no pdr/pose from the initial mode";
  ASSERT_EQ(poses.size(), 1u);
  if (published.repeats > 0) std::printf("[ INFO ] the latched start pose arrived twice\n");
  const geometry_msgs::PoseWithCovarianceStamped start = poses.front();
  EXPECT_NEAR(start.pose.pose.position.x, 2.0, 0.1);

  const ros::Time t0 = ros::Time::now() + ros::Duration(1.0);
  const int kSteps = 8;
  walkEast(step_pub, t0, kSteps, 0.6);
  ASSERT_TRUE(waitFor([&] { return poses.size() == 1u + kSteps; }, 10)) << poses.size();
  const std::vector<geometry_msgs::PoseWithCovarianceStamped> first(poses.begin() + 1, poses.end());
  EXPECT_NEAR(first.back().pose.pose.position.x, 2.0 + 0.6 * kSteps, 0.5);
  ASSERT_TRUE(
      waitFor([&] { return path && smoothed && smoothed->poses.size() == 1u + kSteps; }, 10));
  poses.clear();

  // The loop: the same steps with the same stamps, now before the last one.
  walkEast(step_pub, t0, kSteps, 0.6);
  ASSERT_TRUE(waitFor(
      [&] { return !poses.empty() && poses.back().header.stamp == first.back().header.stamp; }, 10))
      << poses.size() << " poses";
  waitFor([] { return false; }, 0.5);
  // One pose per step, as in the first pass...
  ASSERT_GE(poses.size(), static_cast<std::size_t>(kSteps));
  const std::size_t off = poses.size() - kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const auto& again = poses[off + k];
    EXPECT_EQ(again.header.stamp, first[k].header.stamp) << k;
    EXPECT_NEAR(again.pose.pose.position.x, first[k].pose.pose.position.x, 1e-9) << k;
    EXPECT_NEAR(again.pose.pose.position.y, first[k].pose.pose.position.y, 1e-9) << k;
    EXPECT_NEAR(again.pose.covariance[0], first[k].pose.covariance[0], 1e-12) << k;
  }
  // ...after the restart's start pose, dated at the first step's beginning.
  ASSERT_EQ(poses.size(), 1u + kSteps);
  EXPECT_NEAR(poses.front().pose.pose.position.x, start.pose.pose.position.x, 1e-9);
  EXPECT_NEAR(poses.front().pose.pose.position.y, start.pose.pose.position.y, 1e-9);
  EXPECT_EQ(poses.front().header.stamp, t0);
  // The paths hold the new pass only, in stamp order.
  ASSERT_TRUE(waitFor(
      [&] {
        return path && path->poses.back().header.stamp == first.back().header.stamp &&
               path->poses.size() == 1u + kSteps;
      },
      10))
      << "pdr/path has " << path->poses.size() << " poses";
  ASSERT_TRUE(waitFor([&] { return smoothed->poses.size() == 1u + kSteps; }, 10))
      << "pdr/smoothed_path has " << smoothed->poses.size() << " poses";
  for (const nav_msgs::Path::ConstPtr& p : {path, smoothed}) {
    // (The smoothed track is dated through double seconds: to about 0.2 us at epoch stamps.)
    EXPECT_NEAR((p->poses.front().header.stamp - t0).toSec(), 0.0, 1e-6);
    for (std::size_t k = 1; k < p->poses.size(); ++k)
      EXPECT_GT(p->poses[k].header.stamp, p->poses[k - 1].header.stamp) << k;
    EXPECT_NEAR(p->poses.front().pose.position.x, 2.0, 0.3);
  }
}

// particle_filter_long_stand.test (use_sim_time, the tf timer at 10 Hz, this test's /clock):
// after the walker stood still 12 s (longer than a tf2 buffer's 10 s cache), global_localization,
// a floor switch and an initialpose stamped now (as rviz does) each show at once in the newest
// map -> odom, before the timer's next tick (the clock frozen); then a step, and a bag that loops
// (the clock and the steps back 36 s, the same stamps again): the listener logs neither
// TF_OLD_DATA nor TF_REPEATED_DATA. The estimate used to be dated 1 ns after the last step, 12 s
// before the map -> odom the timer had sent: dropped as TF_OLD_DATA, the old correction kept.
TEST(ParticleFilterNode, LongStandThenReestimatesShowAtOnce) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::Time::isSimTime()) << "run by particle_filter_long_stand.test (use_sim_time)";
  pdr_localization::testing::SimClock clock(nh, ros::Time(1000.0));
  Latest<geometry_msgs::PoseWithCovarianceStamped> pose;
  Latest<nav_msgs::Odometry> odom;
  auto s1 = nh.subscribe("pdr/pose", 10, &decltype(pose)::cb, &pose);
  auto s2 = nh.subscribe("pdr/odom", 10, &decltype(odom)::cb, &odom);
  pdr_localization::testing::ConsoleBridgeRecorder tf2_warnings;  // before the listener
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  FilterInputs inputs(nh);
  ASSERT_TRUE(inputs.ready(2, 30)) << "the filter has no map or is not subscribed";
  auto floor_pub = nh.advertise<std_msgs::Int32>("floor", 1, true);
  ASSERT_TRUE(waitFor([&] { return floor_pub.getNumSubscribers() > 0; }, 10));
  ASSERT_TRUE(ros::service::waitForService("global_localization", 5000));

  // The clock frozen from here on, set by the test: this process sees each time it sets.
  clock.freeze();
  const auto setClock = [&](const ros::Time& t) {
    clock.set(t);
    ASSERT_TRUE(waitFor([&] { return ros::Time::now() == t; }, 10));
  };
  const ros::Time t0(std::ceil(clock.now().toSec()) + 1.0);
  setClock(t0);
  inputs.initialPose(t0, 2.0);
  ASSERT_TRUE(waitFor([&] { return pose.msg && pose.msg->header.stamp == t0; }, 10));
  // Four steps, 2 s, stamped after the clock: the timer does not tick in between.
  walkEast(inputs.step_pub, t0, 4, 0.5);
  ASSERT_TRUE(waitFor([&] { return pose.msg->header.stamp == t0 + ros::Duration(2.0); }, 10));
  ASSERT_TRUE(waitFor([&] { return odom.count == 4; }, 10));
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(tfReaches(buffer, pose.msg->pose.pose, x, y)) << x << ", " << y;

  // Standing still 12 s: the tf timer re-sends map -> odom at now + transform_tolerance (0.25 s).
  const auto stand = [&] {
    const ros::Time until = clock.now() + ros::Duration(12.0);
    setClock(until);
    ASSERT_TRUE(waitFor(
        [&] {
          try {
            return buffer.lookupTransform("map", "odom", ros::Time(0)).header.stamp >=
                   until + ros::Duration(0.25);
          } catch (const tf2::TransformException&) {
            return false;
          }
        },
        10))
        << "the tf timer did not re-send map -> odom after the clock went to " << until;
  };
  // Each re-estimate moves the estimate; tf's newest map -> base_link is the new pose at once.
  const auto showsAtOnce = [&](const std::string& what, const std::function<void()>& change) {
    const geometry_msgs::PoseWithCovarianceStamped before = *pose.msg;
    const int poses_before = pose.count;
    change();
    expectNewPoseInTf(what, pose, poses_before, before, buffer);
  };
  stand();
  showsAtOnce("global_localization after 12 s", [] {
    std_srvs::Empty srv;
    ASSERT_TRUE(ros::service::call("global_localization", srv));
  });
  stand();
  showsAtOnce("a floor switch after 12 s", [&] {
    std_msgs::Int32 floor;
    floor.data = 1;
    floor_pub.publish(floor);
  });
  stand();
  showsAtOnce("initialpose stamped now after 12 s",
              [&] { inputs.initialPose(ros::Time::now(), 12.0); });
  {
    // A step whose message comes after the timer re-sent the old estimate at its stamp +
    // transform_tolerance (the clock at the step's end): the step's estimate is the newest.
    const int poses_before = pose.count;
    const ros::Time last = ros::Time::now();
    setClock(last + ros::Duration(0.5));
    walkEast(inputs.step_pub, last, 1, 0.5);
    ASSERT_TRUE(waitFor([&] { return pose.count > poses_before && odom.count == 5; }, 10));
    EXPECT_TRUE(tfReaches(buffer, pose.msg->pose.pose, x, y))
        << "the step after: tf's newest map -> base_link is (" << x << ", " << y << ")";
  }

  // The bag loops: the clock goes back to the first pass's last step and the same steps come
  // again, the filter waiting for an initialpose after the first one (~initial_mode wait). The
  // listener cleared its buffer when its clock went back; the filter forgot the stamps it sent.
  setClock(t0 + ros::Duration(2.0));
  walkEast(inputs.step_pub, t0, 1, 0.5);
  ASSERT_TRUE(waitFor([&] { return odom.count == 6; }, 10));
  const int poses_before_loop = pose.count;
  inputs.initialPose(t0 + ros::Duration(0.6), 2.5);
  ASSERT_TRUE(waitFor([&] { return pose.count > poses_before_loop; }, 10));
  {
    const int poses_before = pose.count;
    walkEast(inputs.step_pub, t0 + ros::Duration(0.5), 3, 0.5);  // the first pass's steps 2-4
    ASSERT_TRUE(waitFor([&] { return pose.count == poses_before + 3 && odom.count == 9; }, 10));
    EXPECT_EQ(pose.msg->header.stamp, t0 + ros::Duration(2.0));
    EXPECT_TRUE(tfReaches(buffer, pose.msg->pose.pose, x, y)) << "the loop's last step";
  }
  for (const char* w : {"TF_OLD_DATA", "TF_REPEATED_DATA"}) {
    EXPECT_TRUE(tf2_warnings.containing(w).empty()) << tf2_warnings.containing(w).front();
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_particle_filter_node");
  return RUN_ALL_TESTS();
}
