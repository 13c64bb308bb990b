// Offline equals live: one simulated lap of the loop (the paper's sensor errors) goes through the
// live nodes (attitude_node, step_node, step_length_node, particle_filter with seed 7, started by
// offline_equals_live.test) and through pdr_offline with the same parameters and seed. Both chain
// the same cores (OfflineRunner reproduces each message hop), so the steps must be the same ones
// (count, stamps, lengths, headings) and the final pose the same. The filter takes the magnetic
// field as a heading observation on both sides: imu/mag reaches step_node beside imu/data (which
// comes later, through attitude_node), so the pose agrees only if each step's field direction is
// the same as offline.
// Tolerances: every message field is float64 and the cores are deterministic, so live and
// offline agree bit for bit; what is left is the CSV's 12 significant digits (1e-10 m on this
// 40 m floor, 1e-9 s on 10^2 s stamps, 1e-12 m on a step length): 1e-8 m / 1e-8 s / 1e-10 m leave
// a margin over that rounding and nothing else.
// With the test's ~smooth (offline_equals_live_smooth.test: the node's ~smooth on, pdr_offline
// --smooth): also the live pdr/smoothed_path once the input has stopped equals smoothed.csv (same
// tolerances; its stamps are the steps' through double seconds, to 1 us), the paths published
// during the walk are the dated track so far and come at most once per ~smooth_period of step
// time, and the service publish_smoothed_path publishes it again.
// With the test's ~building (offline_equals_live_building.test: launch/pipeline.launch with
// building:=, the heading unknown at the start): pdr_offline runs with ~explicit_options (the
// file's constants written out as options) and the live steps and pose must equal that run's;
// pdr_offline --building must give the same steps.csv and poses.csv, byte for byte. With the
// test's ~applied (a dict of parameter names, nested as on the server, and the file's values
// written out by hand): once the nodes are up, the server shows each value (the nodes write what
// they took from the file onto their private parameters). ~folder names the run's folder (the
// same .test with nodelets:=true runs beside the one with separate processes).
// With the test's ~barometer (offline_equals_live_barometer.test: floor_tracker beside the chain,
// particle_filter on maps/exhibition_hall_2floors.bt): pdr_sim's two_floors walk, its
// imu/pressure published too, and pdr_offline --barometer; the floor switch must come on the same
// pressure sample and the steps and final pose (on the upper floor's slice) must be the same. The
// live chain's hops run concurrently, so the test lets it drain (1 s) before and after the
// pressure sample at which pdr_offline switched: live, the switch then falls between the same two
// steps as offline (pressures go out before an IMU sample of the same stamp, as offline). With
// both (offline_equals_live_barometer_smooth.test): the smoothed path across the floor change
// (map_switch redraw: the track before it smoothed up to the switch, StepStamps::redrawn) equals
// pdr_offline --barometer --smooth's smoothed.csv; the test's ~map_switch (keep there: the
// lineage goes on through the switch) is given to pdr_offline as the launch gives it to the node.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/Int32.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ros_wait.h"

