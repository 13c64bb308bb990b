#include "pdr_launch/report.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "pdr_driver/output_folder.h"
#include "pdr_launch/chart.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/io/trajectory_plot.h"

namespace pdr_launch {
namespace {

constexpr double kDeg = 180.0 / M_PI;
const Rgb kRed{220, 20, 60}, kBlue{30, 90, 220}, kGreen{0, 150, 60}, kOrange{230, 130, 0};

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Angles unwrapped along time, so a turn through +-180 degrees draws as one curve.
std::vector<double> unwrapDegrees(const std::vector<double>& rad) {
  std::vector<double> out;
  double prev = 0.0, acc = 0.0;
  for (std::size_t i = 0; i < rad.size(); ++i) {
    if (!std::isfinite(rad[i])) {
      out.push_back(rad[i]);
      continue;
    }
    acc = i == 0 || out.empty() ? rad[i] : acc + wrap(rad[i] - prev);
    prev = rad[i];
    out.push_back(acc * kDeg);
  }
  return out;
}

// Dead reckoning (odom frame) placed at the first filter estimate: where the walker would be
// without the map.
std::vector<Eigen::Vector2d> placedOdometry(const ReportData& d) {
  std::vector<Eigen::Vector2d> out;
  if (d.odometry.empty()) return out;
  if (d.poses.empty()) {
    for (const PoseSample& o : d.odometry) out.push_back(o.p);
    return out;
  }
  const PoseSample& start = d.poses.front();
  const PoseSample& o0 = d.odometry.front();
  const Eigen::Rotation2Dd r(start.yaw - o0.yaw);
  for (const PoseSample& o : d.odometry) out.push_back(start.p + r * (o.p - o0.p));
  return out;
}

// A free canvas around the drawn points when the recording has no map.
pdr_localization::OccupancyGrid canvasAround(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (!pts.empty()) {
    lo = hi = pts.front();
    for (const auto& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const double margin = 2.0, res = 0.05;
  pdr_localization::GridInfo info;
  info.resolution = res;
  info.origin_x = lo.x() - margin;
  info.origin_y = lo.y() - margin;
  info.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin) / res));
  info.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin) / res));
  return pdr_localization::OccupancyGrid(info, pdr_localization::OccupancyGrid::kFree);
}

void writeChart(const Chart& chart, const std::string& path) {
  pdr_localization::io::writePng(path, chart.render());
}

}  // namespace

ReportSummary summarize(const ReportData& d) {
  ReportSummary s;
  s.steps = d.steps.size();
  double t_lo = INFINITY, t_hi = -INFINITY;
  auto span = [&](double t) {
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
  };
  for (const auto& a : d.attitude) span(a.t);
  for (const auto& x : d.steps) span(x.t);
  for (const auto& p : d.poses) span(p.t);
  for (const auto& p : d.odometry) span(p.t);
  for (const auto& v : d.forward_velocity) span(v.t);
  s.duration = t_hi > t_lo ? t_hi - t_lo : 0.0;
  double sum_f = 0.0, sum_l2 = 0.0;
  for (const StepSample& x : d.steps) {
    s.distance += x.length;
    sum_l2 += x.length * x.length;
    sum_f += x.frequency;
  }
  if (!d.steps.empty()) {
    const double n = static_cast<double>(d.steps.size());
    s.mean_length = s.distance / n;
    s.sd_length =
        n > 1 ? std::sqrt(std::max(0.0, (sum_l2 - n * s.mean_length * s.mean_length) / (n - 1)))
              : 0.0;
    s.mean_frequency = sum_f / n;
    // Walking time: the intervals between consecutive steps, without the pauses (an interval
    // longer than kMaxStepInterval is standing, not a step: no one walks at under 30 steps/min).
    double walking = 0.0;
    std::size_t intervals = 0;
    for (std::size_t k = 1; k < d.steps.size(); ++k) {
      const double dt = d.steps[k].t - d.steps[k - 1].t;
      if (dt > 0.0 && dt <= kMaxStepInterval) {
        walking += dt;
        ++intervals;
      }
    }
    if (intervals > 0) s.cadence = 60.0 * static_cast<double>(intervals) / walking;
  }
  if (!d.poses.empty()) {
    s.first_pose = d.poses.front();
    s.last_pose = d.poses.back();
  }
  if (!d.reference.empty()) {
    std::vector<pdr_localization::TrackPoint> track;
    for (const PoseSample& x : d.poses) track.push_back({x.t, x.p.x(), x.p.y()});
    s.reference = compareWithReference(track, d.reference);
  }
  return s;
}

