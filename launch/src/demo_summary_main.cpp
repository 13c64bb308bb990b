// pdr_demo_summary: compares what the live pipeline published (a result bag recorded during the
// demo) with the simulator's truth, prints the summary, writes CSVs and a trajectory picture.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <pdr_msgs/Step.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_driver/ros/bag_input.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/io/trajectory_plot.h"

namespace {

const char* kUsage =
    "usage: pdr_demo_summary --result RESULT.bag --truth WALK.bag [--map MAP.yaml] --out DIR\n"
    "Prints steps, distance and the final position error of the live pipeline's pdr/pose against\n"
    "the simulator's truth/pose; writes DIR/poses.csv, DIR/steps.csv and DIR/trajectory.png.\n";

struct Stamped {
  double t;
  Eigen::Vector2d p;
  double yaw;
  Eigen::Vector3d var;  // x, y, yaw
};

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// The truth at time t: linear interpolation between the surrounding samples.
Eigen::Vector2d truthAt(const std::vector<Stamped>& truth, double t) {
  auto it = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const Stamped& s, double v) { return s.t < v; });
  if (it == truth.begin()) return truth.front().p;
  if (it == truth.end()) return truth.back().p;
  const Stamped& b = *it;
  const Stamped& a = *(it - 1);
  const double u = (t - a.t) / std::max(b.t - a.t, 1e-9);
  return a.p + u * (b.p - a.p);
}

// Which of the two bags it is (the error names the file, not the option).
std::runtime_error bagError(const char* option, const pdr_driver::BagReadError& e) {
  return std::runtime_error(std::string(option) + " " + e.what());
}

// One CSV table: the header line, then what `rows` prints. A write error (a full disk) shows at
// the close, which flushes, so it is checked there and names the file.
void writeTable(const std::string& path, const char* header,
                const std::function<void(std::FILE*)>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    throw std::runtime_error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  std::fprintf(f, "%s\n", header);
  rows(f);
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw std::runtime_error(path + ": write failed");
}

}  // namespace

