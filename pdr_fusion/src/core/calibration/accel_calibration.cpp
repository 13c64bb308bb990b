#include "pdr_fusion/calibration/accel_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "robust_least_squares.h"

namespace pdr_fusion {
namespace calibration {
namespace {

const char* kAxis[] = {"x", "y", "z"};

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// Why an interval is saturated, or "".
std::string saturation(const StaticInterval& s, const AccelCalibrationConfig& c) {
  for (int a = 0; a < 3; ++a) {
    if (c.saturation_high && s.max[a] >= *c.saturation_high)
      return std::string("axis ") + kAxis[a] + " reaches the upper limit " +
             fmt(*c.saturation_high, 8);
    if (c.saturation_low && s.min[a] <= *c.saturation_low)
      return std::string("axis ") + kAxis[a] + " reaches the lower limit " +
             fmt(*c.saturation_low, 8);
  }
  // A clipped axis reads one value while the others still show noise.
  for (int a = 0; a < 3; ++a) {
    if (s.variance[a] == 0.0 && s.variance.maxCoeff() > 0.0)
      return std::string("axis ") + kAxis[a] + " is stuck at " + fmt(s.mean[a], 8) +
             " while the others vary";
  }
  return "";
}

// Axis-aligned ellipsoid through the points (linear, homogeneous): the start of the fit.
// Returns false when the points do not determine one.
bool axisAlignedEllipsoid(const std::vector<Eigen::Vector3d>& z, double reference,
                          Eigen::Vector3d* scale, Eigen::Vector3d* center) {
  Eigen::MatrixXd a(z.size(), 7);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const Eigen::Vector3d& p = z[i];
    a.row(i) << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), p.x(), p.y(), p.z(), 1.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd th = svd.matrixV().col(6);
  const Eigen::Vector3d q = th.head<3>();
  const Eigen::Vector3d d = th.segment<3>(3);
  if ((q.array().abs() < 1e-12).any()) return false;
  const Eigen::Vector3d e = -d.cwiseQuotient(2.0 * q);
  const double rho = (d.cwiseAbs2().cwiseQuotient(4.0 * q)).sum() - th[6];
  const Eigen::Vector3d r2 = Eigen::Vector3d::Constant(rho).cwiseQuotient(q);
  if ((r2.array() <= 0.0).any() || !r2.allFinite()) return false;
  *scale = r2.cwiseSqrt() / reference;
  *center = e;
  return true;
}

}  // namespace

std::size_t countDistinctDirections(const std::vector<Eigen::Vector3d>& directions,
                                    double angle_deg, bool sign_invariant) {
  const double cos_limit = std::cos(angle_deg * M_PI / 180.0);
  std::vector<Eigen::Vector3d> centers;
  for (const Eigen::Vector3d& v : directions) {
    if (!(v.norm() > 0.0)) continue;
    const Eigen::Vector3d d = v.normalized();
    bool known = false;
    for (const Eigen::Vector3d& c : centers) {
      const double cs = sign_invariant ? std::abs(c.dot(d)) : c.dot(d);
      if (cs >= cos_limit) {
        known = true;
        break;
      }
    }
    if (!known) centers.push_back(d);
  }
  return centers.size();
}

double accelSpreadCondition(const std::vector<Eigen::Vector3d>& directions) {
  if (directions.size() < 9) return INFINITY;
  Eigen::MatrixXd a(directions.size(), 10);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Eigen::Vector3d& d = directions[i];
    a.row(i) << d.x() * d.x(), d.y() * d.y(), d.z() * d.z(), d.x() * d.y(), d.x() * d.z(),
        d.y() * d.z(), d.x(), d.y(), d.z(), 1.0;
  }
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
  return s[8] > 1e-12 * s[0] ? s[0] / s[8] : INFINITY;
}

std::vector<double> normErrors(const SensorErrorModel& model,
                               const std::vector<Eigen::Vector3d>& means, double reference) {
  std::vector<double> e;
  e.reserve(means.size());
  for (const Eigen::Vector3d& m : means) e.push_back(model.correct(m).norm() - reference);
  return e;
}

