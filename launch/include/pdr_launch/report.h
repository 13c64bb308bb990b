// `./pdr report`: what a recording of the pipeline says, as figures a person reads at a glance
// (like the paper's Figures 9-13) and a Markdown summary linking them. ReportData is filled from a
// result bag (ros/report_bag_reader.h) or by hand in tests; writeReport is ROS-free.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "pdr_launch/reference_points.h"
#include "pdr_localization/occupancy_grid.h"

namespace pdr_launch {

struct AttitudeSample {
  double t;            // [s]
  double roll, pitch;  // [rad], ENU, from imu/data
};
struct StepSample {
  double t;          // [s]
  double length;     // [m]
  double frequency;  // [Hz]
  double strength;   // [m/s] (pdr_msgs/StepEvent.strength)
  double heading;    // [rad] ENU yaw of the walking direction
  bool heading_valid;
};
struct PoseSample {
  double t;
  Eigen::Vector2d p;  // [m] map (or odom) frame
  double yaw;         // [rad]
  double var_x = 0.0, var_y = 0.0;
};
struct ValueSample {
  double t, value;
};

struct ReportData {
  std::string source;  // the file the data came from
  std::vector<AttitudeSample> attitude;
  std::vector<StepSample> steps;
  std::vector<PoseSample> poses;     // pdr/pose (the filter's estimate)
  std::vector<PoseSample> odometry;  // pdr/odom (dead reckoning, odom frame)
  std::vector<ValueSample> forward_velocity, moving_index;
  std::optional<pdr_localization::OccupancyGrid> map;
  std::vector<ReferencePoint> reference;  // known positions (--reference), map frame
  std::vector<std::string> notes;         // what was missing or skipped, with counts
};

// The longest interval between two steps that still counts as walking [s] (30 steps/min).
constexpr double kMaxStepInterval = 2.0;

struct ReportSummary {
  std::size_t steps = 0;
  double distance = 0.0;                      // [m] sum of step lengths
  double duration = 0.0;                      // [s] first to last stamp of any series
  double mean_length = 0.0, sd_length = 0.0;  // [m]
  double cadence = 0.0;         // [steps/min] over the walking time: step intervals up to
                                // kMaxStepInterval (longer ones are pauses)
  double mean_frequency = 0.0;  // [Hz] of the steps' own frequency feature
  std::optional<PoseSample> first_pose, last_pose;
  std::optional<ReferenceComparison> reference;  // the poses against data.reference, if given
  std::vector<std::string> figures;              // file names written, in order
  std::vector<std::string> removed;  // an earlier report's figures this one does not draw
};

ReportSummary summarize(const ReportData& data);

// Writes into out_dir (created if needed): report_trajectory.png (with the reference points),
// report_attitude.png, report_steps.png, report_step_length.png, report_heading.png (each only
// when its data is there; report.md says which were left out and why) and report.md. The
// report_ prefix keeps them apart from what the other tools write (pdr_offline's and
// pdr_demo_summary's trajectory.png, steps.csv, ...), so a report can go into a run's own folder.
// An earlier report's figure that this one does not draw is removed (ReportSummary::removed).
// Throws std::runtime_error naming the file it cannot write.
ReportSummary writeReport(const ReportData& data, const std::string& out_dir);

}  // namespace pdr_launch
