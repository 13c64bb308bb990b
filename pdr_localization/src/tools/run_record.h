// pdr_offline's outputs other than result.bag, recorded as the run goes: the CSV tables
// (steps.csv, poses.csv, smoothed.csv) and what trajectory.png draws (the estimate, dead
// reckoning, the smoothed track and particle snapshots). Errors throw std::runtime_error naming
// the file.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/particle_filter.h"
#include "pdr_localization/smoothed_track.h"

namespace pdr_localization {
namespace offline_tool {

// One CSV table: its header at open, 16 significant digits (1 us on Unix stamps of 10^9 s, which
// 12 digits cut to 10 ms; 0.7 still written as 0.7), and a write error (a full disk) reported at
// close, not lost.
class CsvTable {
 public:
  CsvTable(std::string path, const char* header) : path_(std::move(path)), out_(path_) {
    if (!out_) throw std::runtime_error("cannot write " + path_);
    out_.precision(16);
    out_ << header << '\n';
  }
  std::ostream& row() { return out_; }
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("writing " + path_ + " failed");
  }

 private:
  std::string path_;
  std::ofstream out_;
};

// steps.csv and poses.csv, one row per step (poses.csv also the start), and smoothed.csv.
class RunTables {
 public:
  explicit RunTables(const std::string& dir)
      : dir_(dir),
        steps_(dir + "/steps.csv", "t,length,frequency,strength,heading,vertical_p2p"),
        poses_(dir + "/poses.csv", "t,x,y,yaw,var_x,var_y,var_yaw,floor") {}

  void writeStep(const offline::OfflineStep& s) {
    std::ostream& o = steps_.row();
    o << s.t << ',' << s.length << ',' << s.frequency << ',' << s.strength << ',';
    if (s.heading_valid) {
      o << s.heading;
    } else {
      o << "nan";
    }
    o << ',' << s.vertical_p2p << '\n';
  }
  void writePose(const offline::OfflinePose& p) {
    poses_.row() << p.t << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << p.covariance(0, 0)
                 << ',' << p.covariance(1, 1) << ',' << p.covariance(2, 2) << ',' << p.floor
                 << '\n';
  }
  void writeSmoothed(const std::vector<StampedPose2d>& track) const {
    CsvTable table(dir_ + "/smoothed.csv", "t,x,y,yaw,floor");
    for (const StampedPose2d& p : track)
      table.row() << p.t << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << p.floor << '\n';
    table.close();
  }
  void close() {
    steps_.close();
    poses_.close();
  }

 private:
  std::string dir_;
  CsvTable steps_, poses_;
};

// What trajectory.png draws: the paths pose by pose and the living particles at a few moments
// (the start, 1/3 and 2/3 of the input's span, the end).
class TrajectoryRecord {
 public:
  std::vector<Eigen::Vector2d> estimate, dead_reckoning, smoothed;
  std::vector<std::vector<Eigen::Vector2d>> snapshots;

  void addPose(const offline::OfflinePose& p, const Eigen::Vector2d& dead_reckoned) {
    estimate.emplace_back(p.x, p.y);
    dead_reckoning.push_back(dead_reckoned);
  }
  void setSpan(double t_begin, double t_end) {
    t_begin_ = t_begin;
    t_end_ = t_end;
  }
  // At a step: a snapshot when it passes 1/3 or 2/3 of the span.
  void stepAt(double t, const ParticleFilter* filter) {
    if (next_snapshot_ > 2 || !(t_end_ > t_begin_)) return;
    if (t < t_begin_ + next_snapshot_ * (t_end_ - t_begin_) / 3.0) return;
    snapshot(filter);
    ++next_snapshot_;
  }
  // The living particles (weight > 0: not in walls), at most about 2000 of them.
  void snapshot(const ParticleFilter* filter) {
    if (!filter) return;
    std::vector<Eigen::Vector2d> pts;
    const auto& ps = filter->particles();
    const std::size_t stride = std::max<std::size_t>(1, ps.size() / 2000);
    for (std::size_t k = 0; k < ps.size(); k += stride)
      if (ps[k].weight > 0.0) pts.emplace_back(ps[k].x, ps[k].y);
    snapshots.push_back(std::move(pts));
  }
  void setSmoothed(const std::vector<StampedPose2d>& track) {
    for (const StampedPose2d& p : track)
      if (std::isfinite(p.x) && std::isfinite(p.y)) smoothed.emplace_back(p.x, p.y);
  }

 private:
  double t_begin_ = 0.0, t_end_ = 0.0;
  int next_snapshot_ = 1;
};

}  // namespace offline_tool
}  // namespace pdr_localization
