// rviz over a recording made headless: simulates a lap of the loop, runs it through the offline
// runner with the particle filter (no master: the walker's computer), replays the runner's
// result.bag with `rosbag play --clock` into rviz with pdr.rviz (use_sim_time, as replay.launch
// does) once rviz subscribes to the map and the path, takes screenshots of the X display until
// rviz has drawn it (bounded), and counts the pixels of the path's colour and of the map. The
// bag plays once and its publishers stay (-k): a looped replay would make rviz reset at every
// jump back of the clock and show a short path, a slow machine catching only those moments. The
// last screenshot is kept with the results.
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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
  // Pixels of a colour inside the rectangle [x0, x1) x [y0, y1).
  size_t count(int r, int g, int b, int tolerance, int x0, int y0, int x1, int y1) const {
    size_t n = 0;
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) {
        const unsigned char* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
        n += std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
             std::abs(p[2] - b) <= tolerance;
      }
    }
    return n;
  }
};

// The screen as a PPM; the tools' messages go to `log` (a failure is retried by the callers,
// which poll: once, under load, the first xwd of a run failed while rviz was up).
bool screenshot(const std::string& ppm, const std::string& log) {
  const std::string cmd =
      "(xwd -root -silent -display \"$DISPLAY\" | convert xwd:- ppm:" + ppm + ") 2>> " + log;
  return std::system(cmd.c_str()) == 0;
}

// Whether `node` subscribes to `topic`, by the master's system state.
bool subscribes(const std::string& node, const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return false;
  XmlRpc::XmlRpcValue& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i) {
    if (static_cast<std::string>(subscribers[i][0]) != topic) continue;
    for (int j = 0; j < subscribers[i][1].size(); ++j) {
      if (static_cast<std::string>(subscribers[i][1][j]) == node) return true;
    }
  }
  return false;
}