Outcome<TriadCalibration> calibrateAccelerometer(const std::vector<StaticInterval>& intervals,
                                                 const AccelCalibrationConfig& config) {
  using Code = CalibrationErrorCode;
  if (!(config.gravity > 0.0) || config.min_orientations < 9 || !(config.max_condition > 1.0) ||
      !(config.distinct_angle_deg > 0.0)) {
    return makeError(Code::kBadConfig,
                     "accelerometer calibration: gravity must be > 0, min_orientations >= 9 "
                     "(nine parameters), max_condition > 1 and distinct_angle_deg > 0");
  }
  TriadCalibration out;
  out.reference = config.gravity;
  std::vector<std::size_t> used;
  std::size_t too_short = 0;
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const StaticInterval& s = intervals[i];
    if (!s.mean.allFinite() || !s.variance.allFinite()) {
      return makeError(Code::kNonFinite, "accelerometer calibration: interval " +
                                             std::to_string(i) + " (t=" + fmt(s.t_begin, 6) +
                                             " s) has a non-finite mean; the input holds NaN");
    }
    if (s.size() < config.min_samples_per_interval) {
      ++too_short;
      continue;
    }
    const std::string sat = saturation(s, config);
    if (!sat.empty()) {
      ++out.intervals_rejected;
      out.notes.push_back("interval " + std::to_string(i) + " (t=" + fmt(s.t_begin, 6) + "-" +
                          fmt(s.t_end, 6) + " s) left out: saturated, " + sat);
      continue;
    }
    used.push_back(i);
  }
  if (too_short > 0)
    out.notes.push_back(std::to_string(too_short) + " interval(s) shorter than " +
                        std::to_string(config.min_samples_per_interval) + " samples left out");
  if (!intervals.empty() && too_short == intervals.size()) {
    return makeError(Code::kTooFewSamples, "accelerometer calibration: all " +
                                               std::to_string(intervals.size()) +
                                               " intervals have fewer than " +
                                               std::to_string(config.min_samples_per_interval) +
                                               " samples; hold each pose still for longer");
  }
  const std::size_t need = config.min_orientations;
  if (used.size() < need) {
    std::string msg = "accelerometer calibration: " + std::to_string(used.size()) +
                      " usable static intervals; need " + std::to_string(need) +
                      " in orientations spread over the sphere";
    if (out.intervals_rejected > 0) {
      msg += " (" + std::to_string(out.intervals_rejected) +
             " saturated interval(s) left out: " + out.notes.front() + ")";
      return makeError(Code::kSaturated, msg);
    }
    return makeError(Code::kTooFewIntervals, msg);
  }

  std::vector<Eigen::Vector3d> means;
  for (std::size_t i : used) means.push_back(intervals[i].mean);
  // Normalise: centre at the mid-range, radius half the largest distance between poses, so the
  // parameters are of order one whatever the units (counts or m/s^2).
  Eigen::Vector3d lo = means.front(), hi = means.front();
  double diameter = 0.0;
  for (const Eigen::Vector3d& m : means) {
    lo = lo.cwiseMin(m);
    hi = hi.cwiseMax(m);
    for (const Eigen::Vector3d& o : means) diameter = std::max(diameter, (m - o).norm());
  }
  const Eigen::Vector3d c0 = 0.5 * (lo + hi);
  const double radius = 0.5 * diameter;
  std::vector<Eigen::Vector3d> z;
  for (const Eigen::Vector3d& m : means)
    z.push_back(radius > 0.0 ? Eigen::Vector3d((m - c0) / radius) : Eigen::Vector3d::Zero());
  // Same orientation when closer than the chord of distinct_angle_deg on the sphere, or when the
  // means differ by no more than their noise (10 sigma of each mean).
  std::size_t distinct = 0;
  {
    const double chord = 2.0 * std::sin(0.5 * config.distinct_angle_deg * M_PI / 180.0) * radius;
    std::vector<std::size_t> centers;
    auto noise = [&](std::size_t j) {
      const StaticInterval& s = intervals[used[j]];
      return std::sqrt(s.variance.sum() / static_cast<double>(s.size()));
    };
    for (std::size_t j = 0; j < means.size(); ++j) {
      bool known = false;
      for (std::size_t c : centers)
        known =
            known || (means[j] - means[c]).norm() <= std::max(chord, 10.0 * (noise(j) + noise(c)));
      if (!known) centers.push_back(j);
    }
    distinct = centers.size();
  }
  if (distinct < need) {
    return makeError(Code::kTooFewOrientations,
                     std::to_string(distinct) + " distinct orientation" +
                         (distinct == 1 ? "" : "s") + "; need " + std::to_string(need) +
                         " spread over the sphere (poses closer than " +
                         fmt(config.distinct_angle_deg) + " deg count as one)");
  }
  const double cond = accelSpreadCondition(z);
  if (!(cond <= config.max_condition)) {
    return makeError(Code::kPoorSpread,
                     "gravity directions poorly spread (condition number " + fmt(cond) + " > " +
                         fmt(config.max_condition) +
                         "): the poses lie near one circle of the sphere; add poses with each "
                         "axis pointing up and down");
  }

  // Start: axis-aligned ellipsoid (scale and bias only), else unit sphere around the mid-range.
  Eigen::Vector3d k0 = Eigen::Vector3d::Constant(1.0 / config.gravity),
                  b0 = Eigen::Vector3d::Zero();
  axisAlignedEllipsoid(z, config.gravity, &k0, &b0);
  Eigen::VectorXd x0(9);
  x0 << k0, Eigen::Vector3d::Zero(), b0;
  auto toRaw = [&](const Eigen::VectorXd& x) {
    SensorErrorModel m = detail::modelFromParams(x);
    m.scale *= radius;
    m.bias = c0 + radius * m.bias;
    return m;
  };
  const SensorErrorModel start = toRaw(x0);
  // "Before" is the sensor as it comes when it already reads m/s^2, else the start of the fit.
  std::vector<double> norms;
  for (const Eigen::Vector3d& m : means) norms.push_back(m.norm());
  std::nth_element(norms.begin(), norms.begin() + norms.size() / 2, norms.end());
  const bool in_si = std::abs(norms[norms.size() / 2] - config.gravity) < 0.2 * config.gravity;
  const SensorErrorModel before = in_si ? SensorErrorModel::identity() : start;
  out.before_reference = in_si ? "identity" : "scale and bias only";

  const detail::LeastSquaresProblem problem = detail::normProblem(z, config.gravity, nullptr);
  const detail::LeastSquaresSolution sol = detail::solveRobust(problem, x0, config.fit);
  if (!sol.ok) {
    return makeError(Code::kNotConverged, "accelerometer calibration: " + sol.failure);
  }
  out.model = toRaw(sol.x);
  out.iterations = sol.iterations;
  const Eigen::VectorXd sd = sol.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out.scale_stddev = radius * sd.segment<3>(0);
  out.nonorthogonality_stddev = sd.segment<3>(3);
  out.bias_stddev = radius * sd.segment<3>(6);
  const std::vector<double> eb = normErrors(before, means, config.gravity);
  const std::vector<double> ea = normErrors(out.model, means, config.gravity);
  double sb = 0.0, sa = 0.0;
  for (std::size_t j = 0; j < used.size(); ++j) {
    const StaticInterval& s = intervals[used[j]];
    out.per_interval.push_back(
        IntervalResidual{used[j], s.t_begin, s.t_end, eb[j], ea[j], sol.group_weights[j]});
    sb += eb[j] * eb[j];
    sa += ea[j] * ea[j];
  }
  out.intervals_used = used.size();
  out.residual_rms_before = std::sqrt(sb / used.size());
  out.residual_rms_after = std::sqrt(sa / used.size());
  if (!(out.residual_rms_after < 0.05 * config.gravity) || !out.model.isValid()) {
    return makeError(Code::kNotConverged,
                     "accelerometer calibration: the fit leaves a norm error of " +
                         fmt(100.0 * out.residual_rms_after / config.gravity) +
                         "% of g (RMS); the intervals are not still poses or --gravity is wrong");
  }
  return out;
}

