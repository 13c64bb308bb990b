// rostest: map_loader's diagnostics name the map it publishes (file, floor, size, resolution)
// and warn after a floor switch that failed, the map before it still published.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <string>

#include "ros_wait.h"

namespace {

using pdr_localization::testing::waitFor;

struct Status {
  int level = -1;
  std::string message;
  std::map<std::string, std::string> values;
  int count = 0;
};

TEST(MapLoaderDiagnostics, NameTheMapAndWarnAfterAFailedFloorSwitch) {
  ros::NodeHandle nh;
  Status st;
  auto sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name != "map_loader: map") continue;
          st.level = s.level;
          st.message = s.message;
          st.values.clear();
          for (const auto& kv : s.values) st.values[kv.key] = kv.value;
          ++st.count;
        }
      });
  const auto map =
      ros::topic::waitForMessage<nav_msgs::OccupancyGrid>("map", nh, ros::Duration(20));
  ASSERT_TRUE(map) << "no latched map from map_loader";
  ASSERT_TRUE(waitFor([&] { return st.count > 0; }, 10)) << "no diagnostics from map_loader";
  EXPECT_EQ(st.level, diagnostic_msgs::DiagnosticStatus::OK) << st.message;
  EXPECT_EQ(st.message, "map loaded");
  const std::string file = st.values["map_file"];
  EXPECT_EQ(file.substr(file.size() - std::string("/test/data/corridor.yaml").size()),
            "/test/data/corridor.yaml")
      << file;
  EXPECT_EQ(st.values["floor"], "0");
  EXPECT_EQ(st.values["frame_id"], "map");
  // The published map's own figures.
  EXPECT_EQ(st.values["width [cells]"], std::to_string(map->info.width));
  EXPECT_EQ(st.values["height [cells]"], std::to_string(map->info.height));
  EXPECT_NEAR(std::atof(st.values["resolution [m]"].c_str()), map->info.resolution, 1e-6);
  EXPECT_EQ(st.values["size [m]"], "20.00 x 4.00");  // corridor.yaml: 200 x 40 cells of 0.1 m
  EXPECT_EQ(st.values["floor switches failed"], "0");

  // Floor 3 of a map with one floor ([0, 2] m): refused; the diagnostics say so.
  auto floor_pub = nh.advertise<std_msgs::Int32>("floor", 1, true);
  ASSERT_TRUE(waitFor([&] { return floor_pub.getNumSubscribers() > 0; }, 10));
  std_msgs::Int32 f;
  f.data = 3;
  floor_pub.publish(f);
  ASSERT_TRUE(waitFor([&] { return st.values["floor switches failed"] == "1"; }, 10)) << st.message;
  EXPECT_EQ(st.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(st.message.find("floor 3: floor 3 is outside [0, 0]"), std::string::npos) << st.message;
  EXPECT_EQ(st.values["floor"], "0");  // still the map it had
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_map_loader_diagnostics");
  return RUN_ALL_TESTS();
}