TEST(Rviz, DrawsTheMapAndThePath) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display != nullptr && *display) << "no DISPLAY: scripts/test.sh starts Xvfb for "
                                                 "this test; run it through make test";
  ros::NodeHandle nh;
  // The recording, made headless (in this workspace's results: two test runs at once must not
  // share the folder).
  const std::filesystem::path dir = std::filesystem::path(PDR_RESULTS_DIR) / "rviz_replay";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string walk = (dir / "walk.bag").string(), out = (dir / "offline").string();
  ASSERT_EQ(std::system((std::string(PDR_SIMULATE_EXE) + " --scenario loop --seed 1 --out " + walk +
                         " > " + (dir / "simulate.log").string() + " 2>&1")
                            .c_str()),
            0);
  ASSERT_EQ(std::system((std::string(PDR_OFFLINE_EXE) + " --input " + walk +
                         " --format bag --map " + PDR_MAPS_DIR +
                         "/exhibition_hall.yaml --initial-pose 20,3,1.5708 --seed 1 --out " + out +
                         " > " + (dir / "offline.log").string() + " 2>&1")
                            .c_str()),
            0)
      << "see " << (dir / "offline.log").string();
  // rviz needs a few seconds to start: wait (up to 90 s) until it listens, then replay once,
  // fast, on the master rostest started.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(90.0);
  while (ros::ok() && ros::WallTime::now() < give_up &&
         !(subscribes("/rviz", "/map") && subscribes("/rviz", "/pdr/path"))) {
    ros::WallDuration(0.5).sleep();
  }
  ASSERT_TRUE(subscribes("/rviz", "/map") && subscribes("/rviz", "/pdr/path"))
      << "rviz did not subscribe to /map and /pdr/path within 90 s";
  // rviz maps and paints its window some time after it subscribes (software OpenGL on a loaded
  // machine: once a black screen for the whole wait): wait up to 120 s until the screen is no
  // longer black, so the replay starts when rviz can draw it.
  const std::string ppm = std::string(PDR_RESULTS_DIR) + "/rviz_screenshot.ppm";
  std::system((std::string("mkdir -p ") + PDR_RESULTS_DIR).c_str());
  Image image;
  size_t painted = 0;
  const ros::WallTime window_deadline = ros::WallTime::now() + ros::WallDuration(120.0);
  const std::string shot_log = (dir / "screenshot.log").string();
  int failed_shots = 0;
  while (ros::ok() && ros::WallTime::now() < window_deadline) {
    if (!screenshot(ppm, shot_log) || !image.load(ppm)) {
      ++failed_shots;
      ros::WallDuration(1.0).sleep();
      continue;
    }
    painted = static_cast<size_t>(image.width) * image.height -
              image.count(0, 0, 0, 0, 0, 0, image.width, image.height);
    if (painted > 100000) break;  // rviz's panels and view: most of the 1280 x 1024 screen
    ros::WallDuration(1.0).sleep();
  }
  ASSERT_GT(painted, 100000u) << "rviz's window did not appear on " << display << " in 120 s ("
                              << failed_shots << " screenshots failed, see " << shot_log << ")";
  const std::string play = "rosbag play --clock -k -r 10 -q " + out + "/result.bag > " +
                           (dir / "play.log").string() + " 2>&1 & echo $! > " +
                           (dir / "play.pid").string();
  ASSERT_EQ(std::system(play.c_str()), 0);
  // Stopped however the test ends (a failed assertion returns early).
  struct StopPlay {
    std::string pid_file;
    ~StopPlay() { std::system(("kill $(cat " + pid_file + ") 2>/dev/null").c_str()); }
  } stop_play{(dir / "play.pid").string()};

  size_t path_pixels = 0, free_pixels = 0, wall_pixels = 0, previous_path_pixels = 0;
  // The replay takes about 9 s; rviz draws what it has received: wait up to 180 s (software
  // OpenGL on a machine loaded by parallel builds once had the map still undrawn after 90 s).
  for (int attempt = 0; attempt < 90 && ros::ok(); ++attempt) {
    ros::WallDuration(2.0).sleep();
    if (!screenshot(ppm, shot_log) || !image.load(ppm)) {
      ++failed_shots;
      continue;
    }
    // Only rviz's 3D view counts (pdr.rviz's window geometry puts it at about x 366-1085,
    // y 63-770 on the 1280 x 1024 screen): the white panels around it are not the map.
    const int x0 = 380, y0 = 80, x1 = 1070, y1 = 760;
    path_pixels = image.count(220, 20, 60, 40, x0, y0, x1, y1);   // pdr.rviz: Path 220; 20; 60
    free_pixels = image.count(254, 254, 254, 6, x0, y0, x1, y1);  // map: free cells near white
    wall_pixels = image.count(0, 0, 0, 10, x0, y0, x1, y1);       // occupied cells black
    // Done when drawn and the path stopped growing (the replay is over).
    if (path_pixels > 2000 && free_pixels > 150000 && path_pixels == previous_path_pixels) break;
    previous_path_pixels = path_pixels;
  }
  std::system(("convert ppm:" + ppm + " " + std::string(PDR_RESULTS_DIR) +
               "/rviz_screenshot.png && rm -f " + ppm)
                  .c_str());
  std::printf(
      "[ FIGURE ] rviz screenshot (%dx%d): %zu path pixels, %zu free-map pixels, %zu "
      "dark pixels; kept as %s/rviz_screenshot.png (%d screenshots failed and were retaken)\n",
      image.width, image.height, path_pixels, free_pixels, wall_pixels, PDR_RESULTS_DIR,
      failed_shots);
  // The estimated path is about 97.5 m at 22 px/m, a line 1-2 px wide: 3100-3200 pixels were
  // measured for the whole lap; more than 2000 means most of it is drawn.
  EXPECT_GT(path_pixels, 2000u);
  // The hall (40 m x 30 m at about 22 px/m) fills most of the 690 x 680 px view, mostly free.
  EXPECT_GT(free_pixels, 150000u);
  EXPECT_GT(wall_pixels, 2000u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_rviz_screenshot");
  return RUN_ALL_TESTS();
}