int main(int argc, char** argv) {
  std::string result_path, truth_path, map_path, out;
  pdr_driver::CommandLine cli("pdr_demo_summary", argc, argv, kUsage);
  while (cli.next()) {
    if (cli.is("--result")) {
      result_path = cli.value();
    } else if (cli.is("--truth")) {
      truth_path = cli.value();
    } else if (cli.is("--map")) {
      map_path = cli.value();
    } else if (cli.is("--out")) {
      out = cli.value();
    } else {
      cli.unknown();
    }
  }
  if (result_path.empty() || truth_path.empty() || out.empty()) {
    cli.fail("--result, --truth and --out are required");
  }
  try {
    std::vector<Stamped> estimate, odom, truth;
    std::vector<pdr_msgs::Step> steps, true_steps;
    try {
      rosbag::Bag bag;
      pdr_driver::openBagForReading(bag, result_path);
      pdr_driver::BagMessageReader reader(result_path);
      for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
        if (auto p = reader.as<geometry_msgs::PoseWithCovarianceStamped>(m)) {
          if (m.getTopic().find("pdr/pose") == std::string::npos) continue;
          const auto& c = p->pose.covariance;
          estimate.push_back({p->header.stamp.toSec(),
                              {p->pose.pose.position.x, p->pose.pose.position.y},
                              yawOf(p->pose.pose.orientation),
                              {c[0], c[7], c[35]}});
        } else if (auto o = reader.as<nav_msgs::Odometry>(m)) {
          odom.push_back({o->header.stamp.toSec(),
                          {o->pose.pose.position.x, o->pose.pose.position.y},
                          yawOf(o->pose.pose.orientation),
                          Eigen::Vector3d::Zero()});
        } else if (auto s = reader.as<pdr_msgs::Step>(m)) {
          if (m.getTopic().find("pdr/steps") != std::string::npos) steps.push_back(*s);
        }
      }
    } catch (const pdr_driver::BagReadError& e) {
      throw bagError("--result", e);
    }
    try {
      rosbag::Bag bag;
      pdr_driver::openBagForReading(bag, truth_path);
      pdr_driver::BagMessageReader reader(truth_path);
      for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
        if (auto p = reader.as<geometry_msgs::PoseStamped>(m)) {
          truth.push_back({p->header.stamp.toSec(),
                           {p->pose.position.x, p->pose.position.y},
                           yawOf(p->pose.orientation),
                           Eigen::Vector3d::Zero()});
        } else if (auto s = reader.as<pdr_msgs::Step>(m)) {
          true_steps.push_back(*s);
        }
      }
    } catch (const pdr_driver::BagReadError& e) {
      throw bagError("--truth", e);
    }
    if (truth.empty()) throw std::runtime_error(truth_path + ": no truth/pose messages");
    if (estimate.empty()) throw std::runtime_error(result_path + ": no pdr/pose messages");

    double distance = 0.0, true_distance = 0.0;
    for (const auto& s : steps) distance += s.length;
    for (const auto& s : true_steps) true_distance += s.length;
    const Stamped& last = estimate.back();
    const double final_error = (last.p - truth.back().p).norm();
    // Dead reckoning's final error from the true start pose, for comparison.
    double dr_error = -1.0;
    if (odom.size() > 1) {
      const Eigen::Rotation2Dd r(truth.front().yaw);
      const Eigen::Vector2d end = truth.front().p + r * odom.back().p;
      dr_error = (end - truth.back().p).norm();
    }

    pdr_driver::createFolder(out);
    writeTable(out + "/poses.csv", "t,x,y,yaw,var_x,var_y,var_yaw,truth_x,truth_y", [&](FILE* f) {
      for (const Stamped& e : estimate) {
        const Eigen::Vector2d tr = truthAt(truth, e.t);
        std::fprintf(f, "%.3f,%.3f,%.3f,%.4f,%.4g,%.4g,%.4g,%.3f,%.3f\n", e.t, e.p.x(), e.p.y(),
                     e.yaw, e.var.x(), e.var.y(), e.var.z(), tr.x(), tr.y());
      }
    });
    writeTable(out + "/steps.csv", "t,length,frequency,strength,heading", [&](FILE* f) {
      for (const auto& s : steps) {
        std::fprintf(f, "%.3f,%.4f,%.4f,%.4f,%.5f\n", s.event.header.stamp.toSec(), s.length,
                     s.event.frequency, s.event.strength, s.event.heading);
      }
    });

    if (!map_path.empty()) {
      const pdr_localization::OccupancyGrid grid = pdr_localization::io::loadAnyMap(map_path);
      pdr_localization::io::TrajectoryPlot plot(grid, 2);
      std::vector<Eigen::Vector2d> t_pts, e_pts, o_pts;
      for (const Stamped& s : truth) t_pts.push_back(s.p);
      for (const Stamped& s : estimate) e_pts.push_back(s.p);
      plot.drawPath(t_pts, {0, 170, 0}, 3);
      if (!odom.empty()) {
        // Dead reckoning (the odom frame starts at the origin with heading 0) placed at the true
        // start pose: where the walker would be without the map.
        const Eigen::Rotation2Dd r(truth.front().yaw);
        o_pts.push_back(truth.front().p);
        for (const Stamped& s : odom) o_pts.push_back(truth.front().p + r * s.p);
        plot.drawPath(o_pts, {120, 120, 255}, 2);
      }
      plot.drawPath(e_pts, {220, 20, 60}, 3);
      plot.drawMarker(truth.front().p, {0, 120, 0}, 8);
      plot.drawMarker(last.p, {220, 20, 60}, 8);
      pdr_localization::io::writePng(out + "/trajectory.png", plot.image());
    }

    std::printf("steps: %zu detected (%zu true)\n", steps.size(), true_steps.size());
    std::printf("distance: %.2f m estimated (%.2f m true)\n", distance, true_distance);
    if (dr_error >= 0.0) {
      std::printf("dead reckoning alone (from the true start pose): %.2f m final error\n",
                  dr_error);
    }
    std::printf("final error: %.2f m\n", final_error);
    std::printf("wrote %s/poses.csv, %s/steps.csv%s\n", out.c_str(), out.c_str(),
                map_path.empty() ? "" : (", " + out + "/trajectory.png").c_str());
  } catch (const std::exception& e) {
    std::cerr << "pdr_demo_summary: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