ReportSummary writeReport(const ReportData& d, const std::string& out_dir) {
  pdr_driver::createFolder(out_dir);
  ReportSummary s = summarize(d);
  std::vector<std::string> left_out;
  const double t0 = [&] {
    double t = INFINITY;
    for (const auto& a : d.attitude) t = std::min(t, a.t);
    for (const auto& x : d.steps) t = std::min(t, x.t);
    for (const auto& p : d.poses) t = std::min(t, p.t);
    for (const auto& v : d.forward_velocity) t = std::min(t, v.t);
    return std::isfinite(t) ? t : 0.0;
  }();
  std::vector<double> step_times;
  for (const StepSample& x : d.steps) step_times.push_back(x.t - t0);

  // Trajectory over the map (the paper's Figure 13).
  const std::vector<Eigen::Vector2d> dr = placedOdometry(d);
  std::vector<Eigen::Vector2d> est;
  for (const PoseSample& p : d.poses) est.push_back(p.p);
  if (!est.empty() || !dr.empty()) {
    std::vector<Eigen::Vector2d> all = est;
    all.insert(all.end(), dr.begin(), dr.end());
    for (const ReferencePoint& r : d.reference) all.push_back(r.p);
    // The map around what is drawn (a walk over a large plan is not a speck in the image).
    const pdr_localization::OccupancyGrid grid =
        d.map ? pdr_localization::io::plotWindow(*d.map, all, pdr_localization::io::kPlotMargin)
              : canvasAround(all);
    const int scale =
        std::clamp(static_cast<int>(1200 / std::max(grid.width(), grid.height())), 1, 8);
    pdr_localization::io::TrajectoryPlot plot(grid, scale);
    if (!dr.empty()) plot.drawPath(dr, {120, 120, 255}, 2);
    if (!est.empty()) {
      plot.drawPath(est, kRed, 3);
      plot.drawMarker(est.front(), kGreen, 8);
      plot.drawMarker(est.back(), kRed, 8);
    }
    if (s.reference) {
      for (const ReferenceError& e : s.reference->errors) {
        plot.drawPath({e.estimate, e.reference.p}, kOrange, 1);  // estimate -> where it was
        plot.drawMarker(e.reference.p, kOrange, 6);
      }
    }
    pdr_localization::io::writePng(out_dir + "/report_trajectory.png", plot.image());
    s.figures.push_back("report_trajectory.png");
  } else {
    left_out.push_back("report_trajectory.png: no pdr/pose and no pdr/odom in the recording");
  }

  // Roll and pitch (Figure 9).
  if (!d.attitude.empty()) {
    Series roll{"ROLL", kRed, {}, {}}, pitch{"PITCH", kBlue, {}, {}};
    for (const AttitudeSample& a : d.attitude) {
      roll.x.push_back(a.t - t0);
      roll.y.push_back(a.roll * kDeg);
      pitch.x.push_back(a.t - t0);
      pitch.y.push_back(a.pitch * kDeg);
    }
    Chart c("TIME [S]");
    c.addPanel({"ROLL AND PITCH [DEG]", {roll, pitch}, {}, {}});
    writeChart(c, out_dir + "/report_attitude.png");
    s.figures.push_back("report_attitude.png");
  } else {
    left_out.push_back("report_attitude.png: no imu/data in the recording");
  }

  // Forward velocity with the detected steps (Figures 10-11).
  if (!d.forward_velocity.empty() || !d.steps.empty()) {
    Chart c("TIME [S]");
    if (!d.forward_velocity.empty()) {
      Series v{"", kBlue, {}, {}};
      for (const ValueSample& x : d.forward_velocity) {
        v.x.push_back(x.t - t0);
        v.y.push_back(x.value);
      }
      c.addPanel({"FORWARD VELOCITY [M/S] AND STEPS", {v}, step_times, {235, 120, 120}});
    }
    if (!d.moving_index.empty()) {
      Series m{"", kOrange, {}, {}};
      for (const ValueSample& x : d.moving_index) {
        m.x.push_back(x.t - t0);
        m.y.push_back(x.value);
      }
      c.addPanel({"MOVING INDEX", {m}, {}, {}});
    }
    if (d.forward_velocity.empty()) {
      Series marks{"", kRed, step_times, std::vector<double>(step_times.size(), 1.0), true};
      c.addPanel({"DETECTED STEPS", {marks}, step_times, {235, 120, 120}});
      left_out.push_back("report_steps.png: no pdr/forward_velocity in the recording (steps only)");
    }
    writeChart(c, out_dir + "/report_steps.png");
    s.figures.push_back("report_steps.png");
  } else {
    left_out.push_back(
        "report_steps.png: no pdr/forward_velocity and no pdr/steps in the recording");
  }

  // Length, frequency and strength per step (Figure 12's inputs and output), and heading.
  if (!d.steps.empty()) {
    Series len{"", kRed, {}, {}, true}, freq{"", kBlue, {}, {}, true},
        str{"", kGreen, {}, {}, true};
    Series head{"AT EACH STEP (OWN FRAME)", kRed, {}, {}, true};
    std::vector<double> h_rad;
    for (std::size_t i = 0; i < d.steps.size(); ++i) {
      const StepSample& x = d.steps[i];
      len.x.push_back(static_cast<double>(i + 1));
      len.y.push_back(100.0 * x.length);
      freq.x.push_back(static_cast<double>(i + 1));
      freq.y.push_back(x.frequency);
      str.x.push_back(static_cast<double>(i + 1));
      str.y.push_back(x.strength);
      head.x.push_back(x.t - t0);
      h_rad.push_back(x.heading_valid ? x.heading : NAN);
    }
    Chart c("STEP NUMBER");
    c.addPanel({"STEP LENGTH [CM]", {len}, {}, {}});
    c.addPanel({"STEP FREQUENCY [HZ]", {freq}, {}, {}});
    c.addPanel({"ACCELERATION STRENGTH [M/S]", {str}, {}, {}});
    writeChart(c, out_dir + "/report_step_length.png");
    s.figures.push_back("report_step_length.png");

    head.y = unwrapDegrees(h_rad);
    Chart hc("TIME [S]");
    Panel hp{"HEADING [DEG, ENU, UNWRAPPED]", {head}, {}, {}};
    if (!d.poses.empty()) {
      Series pose_yaw{"FILTER ESTIMATE", kBlue, {}, {}};
      std::vector<double> yaw;
      for (const PoseSample& p : d.poses) {
        pose_yaw.x.push_back(p.t - t0);
        yaw.push_back(p.yaw);
      }
      pose_yaw.y = unwrapDegrees(yaw);
      hp.series.insert(hp.series.begin(), pose_yaw);
    }
    hc.addPanel(hp);
    writeChart(hc, out_dir + "/report_heading.png");
    s.figures.push_back("report_heading.png");
  } else {
    left_out.push_back("report_step_length.png, report_heading.png: no pdr/steps in the recording");
  }

  const std::string md = out_dir + "/report.md";
  std::ofstream f(md);
  if (!f) throw std::runtime_error(md + ": cannot open for writing");
  char buf[256];
  f << "# Walk report\n\nSource: `" << d.source << "`\n\n| | |\n|---|---|\n";
  std::snprintf(buf, sizeof buf, "| duration | %.1f s |\n", s.duration);
  f << buf;
  std::snprintf(buf, sizeof buf, "| steps | %zu |\n", s.steps);
  f << buf;
  std::snprintf(buf, sizeof buf, "| distance (sum of step lengths) | %.2f m |\n", s.distance);
  f << buf;
  if (s.steps > 0) {
    std::snprintf(buf, sizeof buf, "| step length | %.1f cm mean, %.1f cm standard deviation |\n",
                  100.0 * s.mean_length, 100.0 * s.sd_length);
    f << buf;
    std::snprintf(buf, sizeof buf,
                  "| cadence | %.1f steps/min (step frequency feature %.2f Hz) |\n", s.cadence,
                  s.mean_frequency);
    f << buf;
  }
  if (s.first_pose && s.last_pose) {
    std::snprintf(buf, sizeof buf, "| start (filter) | x %.2f m, y %.2f m, yaw %.1f deg |\n",
                  s.first_pose->p.x(), s.first_pose->p.y(), s.first_pose->yaw * kDeg);
    f << buf;
    std::snprintf(buf, sizeof buf,
                  "| end (filter) | x %.2f m, y %.2f m, yaw %.1f deg, spread %.2f m (1 sigma) |\n",
                  s.last_pose->p.x(), s.last_pose->p.y(), s.last_pose->yaw * kDeg,
                  std::sqrt(std::max(0.0, s.last_pose->var_x + s.last_pose->var_y)));
    f << buf;
  }
  f << "\n";
  if (s.reference) {
    const ReferenceComparison& c = *s.reference;
    f << "## Error at the reference points\n\n";
    std::snprintf(buf, sizeof buf, "%zu points: median %.2f m, 90th percentile %.2f m, max %.2f m",
                  c.errors.size(), c.median, c.p90, c.max);
    f << buf;
    if (c.before_track > 0)
      f << " (" << c.before_track << " before the first estimate, not compared)";
    if (c.after_track > 0)
      f << " (" << c.after_track << " after the last estimate, compared with it)";
    f << ".\n\n| t [s] | reference x, y [m] | estimate x, y [m] | error [m] |\n|---|---|---|---|\n";
    for (const ReferenceError& e : c.errors) {
      std::snprintf(buf, sizeof buf, "| %.3f | %.2f, %.2f | %.2f, %.2f | %.2f |\n", e.reference.t,
                    e.reference.p.x(), e.reference.p.y(), e.estimate.x(), e.estimate.y(), e.error);
      f << buf;
    }
    f << "\n";
  }
  const std::pair<const char*, const char*> captions[] = {
      {"report_trajectory.png",
       "Trajectory over the map: filter estimate (red, start green), dead "
       "reckoning from the same start (light blue), reference points (orange, each joined to "
       "the estimate at its time)"},
      {"report_attitude.png", "Roll and pitch from the complementary filter (paper Figure 9)"},
      {"report_steps.png",
       "Forward velocity in the heading frame with the detected steps (Figures 10-11)"},
      {"report_step_length.png",
       "Per step: fuzzy step length, and its inputs frequency and strength "
       "(Figure 12)"},
      {"report_heading.png",
       "Heading at each step (the fusion stage's own frame, which starts at the "
       "device's first heading) and the filter's yaw in the map frame"},
  };
  for (const auto& [file, caption] : captions) {
    if (std::find(s.figures.begin(), s.figures.end(), file) == s.figures.end()) {
      // An earlier report's figure this one does not draw: removed, so that the folder holds
      // one report (report.md would not link it, and it would show another bag).
      const std::string stale = out_dir + "/" + file;
      std::error_code ec;
      if (std::filesystem::exists(stale, ec)) {
        if (!std::filesystem::remove(stale, ec))
          throw std::runtime_error(stale + " of an earlier report cannot be removed (" +
                                   ec.message() + ")");
        s.removed.push_back(file);
      }
      continue;
    }
    f << "## " << caption << "\n\n![" << file << "](" << file << ")\n\n";
  }
  if (!left_out.empty() || !d.notes.empty()) {
    f << "## Not shown\n\n";
    for (const std::string& n : left_out) f << "- " << n << "\n";
    for (const std::string& n : d.notes) f << "- " << n << "\n";
  }
  f.close();  // flushes: a full disk shows here
  if (!f) throw std::runtime_error(md + ": write failed");
  return s;
}

}  // namespace pdr_launch