Outcome<TriadCalibration> calibrateAccelerometerFromRecording(const TriadSeries& series,
                                                              const StaticDetectorConfig& detector,
                                                              const AccelCalibrationConfig& config,
                                                              StaticDetection* detection) {
  std::optional<Outcome<TriadCalibration>> best, first_error;
  StaticDetection best_det;
  double best_multiplier = 0.0;
  for (int multiplier = 2; multiplier <= 10; ++multiplier) {
    StaticDetectorConfig dc = detector;
    dc.threshold_multiplier = multiplier;
    Outcome<StaticDetection> det = detectStaticIntervals(series, dc);
    if (!det.ok()) return det.error();  // input errors do not depend on the threshold
    Outcome<TriadCalibration> fit = calibrateAccelerometer(det.value().intervals, config);
    if (!fit.ok()) {
      if (!first_error || multiplier == std::lround(detector.threshold_multiplier))
        first_error = fit;
      continue;
    }
    if (!best || fit.value().residual_rms_after < best->value().residual_rms_after) {
      best = fit;
      best_det = det.value();
      best_multiplier = multiplier;
    }
  }
  if (!best) return first_error->error();
  best->value().notes.push_back("static threshold " + fmt(best_multiplier) +
                                " x the still start's variance (lowest residual of 2..10)");
  if (detection) *detection = best_det;
  return *best;
}

}  // namespace calibration
}  // namespace pdr_fusion