namespace {

std::vector<std::vector<double>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) row.push_back(std::strtod(f.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

int run(const std::string& cmd) {
  const int status = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using pdr_localization::testing::waitFor;

// Every leaf of `expected` against the server's parameter `name` + its keys: numbers within
// 1e-12, flags and words equal.
void expectOnServer(XmlRpc::XmlRpcValue expected, const std::string& name) {
  using V = XmlRpc::XmlRpcValue;
  if (expected.getType() == V::TypeStruct) {
    for (auto& entry : expected) expectOnServer(entry.second, name + "/" + entry.first);
    return;
  }
  V got;
  if (!ros::param::get(name, got)) {
    ADD_FAILURE() << "parameter " << name << " is not on the server";
    return;
  }
  const auto number = [](V& v) {
    return v.getType() == V::TypeInt ? static_cast<double>(static_cast<int>(v))
                                     : static_cast<double>(v);
  };
  if (expected.getType() == V::TypeDouble || expected.getType() == V::TypeInt) {
    ASSERT_TRUE(got.getType() == V::TypeDouble || got.getType() == V::TypeInt) << name;
    EXPECT_NEAR(number(got), number(expected), 1e-12) << name;
  } else {
    EXPECT_EQ(got.toXml(), expected.toXml()) << name;
  }
}

// The node names subscribed to `topic` according to the master.
int subscriberCount(const std::string& topic) {
  XmlRpc::XmlRpcValue req, res, payload;
  req[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", req, res, payload, true)) return 0;
  const std::string resolved = ros::names::resolve(topic);
  XmlRpc::XmlRpcValue& subs = payload[1];
  for (int k = 0; k < subs.size(); ++k) {
    if (static_cast<std::string>(subs[k][0]) == resolved) return subs[k][1].size();
  }
  return 0;
}

TEST(OfflineEqualsLive, SameStepsAndFinalPose) {
  const bool smooth = ros::NodeHandle("~").param("smooth", false);
  const std::string building = ros::NodeHandle("~").param("building", std::string());
  const bool barometer = ros::NodeHandle("~").param("barometer", false);
  std::string explicit_options = ros::NodeHandle("~").param("explicit_options", std::string());
  std::replace(explicit_options.begin(), explicit_options.end(), '\n', ' ');
  // A folder per variant: the rostests may run at once, and a run without --smooth removes the
  // smoothed.csv the other left in a shared folder.
  const std::string folder = ros::NodeHandle("~").param("folder", std::string());
  const std::string dir =
      ::testing::TempDir() + (!folder.empty()    ? folder
                              : smooth           ? "offline_equals_live_smooth"
                              : barometer        ? "offline_equals_live_barometer"
                              : building.empty() ? "offline_equals_live"
                                                 : "offline_equals_live_building");
  ASSERT_EQ(run("mkdir -p " + dir), 0);
  const std::string bag_path = dir + (barometer ? "/two_floors.bag" : "/loop.bag");
  ASSERT_EQ(run(std::string(PDR_SIMULATE_EXE) + " --scenario " +
                (barometer ? "two_floors" : "loop") + " --seed 3 --out " + bag_path),
            0);
  const std::string common =
      std::string(PDR_OFFLINE_EXE) + " --input " + bag_path + " --format bag --map " +
      PDR_MAPS_DIR +
      (barometer ? "/exhibition_hall_2floors.bt --floor-bounds 0,4,8" : "/exhibition_hall.yaml") +
      " --particles 2000 --seed 7";
  if (barometer) {
    const std::string map_switch = ros::NodeHandle("~").param("map_switch", std::string("redraw"));
    ASSERT_EQ(run(common + " --out " + dir + "/offline --initial-pose 14,13.7,3.14159 --barometer" +
                  " --map-switch " + map_switch + (smooth ? " --smooth" : "")),
              0);
  } else if (building.empty()) {
    ASSERT_EQ(run(common + " --out " + dir +
                  "/offline --initial-pose 20,3,1.5708 --mag-observation 1.5708,0.5" +
                  (smooth ? " --smooth" : "")),
              0);
  } else {
    ASSERT_FALSE(explicit_options.empty()) << "~building needs ~explicit_options";
    ASSERT_EQ(run(common + " --out " + dir + "/offline --initial-pose 20,3 " + explicit_options),
              0);
    ASSERT_EQ(run(common + " --out " + dir + "/offline_building --initial-pose 20,3 --building " +
                  building),
              0);
    for (const char* file : {"/steps.csv", "/poses.csv"}) {
      EXPECT_EQ(run("cmp " + dir + "/offline" + file + " " + dir + "/offline_building" + file), 0)
          << "pdr_offline --building " << building << " and " << explicit_options << ": " << file
          << " differs";
    }
  }
  // The field direction of each offline step (steps.csv has no column for it): result.bag.
  std::vector<pdr_msgs::Step> off_bag_steps;
  {
    rosbag::Bag result(dir + "/offline/result.bag", rosbag::bagmode::Read);
    for (const auto& m : rosbag::View(result, rosbag::TopicQuery("pdr/steps"))) {
      if (auto s = m.instantiate<pdr_msgs::Step>()) off_bag_steps.push_back(*s);
    }
  }
  const auto off_steps = readCsv(dir + "/offline/steps.csv");
  const auto off_poses = readCsv(dir + "/offline/poses.csv");
  ASSERT_GT(off_steps.size(), barometer ? 60u : 100u)
      << "the lap has about 139 steps, the two-floor walk 70";
  // The offline floor switch: the stamp of result.bag's floor 1 (the pressure sample's).
  double off_switch = -1.0;
  if (barometer) {
    rosbag::Bag result(dir + "/offline/result.bag", rosbag::bagmode::Read);
    for (const auto& m : rosbag::View(result, rosbag::TopicQuery("floor"))) {
      auto f = m.instantiate<std_msgs::Int32>();
      if (f && f->data == 1 && off_switch < 0.0) off_switch = m.getTime().toSec();
    }
    ASSERT_GT(off_switch, 0.0) << "pdr_offline --barometer did not switch to floor 1";
    ASSERT_EQ(off_poses.back().back(), 1.0) << "poses.csv's floor at the end";
  }
  ASSERT_EQ(off_poses.size(), off_steps.size() + 1);

  ros::NodeHandle nh;
  std::vector<nav_msgs::Path> smoothed_paths;
  auto smoothed_sub = nh.subscribe<nav_msgs::Path>(
      "pdr/smoothed_path", 100,
      [&](const nav_msgs::Path::ConstPtr& m) { smoothed_paths.push_back(*m); });
  std::vector<pdr_msgs::Step> live_steps;
  geometry_msgs::PoseWithCovarianceStamped last_pose;
  int poses = 0, oriented = 0;
  auto step_sub = nh.subscribe<pdr_msgs::Step>(
      "pdr/steps", 1000, [&](const pdr_msgs::Step::ConstPtr& m) { live_steps.push_back(*m); });
  auto pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pdr/pose", 1000, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        last_pose = *m;
        ++poses;
      });
  auto imu_sub = nh.subscribe<sensor_msgs::Imu>(
      "imu/data", 20000, [&](const sensor_msgs::Imu::ConstPtr&) { ++oriented; });
  // The floors floor_tracker published, each change once (roscpp may hand the latched start
  // floor over twice, see ros_wait.h).
  std::vector<int> live_floors;
  auto floor_sub =
      nh.subscribe<std_msgs::Int32>("floor", 10, [&](const std_msgs::Int32::ConstPtr& m) {
        if (live_floors.empty() || live_floors.back() != m->data) live_floors.push_back(m->data);
      });
  auto pressure_pub = nh.advertise<sensor_msgs::FluidPressure>("imu/pressure", 20000);
  auto pub = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 20000);
  auto mag_pub = nh.advertise<sensor_msgs::MagneticField>("imu/mag", 20000);
  // The whole chain connected: attitude_node, step_node (+ us) on imu/data, step_length_node on
  // pdr/step_events, particle_filter (+ us) on pdr/steps.
  ASSERT_TRUE(waitFor(
      [&] {
        return pub.getNumSubscribers() >= 1 && mag_pub.getNumSubscribers() >= 1 &&
               subscriberCount("imu/data") >= 2 && subscriberCount("pdr/step_events") >= 1 &&
               subscriberCount("pdr/steps") >= 2 &&
               (!barometer || (pressure_pub.getNumSubscribers() >= 1 && !live_floors.empty()));
      },
      60))
      << "the live nodes did not come up";
  ASSERT_TRUE(waitFor([&] { return poses >= 1; }, 20)) << "no initial pdr/pose (latched)";
  XmlRpc::XmlRpcValue applied;
  if (ros::NodeHandle("~").getParam("applied", applied)) expectOnServer(applied, "");
  ros::WallDuration(1.0).sleep();  // the subscriber links of the nodes among themselves
  const int initial_poses = poses;

  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  int published = 0;
  const std::vector<std::string> topics = {"imu/data_raw", "imu/mag"};
  int mags = 0;
  // The pressures (with ~barometer), each published before the first IMU sample stamped at or
  // after it, as pdr_offline feeds them; around the one that switched offline the chain drains.
  std::vector<sensor_msgs::FluidPressure> pressures;
  if (barometer) {
    for (const auto& m : rosbag::View(bag, rosbag::TopicQuery("imu/pressure"))) {
      if (auto p = m.instantiate<sensor_msgs::FluidPressure>()) pressures.push_back(*p);
    }
  }
  std::size_t next_pressure = 0;
  ros::Time live_switch_stamp;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics))) {
    if (auto field = m.instantiate<sensor_msgs::MagneticField>()) {
      mag_pub.publish(*field);
      ++mags;
      continue;
    }
    auto imu = m.instantiate<sensor_msgs::Imu>();
    if (!imu) continue;
    while (next_pressure < pressures.size() &&
           pressures[next_pressure].header.stamp <= imu->header.stamp) {
      const sensor_msgs::FluidPressure& p = pressures[next_pressure++];
      const bool switching = std::abs(p.header.stamp.toSec() - off_switch) < 1e-6;
      if (switching) waitFor([] { return false; }, 1.0);  // every step so far reaches the filter
      pressure_pub.publish(p);
      if (switching) {
        live_switch_stamp = p.header.stamp;
        waitFor([&] { return live_floors.size() >= 2; }, 5.0);
        waitFor([] { return false; }, 1.0);  // the filter's floor callback runs
      }
    }
    pub.publish(*imu);
    ++published;
    // About 5x real time: far below what the nodes handle, so no queue ever overflows.
    if (published % 10 == 0) {
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
  }
  ASSERT_TRUE(waitFor(
      [&] {
        return live_steps.size() >= off_steps.size() &&
               poses - initial_poses >= static_cast<int>(off_steps.size());
      },
      30))
      << "live: " << live_steps.size() << " steps, offline: " << off_steps.size();
  waitFor([] { return false; }, 1.0);  // anything late would be an extra step
  ASSERT_GT(oriented, published - 200) << "imu/data lost messages: not a fair comparison";

  ASSERT_GT(mags, published - 10) << "the simulated bag has a magnetometer";

  if (barometer) {
    ASSERT_EQ(live_floors.size(), 2u) << "live floor_tracker: the start floor, then one change";
    EXPECT_EQ(live_floors.front(), 0);
    EXPECT_EQ(live_floors.back(), 1);
    EXPECT_FALSE(live_switch_stamp.isZero()) << "no pressure sample at the offline switch";
  }
  ASSERT_EQ(live_steps.size(), off_steps.size());
  ASSERT_EQ(off_bag_steps.size(), off_steps.size());
  for (std::size_t k = 0; k < off_steps.size(); ++k) {
    const auto& l = live_steps[k];
    // The field points north, the walker's start heading (pi/2 in the map): 0 in the heading
    // frame, which starts at 0, up to the gyro's drift and the field noise. (With the building's
    // magnetic start heading the frame is another; the offline comparison below holds.)
    EXPECT_TRUE(l.event.field_valid) << "step " << k;
    if (building.empty() && !barometer) {
      EXPECT_NEAR(std::remainder(l.event.field_yaw, 2.0 * M_PI), 0.0, 0.2) << "step " << k;
    }
    if (k < off_bag_steps.size()) {
      EXPECT_NEAR(l.event.field_yaw, off_bag_steps[k].event.field_yaw, 1e-10) << "step " << k;
    }
    EXPECT_NEAR(l.event.header.stamp.toSec(), off_steps[k][0], 1e-8) << "step " << k;
    EXPECT_NEAR(l.length, off_steps[k][1], 1e-10) << "step " << k;
    EXPECT_NEAR(l.event.frequency, off_steps[k][2], 1e-10) << "step " << k;
    if (l.event.heading_valid) {
      EXPECT_NEAR(l.event.heading, off_steps[k][4], 1e-10) << "step " << k;
    }
  }
  const auto& fin = off_poses.back();
  const double yaw = tf2::getYaw(last_pose.pose.pose.orientation);
  std::printf(
      "[ FIGURE ] offline vs live%s, %s seed 3, 2000 particles seed 7: %zu steps "
      "each, final pose live (%.6f, %.6f) offline (%.6f, %.6f), difference %.3g m\n",
      building.empty() ? (barometer ? " (barometer)" : "")
                       : (" (building file, " + folder + ")").c_str(),
      barometer ? "two_floors" : "loop lap", live_steps.size(), last_pose.pose.pose.position.x,
      last_pose.pose.pose.position.y, fin[1], fin[2],
      std::hypot(last_pose.pose.pose.position.x - fin[1], last_pose.pose.pose.position.y - fin[2]));
  EXPECT_NEAR(last_pose.pose.pose.position.x, fin[1], 1e-8);
  EXPECT_NEAR(last_pose.pose.pose.position.y, fin[2], 1e-8);
  EXPECT_NEAR(std::remainder(yaw - fin[3], 2.0 * M_PI), 0.0, 1e-8);
  EXPECT_NEAR(last_pose.pose.covariance[0], fin[4], 1e-8);
  if (!smooth) {
    EXPECT_TRUE(smoothed_paths.empty()) << "pdr/smoothed_path published without ~smooth";
    return;
  }

  // The input has stopped: within ~smooth_idle (+ the idle timer's quarter period) the node
  // publishes the whole walk's smoothed track.
  const auto off_smoothed = readCsv(dir + "/offline/smoothed.csv");
  ASSERT_EQ(off_smoothed.size(), off_steps.size() + 1);
  ASSERT_TRUE(waitFor(
      [&] {
        return !smoothed_paths.empty() && smoothed_paths.back().poses.size() == off_smoothed.size();
      },
      20))
      << "no pdr/smoothed_path of " << off_smoothed.size() << " poses after the input stopped";
  const nav_msgs::Path fin_smoothed = smoothed_paths.back();
  EXPECT_EQ(fin_smoothed.header.frame_id, "map");
  double max_from_causal = 0.0;
  for (std::size_t k = 0; k < off_smoothed.size(); ++k) {
    const auto& p = fin_smoothed.poses[k];
    EXPECT_NEAR(p.pose.position.x, off_smoothed[k][1], 1e-8) << "pose " << k;
    EXPECT_NEAR(p.pose.position.y, off_smoothed[k][2], 1e-8) << "pose " << k;
    EXPECT_NEAR(std::remainder(tf2::getYaw(p.pose.orientation) - off_smoothed[k][3], 2.0 * M_PI),
                0.0, 1e-8)
        << "pose " << k;
    // Pose 0 is the initialisation: dated when the node started, offline by the first sample.
    if (k > 0) {
      EXPECT_NEAR(p.header.stamp.toSec(), off_smoothed[k][0], 1e-6) << "pose " << k;
      EXPECT_NEAR((p.header.stamp - live_steps[k - 1].event.header.stamp).toSec(), 0.0, 1e-6)
          << "pose " << k;
    }
    max_from_causal = std::max(max_from_causal, std::hypot(off_smoothed[k][1] - off_poses[k][1],
                                                           off_smoothed[k][2] - off_poses[k][2]));
  }
  // Not the causal track under another name.
  EXPECT_GT(max_from_causal, 1e-3);

  // During the walk: each path is the dated track up to a step (one pose per step so far), and
  // a recomputation came at the first step at least ~smooth_period of step time after the one
  // before (or earlier: when no step came for ~smooth_idle wall seconds, rare at this rate).
  const double period = ros::NodeHandle("~").param("smooth_period", 10.0);
  const double walk =
      (live_steps.back().event.header.stamp - live_steps.front().event.header.stamp).toSec();
  int during = 0;
  bool have_previous = false;
  ros::Time previous;
  for (const nav_msgs::Path& path : smoothed_paths) {
    ASSERT_FALSE(path.poses.empty());
    const std::size_t n = path.poses.size();
    ASSERT_LE(n, off_smoothed.size());
    if (n == 1) continue;  // the initialisation's
    ++during;
    const ros::Time at = live_steps[n - 2].event.header.stamp;
    EXPECT_NEAR((path.poses.back().header.stamp - at).toSec(), 0.0, 1e-6) << "path " << during;
    EXPECT_EQ(path.header.stamp, path.poses.back().header.stamp);
    if (have_previous) {
      // No step between the two was due (one period after the previous) without triggering.
      for (const auto& st : live_steps) {
        const ros::Time t = st.event.header.stamp;
        if (t > previous && t < at) {
          EXPECT_LT((t - previous).toSec(), period + 1e-6)
              << "a step at " << t << " was due but no path came until " << at;
        }
      }
    }
    previous = at;
    have_previous = true;
  }
  std::printf(
      "[ FIGURE ] smoothed path, %zu poses, equal to smoothed.csv; up to %.2f m from the causal "
      "track; %d publications during a %.1f s walk of %zu steps (period %.1f s)\n",
      fin_smoothed.poses.size(), max_from_causal, during, walk, live_steps.size(), period);
  EXPECT_LT(during, static_cast<int>(off_steps.size()) / 5) << "recomputed far too often";

  // The service publishes it again (no step since: the same track).
  ASSERT_TRUE(ros::service::waitForService("publish_smoothed_path", 5000));
  std_srvs::Trigger trigger;
  const std::size_t before = smoothed_paths.size();
  ASSERT_TRUE(ros::service::call("publish_smoothed_path", trigger));
  EXPECT_TRUE(trigger.response.success) << trigger.response.message;
  ASSERT_TRUE(waitFor([&] { return smoothed_paths.size() > before; }, 10));
  ASSERT_EQ(smoothed_paths.back().poses.size(), fin_smoothed.poses.size());
  for (std::size_t k = 0; k < fin_smoothed.poses.size(); ++k) {
    EXPECT_EQ(smoothed_paths.back().poses[k].pose.position.x,
              fin_smoothed.poses[k].pose.position.x);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_offline_equals_live");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
