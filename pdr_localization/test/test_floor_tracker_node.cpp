// rostest: floor_tracker on a simulated climb of one storey in the two-floor exhibition hall
// (floor_bounds [0, 4, 8]): FluidPressure messages of the isothermal column at 20 degC with
// BMP280-class noise, stamped 25 Hz and sent 10 times faster than that. `floor` goes 0 -> 1 and
// map_loader (subscribed to `floor`) publishes the upper floor's map. Then the late comers: a
// subscriber (rviz, a node restarted) that connects after the change learns the current floor
// and map (both latched), and a particle_filter started after the change (with ~map_file on
// the ground floor, as a launch starts it) moves to the upper floor without another message.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <std_msgs/Int32.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "pdr_localization/ros/conversions.h"
#include "pdr_localization/ros/map_loader_ros.h"
#include "pdr_localization/ros/particle_filter_ros.h"
#include "ros_wait.h"

namespace {

using pdr_localization::testing::waitFor;

constexpr double kScaleHeight20C = 8580.78;  // [m] R_d T / g at 20 degC, by hand
constexpr double kSeaLevel = 101325.0;       // [Pa]
constexpr double kNoisePa = 3.1;             // BMP280's noisiest setting (26.4 cm RMS)

TEST(FloorTrackerNode, ClimbSwitchesTheFloorAndTheMap) {
  ros::NodeHandle nh, pnh("~");
  std::string map_file;
  ASSERT_TRUE(pnh.getParam("map_file", map_file));
  const std::vector<double> bounds = pdr_localization::readFloorBounds(pnh);

  std::vector<int> floors;
  std::vector<nav_msgs::OccupancyGrid> maps;
  std::map<std::string, std::string> diag;
  auto floor_sub = nh.subscribe<std_msgs::Int32>(
      "floor", 10, [&](const std_msgs::Int32::ConstPtr& m) { floors.push_back(m->data); });
  auto map_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
      "map", 10, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) { maps.push_back(*m); });
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name != "floor_tracker: floor") continue;
          diag.clear();
          for (const auto& kv : s.values) diag[kv.key] = kv.value;
        }
      });
  ros::Publisher pressure_pub = nh.advertise<sensor_msgs::FluidPressure>("imu/pressure", 100);
  ASSERT_TRUE(waitFor([&] { return !floors.empty() && !maps.empty(); }, 30))
      << "no latched floor or map";
  EXPECT_EQ(floors.front(), 0);
  ASSERT_TRUE(waitFor([&] { return pressure_pub.getNumSubscribers() > 0; }, 10));

  // 10 s on floor 0, 4 m of stairs at 0.255 m/s, 15 s on floor 1.
  const double climb = 4.0 / 0.255;
  auto height = [&](double t) { return std::clamp((t - 10.0) * 0.255, 0.0, 4.0); };
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, kNoisePa);
  const ros::Time t0 = ros::Time::now();
  const int n = static_cast<int>((10.0 + climb + 15.0) * 25.0);
  for (int i = 0; i <= n && ros::ok(); ++i) {
    const double t = i / 25.0;
    sensor_msgs::FluidPressure m;
    m.header.stamp = t0 + ros::Duration(t);
    m.header.frame_id = "imu_link";
    m.fluid_pressure = std::round(kSeaLevel * std::exp(-height(t) / kScaleHeight20C) + noise(rng));
    pressure_pub.publish(m);
    ros::spinOnce();
    ros::WallDuration(0.004).sleep();
  }
  // The map map_loader is to publish: the OctoMap's slice [4, 8) m, not the ground floor's.
  const nav_msgs::OccupancyGrid upper = pdr_localization::ros_conv::toMsg(
      pdr_localization::loadMapForRos(map_file, bounds, 1, false), "map", ros::Time());
  ASSERT_NE(upper.data, maps.front().data);
  ASSERT_TRUE(waitFor([&] { return !maps.empty() && maps.back().data == upper.data; }, 20))
      << "map_loader did not publish the upper floor (" << maps.size() << " maps)";
  // roscpp may hand a latched message over twice at connection: consecutive equal floors are one.
  floors.erase(std::unique(floors.begin(), floors.end()), floors.end());
  EXPECT_EQ(floors, (std::vector<int>{0, 1}));
  ASSERT_TRUE(waitFor([&] { return diag["floor"] == "1"; }, 10)) << "diagnostics";
  EXPECT_EQ(diag["floor changes"], "1");
  EXPECT_EQ(diag["samples rejected"], "0");
  EXPECT_EQ(diag["clamped"], "0");
  EXPECT_NEAR(std::atof(diag["altitude [m]"].c_str()), 4.0, 0.3);

  // A subscriber that comes now gets the current floor and map, once each (a copy of a latched
  // message at connection is roscpp's, see ros_wait.h: equal consecutive ones are one).
  std::vector<int> late_floors;
  std::vector<nav_msgs::OccupancyGrid> late_maps;
  auto late_floor_sub = nh.subscribe<std_msgs::Int32>(
      "floor", 10, [&](const std_msgs::Int32::ConstPtr& m) { late_floors.push_back(m->data); });
  auto late_map_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
      "map", 10, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) { late_maps.push_back(*m); });
  ASSERT_TRUE(waitFor([&] { return !late_floors.empty() && !late_maps.empty(); }, 20))
      << "a late subscriber got no floor or map";
  ros::WallDuration(0.5).sleep();
  ros::spinOnce();
  late_floors.erase(std::unique(late_floors.begin(), late_floors.end()), late_floors.end());
  EXPECT_EQ(late_floors, (std::vector<int>{1}));
  EXPECT_EQ(late_maps.back().data, upper.data);

  // A particle_filter started now, on the start floor's map (its ~floor 0, as the launch files
  // give it and floor_tracker the same floor): the latched floor moves it to floor 1.
  ros::NodeHandle late_pnh("~late_filter");
  late_pnh.setParam("map_file", map_file);
  late_pnh.setParam("floor_bounds", std::vector<double>(bounds));
  late_pnh.setParam("floor", 0);
  late_pnh.setParam("tf_rate", 0.0);
  std::string late_floor;
  auto late_diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("late_filter") == std::string::npos) continue;
          for (const auto& kv : s.values)
            if (kv.key == "floor") late_floor = kv.value;
        }
      });
  pdr_localization::ParticleFilterRos late_filter(nh, late_pnh);
  ASSERT_TRUE(waitFor([&] { return late_floor == "1"; }, 20))
      << "the late particle_filter reports floor '" << late_floor << "'";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_floor_tracker_node");
  return RUN_ALL_TESTS();
}
