#include "pdr_localization/trace_evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr_localization {

Eigen::Vector2d interpolateTrack(const std::vector<TrackPoint>& track, double t) {
  if (track.empty()) throw std::invalid_argument("interpolateTrack: empty track");
  if (t <= track.front().t) return Eigen::Vector2d(track.front().x, track.front().y);
  if (t >= track.back().t) return Eigen::Vector2d(track.back().x, track.back().y);
  const auto it = std::upper_bound(track.begin(), track.end(), t,
                                   [](double v, const TrackPoint& p) { return v < p.t; });
  const TrackPoint& b = *it;
  const TrackPoint& a = *(it - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return Eigen::Vector2d(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
}

std::vector<double> waypointErrors(const std::vector<TrackPoint>& track,
                                   const std::vector<Waypoint>& wps) {
  std::vector<double> errors;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const Eigen::Vector2d p = interpolateTrack(track, wps[k].t);
    errors.push_back(std::hypot(p.x() - wps[k].x, p.y() - wps[k].y));
  }
  return errors;
}

ErrorFigures errorFigures(const std::vector<double>& errors) {
  ErrorFigures f;
  f.n = errors.size();
  if (errors.empty()) return f;
  f.median = percentile(errors, 0.5);
  f.p90 = percentile(errors, 0.9);
  f.max = *std::max_element(errors.begin(), errors.end());
  return f;
}

namespace {

// The steps from t0 on dead-reckoned from the origin at t0 (headings as they are).
std::vector<TrackPoint> deadReckonedTrack(const std::vector<StepInput>& steps, double t0) {
  std::vector<TrackPoint> track{{t0, 0.0, 0.0}};
  DeadReckoning dr;
  for (const auto& s : steps) {
    if (s.t < t0) continue;
    dr.update(s.length, 0.0, s.heading, 0.0);
    track.push_back({s.t, dr.x(), dr.y()});
  }
  return track;
}

}  // namespace

double trackScale(const std::vector<StepInput>& steps, const std::vector<Waypoint>& wps) {
  if (wps.size() < 2) throw std::invalid_argument("trackScale: < 2 waypoints");
  const std::vector<TrackPoint> track = deadReckonedTrack(steps, wps.front().t);
  double re = 0.0, im = 0.0, nn = 0.0;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const Eigen::Vector2d z = interpolateTrack(track, wps[k].t);
    const double qx = wps[k].x - wps.front().x, qy = wps[k].y - wps.front().y;
    re += z.x() * qx + z.y() * qy;  // conj(z) q
    im += z.x() * qy - z.y() * qx;
    nn += z.squaredNorm();
  }
  return nn > 0.0 ? std::hypot(re, im) / nn : NAN;
}

std::vector<double> oracleDeadReckoningErrors(const std::vector<StepInput>& steps,
                                              const std::vector<Waypoint>& wps,
                                              double* best_rotation) {
  if (wps.size() < 2) throw std::invalid_argument("oracleDeadReckoningErrors: < 2 waypoints");
  const std::vector<TrackPoint> track = deadReckonedTrack(steps, wps.front().t);
  std::vector<Eigen::Vector2d> local;
  for (std::size_t k = 1; k < wps.size(); ++k) local.push_back(interpolateTrack(track, wps[k].t));
  double best_cost = INFINITY, best = 0.0;
  // The kOracleRotationStep (pi / 360) grid, computed as d pi / 360 as it always was.
  for (int d = 0; d < 720; ++d) {
    const double r = d * M_PI / 360.0;
    const double c = std::cos(r), s = std::sin(r);
    double cost = 0.0;
    for (std::size_t k = 1; k < wps.size(); ++k) {
      const Eigen::Vector2d& p = local[k - 1];
      const double ex = wps.front().x + c * p.x() - s * p.y() - wps[k].x;
      const double ey = wps.front().y + s * p.x() + c * p.y() - wps[k].y;
      cost += ex * ex + ey * ey;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = r;
    }
  }
  if (best_rotation) *best_rotation = best;
  std::vector<double> errors;
  const double c = std::cos(best), s = std::sin(best);
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const Eigen::Vector2d& p = local[k - 1];
    errors.push_back(std::hypot(wps.front().x + c * p.x() - s * p.y() - wps[k].x,
                                wps.front().y + s * p.x() + c * p.y() - wps[k].y));
  }
  return errors;
}

TraceEvaluation evaluateTrace(const std::vector<StepInput>& steps, const std::vector<Waypoint>& wps,
                              std::shared_ptr<const MapConstraint> constraint,
                              const ParticleFilterConfig& filter_config,
                              const StepMotionConfig& motion_config, uint64_t seed,
                              double start_sigma, double start_yaw) {
  TraceEvaluation out;
  out.dead_reckoning_errors = oracleDeadReckoningErrors(steps, wps, &out.oracle_rotation);
  ParticleFilter pf(filter_config, std::make_shared<StepMotionModel>(motion_config),
                    std::move(constraint), RandomEngine(seed));
  if (std::isnan(start_yaw)) {
    pf.initKnownPosition(Eigen::Vector2d(wps.front().x, wps.front().y),
                         Eigen::Matrix2d::Identity() * start_sigma * start_sigma, 0.0);
  } else {
    double first_heading = 0.0;
    for (const auto& s : steps) {
      if (s.t >= wps.front().t) {
        first_heading = s.heading;
        break;
      }
    }
    const double v = start_sigma * start_sigma;
    pf.initGaussian(Eigen::Vector3d(wps.front().x, wps.front().y, start_yaw),
                    Eigen::Vector3d(v, v, 0.01).asDiagonal(), first_heading);
  }
  out.filter_track.push_back({wps.front().t, wps.front().x, wps.front().y});
  std::vector<double> step_times{wps.front().t};  // time of the filter's step k (0 = start)
  for (const auto& s : steps) {
    if (s.t < wps.front().t) continue;
    pf.update(s);
    out.filter_track.push_back({s.t, pf.estimate().x, pf.estimate().y});
    step_times.push_back(s.t);
  }
  out.filter_errors = waypointErrors(out.filter_track, wps);
  if (filter_config.keep_lineage) {
    for (const SmoothedPoint& q : pf.smoothedTrack()) {
      if (q.step < 0 || q.step >= static_cast<long>(step_times.size()))
        throw std::logic_error("evaluateTrace: smoothed step out of range");
      out.smoothed_track.push_back({step_times[static_cast<std::size_t>(q.step)], q.x, q.y});
    }
    out.smoothed_errors = waypointErrors(out.smoothed_track, wps);
  }
  out.stats = pf.stats();
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

}  // namespace pdr_localization
