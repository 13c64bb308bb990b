// rviz draws the map and the path: publishes the path of a simulated loop through the default
// building, takes screenshots of the X display until rviz has drawn it (bounded), and counts the
// pixels of the path's colour and of the map. The last screenshot is kept with the results.
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <cstdlib>
#include <fstream>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool load(const std::string& path) {  // binary PPM (P6, maxval 255), comment lines allowed
    std::ifstream in(path, std::ios::binary);
    auto next = [&in]() {
      in >> std::ws;
      while (in.peek() == '#') {
        std::string comment;
        std::getline(in, comment);
        in >> std::ws;
      }
    };
    std::string magic;
    int maxval = 0;
    in >> magic;
    next();
    in >> width;
    next();
    in >> height;
    next();
    in >> maxval;
    in.get();
    if (magic != "P6" || maxval != 255 || width <= 0 || height <= 0) return false;
    rgb.resize(static_cast<size_t>(width) * height * 3);
    in.read(reinterpret_cast<char*>(rgb.data()), rgb.size());
    return static_cast<bool>(in);
  }
  size_t count(int r, int g, int b, int tolerance) const {
    size_t n = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
      n += std::abs(rgb[i] - r) <= tolerance && std::abs(rgb[i + 1] - g) <= tolerance &&
           std::abs(rgb[i + 2] - b) <= tolerance;
    }
    return n;
  }
};

bool screenshot(const std::string& ppm) {
  const std::string cmd = "xwd -root -silent -display \"$DISPLAY\" | convert xwd:- ppm:" + ppm;
  return std::system(cmd.c_str()) == 0;
}

TEST(Rviz, DrawsTheMapAndThePath) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display != nullptr && *display) << "no DISPLAY: scripts/test.sh starts Xvfb for "
                                                 "this test; run it through make test";
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<nav_msgs::Path>("pdr/path", 1, true);
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.sensor = pdr_sim::SensorParams::ideal();
  const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, 1);
  nav_msgs::Path path;
  path.header.frame_id = "map";
  path.header.stamp = ros::Time::now();
  for (size_t i = 0; i < sim.body_truth.size(); i += 20) {
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose.position.x = sim.body_truth[i].position.x();
    p.pose.position.y = sim.body_truth[i].position.y();
    p.pose.orientation.w = 1.0;
    path.poses.push_back(p);
  }
  pub.publish(path);

  const std::string ppm = std::string(PDR_RESULTS_DIR) + "/rviz_screenshot.ppm";
  std::system((std::string("mkdir -p ") + PDR_RESULTS_DIR).c_str());
  Image image;
  size_t path_pixels = 0, free_pixels = 0, wall_pixels = 0;
  // rviz needs a few seconds to start and receive the latched map; wait up to 90 s.
  for (int attempt = 0; attempt < 45 && ros::ok(); ++attempt) {
    ros::WallDuration(2.0).sleep();
    ros::spinOnce();
    pub.publish(path);
    ASSERT_TRUE(screenshot(ppm)) << "xwd or convert failed on display " << display;
    ASSERT_TRUE(image.load(ppm)) << "unreadable screenshot " << ppm;
    path_pixels = image.count(220, 20, 60, 40);   // pdr.rviz: Path colour 220; 20; 60
    free_pixels = image.count(254, 254, 254, 6);  // map scheme: free cells near white
    wall_pixels = image.count(0, 0, 0, 10);       // occupied cells black
    if (path_pixels > 2000 && free_pixels > 20000) break;
  }
  std::system(("convert ppm:" + ppm + " " + std::string(PDR_RESULTS_DIR) +
               "/rviz_screenshot.png && rm -f " + ppm)
                  .c_str());
  std::printf(
      "[ FIGURE ] rviz screenshot (%dx%d): %zu path pixels, %zu free-map pixels, %zu "
      "dark pixels; kept as %s/rviz_screenshot.png\n",
      image.width, image.height, path_pixels, free_pixels, wall_pixels, PDR_RESULTS_DIR);
  // The path is 97.5 m of 0.15 m line at 22 px/m: about 97.5 * 22 * 3 = 6400 pixels.
  EXPECT_GT(path_pixels, 2000u);
  // The hall is 40 m x 30 m at 22 px/m, mostly free.
  EXPECT_GT(free_pixels, 100000u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_rviz_screenshot");
  return RUN_ALL_TESTS();
}
