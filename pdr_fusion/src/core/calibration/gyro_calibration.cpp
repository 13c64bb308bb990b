#include "pdr_fusion/calibration/gyro_calibration.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "robust_least_squares.h"

namespace pdr_fusion {
namespace calibration {
namespace {

using Code = CalibrationErrorCode;

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double medianStep(const TriadSeries& s) {
  std::vector<double> d;
  for (std::size_t i = 1; i < s.size(); ++i) d.push_back(s[i].t - s[i - 1].t);
  return medianOf(d);
}

}  // namespace

Outcome<GyroBiasEstimate> estimateGyroBias(const TriadSeries& gyro, const StaticInterval& still) {
  if (still.end > gyro.size() || still.begin >= still.end) {
    return makeError(Code::kTooFewSamples,
                     "gyroscope bias: the still interval [" + std::to_string(still.begin) + ", " +
                         std::to_string(still.end) + ") is outside the recording of " +
                         std::to_string(gyro.size()) + " samples");
  }
  const TriadSeries part(gyro.begin() + still.begin, gyro.begin() + still.end);
  CalibrationError err;
  if (findNonFinite(part, "gyroscope bias:", &err)) return err;
  if (part.size() < 10) {
    return makeError(Code::kTooFewSamples, "gyroscope bias: " + std::to_string(part.size()) +
                                               " still samples; need at least 10");
  }
  GyroBiasEstimate b;
  b.interval = summarizeInterval(gyro, still.begin, still.end);
  b.bias = b.interval.mean;
  b.stddev = (b.interval.variance / static_cast<double>(part.size())).cwiseSqrt();
  b.noise_variance = b.interval.variance.norm();
  return b;
}

Outcome<GyroBiasEstimate> estimateGyroBias(const TriadSeries& gyro, double still_duration) {
  if (gyro.empty()) return makeError(Code::kTooFewSamples, "gyroscope bias: no samples");
  std::size_t n = 0;
  while (n < gyro.size() && gyro[n].t - gyro.front().t < still_duration) ++n;
  StaticInterval s;
  s.begin = 0;
  s.end = n;
  return estimateGyroBias(gyro, s);
}

Outcome<std::vector<StaticInterval>> detectConstantRateSegments(const TriadSeries& gyro,
                                                                const GyroBiasEstimate& bias,
                                                                const GyroTurntableConfig& c) {
  if (!(c.window_duration > 0.0) || !(c.variance_multiplier > 0.0) ||
      !(c.min_rate_fraction > 0.0 && c.min_rate_fraction < 1.0) ||
      !(c.min_segment_duration > 0.0)) {
    return makeError(Code::kBadConfig,
                     "turntable segments: window_duration, variance_multiplier and "
                     "min_segment_duration must be > 0, min_rate_fraction in (0, 1)");
  }
  CalibrationError err;
  if (findNonFinite(gyro, "turntable segments:", &err)) return err;
  const double dt = medianStep(gyro);
  if (gyro.size() < 3 || !(dt > 0.0)) {
    return makeError(Code::kTooFewSamples, "turntable segments: the recording has " +
                                               std::to_string(gyro.size()) +
                                               " samples with increasing time stamps");
  }
  const std::size_t half = std::max<std::size_t>(1, std::lround(0.5 * c.window_duration / dt));
  const std::vector<double> wv = windowVarianceNorm(gyro, half);
  const double limit = c.variance_multiplier * std::max(bias.noise_variance, 1e-18);
  std::vector<char> steady(gyro.size(), 0);
  double top = 0.0;
  for (std::size_t i = 0; i < gyro.size(); ++i) {
    steady[i] = wv[i] <= limit;
    if (steady[i]) top = std::max(top, (gyro[i].y - bias.bias).norm());
  }
  const double min_rate = c.min_rate_fraction * top;
  const std::size_t min_len = std::max<std::size_t>(2, std::lround(c.min_segment_duration / dt));
  std::vector<StaticInterval> out;
  std::size_t i = 0;
  while (i < gyro.size()) {
    auto good = [&](std::size_t k) {
      return steady[k] && (gyro[k].y - bias.bias).norm() >= min_rate && min_rate > 0.0;
    };
    if (!good(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < gyro.size() && good(j)) ++j;
    if (j - i >= min_len) out.push_back(summarizeInterval(gyro, i, j));
    i = j;
  }
  return out;
}

double gyroSpreadCondition(const std::vector<Eigen::Vector3d>& axes) {
  if (axes.size() < 6) return INFINITY;
  Eigen::MatrixXd a(axes.size(), 6);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const Eigen::Vector3d d = axes[i].normalized();
    a.row(i) << d.x() * d.x(), d.y() * d.y(), d.z() * d.z(), 2 * d.x() * d.y(), 2 * d.x() * d.z(),
        2 * d.y() * d.z();
  }
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
  return s[5] > 1e-12 * s[0] ? s[0] / s[5] : INFINITY;
}

Outcome<TriadCalibration> calibrateGyroTurntable(const std::vector<StaticInterval>& segments,
                                                 const GyroBiasEstimate& bias,
                                                 const GyroTurntableConfig& c) {
  if (!(c.rate > 0.0) || c.min_rotations < 6 || !(c.max_condition > 1.0)) {
    return makeError(Code::kBadConfig,
                     "gyroscope turntable calibration: rate must be > 0, min_rotations >= 6 (six "
                     "parameters once the bias is known), max_condition > 1");
  }
  if (!bias.bias.allFinite()) {
    return makeError(Code::kNonFinite, "gyroscope turntable calibration: the bias is not finite");
  }
  std::vector<Eigen::Vector3d> rel;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!segments[i].mean.allFinite()) {
      return makeError(Code::kNonFinite, "gyroscope turntable calibration: rotation " +
                                             std::to_string(i) + " has a non-finite mean");
    }
    rel.push_back(segments[i].mean - bias.bias);
  }
  if (segments.size() < c.min_rotations) {
    return makeError(Code::kTooFewIntervals,
                     std::to_string(segments.size()) + " constant-rate rotations found; need " +
                         std::to_string(c.min_rotations) +
                         " about different sensor axes (hold each for at least " +
                         fmt(c.min_segment_duration) + " s at the table's rate)");
  }
  const std::size_t distinct = countDistinctDirections(rel, c.distinct_angle_deg, true);
  if (distinct < c.min_rotations) {
    return makeError(Code::kTooFewOrientations,
                     std::to_string(distinct) + " distinct rotation axes; need " +
                         std::to_string(c.min_rotations) +
                         " spread over the sensor's axes (e.g. x, y, z and the three diagonals)");
  }
  const double cond = gyroSpreadCondition(rel);
  if (!(cond <= c.max_condition)) {
    return makeError(Code::kPoorSpread, "rotation axes poorly spread (condition number " +
                                            fmt(cond) + " > " + fmt(c.max_condition) +
                                            "): add rotations about the diagonals between axes");
  }
  std::vector<double> norms;
  for (const Eigen::Vector3d& r : rel) norms.push_back(r.norm());
  const double radius = medianOf(norms);
  std::vector<Eigen::Vector3d> z;
  for (const Eigen::Vector3d& r : rel) z.push_back(r / radius);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const detail::LeastSquaresProblem problem = detail::normProblem(z, c.rate, &zero);
  Eigen::VectorXd x0(6);
  x0 << Eigen::Vector3d::Constant(1.0 / c.rate), Eigen::Vector3d::Zero();
  const detail::LeastSquaresSolution sol = detail::solveRobust(problem, x0, c.fit);
  if (!sol.ok)
    return makeError(Code::kNotConverged, "gyroscope turntable calibration: " + sol.failure);

  TriadCalibration out;
  out.reference = c.rate;
  out.model = detail::modelFromParams(sol.x);
  out.model.scale *= radius;
  out.model.bias = bias.bias;
  const Eigen::VectorXd sd = sol.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out.scale_stddev = radius * sd.head<3>();
  out.nonorthogonality_stddev = sd.segment<3>(3);
  out.bias_stddev = bias.stddev;
  out.iterations = sol.iterations;
  const bool in_si = std::abs(radius - c.rate) < 0.2 * c.rate;
  SensorErrorModel before = SensorErrorModel::identity();
  if (!in_si) {
    before.scale.setConstant(radius / c.rate);
    before.bias = bias.bias;
  }
  out.before_reference = in_si ? "identity" : "isotropic scale and bias only";
  std::vector<Eigen::Vector3d> means;
  for (const StaticInterval& s : segments) means.push_back(s.mean);
  const std::vector<double> eb = normErrors(before, means, c.rate);
  const std::vector<double> ea = normErrors(out.model, means, c.rate);
  double sb = 0.0, sa = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    out.per_interval.push_back(IntervalResidual{i, segments[i].t_begin, segments[i].t_end, eb[i],
                                                ea[i], sol.group_weights[i]});
    sb += eb[i] * eb[i];
    sa += ea[i] * ea[i];
  }
  out.intervals_used = segments.size();
  out.residual_rms_before = std::sqrt(sb / segments.size());
  out.residual_rms_after = std::sqrt(sa / segments.size());
  if (!(out.residual_rms_after < 0.05 * c.rate)) {
    return makeError(Code::kNotConverged,
                     "gyroscope turntable calibration: the fit leaves a rate error of " +
                         fmt(100.0 * out.residual_rms_after / c.rate) +
                         "% of the table's rate (RMS); is --rate right?");
  }
  return out;
}

Outcome<TriadCalibration> calibrateGyroTurntableFromRecording(
    const TriadSeries& gyro, const GyroTurntableConfig& config,
    std::vector<StaticInterval>* segments) {
  const Outcome<GyroBiasEstimate> bias = estimateGyroBias(gyro, config.initial_still_duration);
  if (!bias.ok()) return bias.error();
  const Outcome<std::vector<StaticInterval>> seg =
      detectConstantRateSegments(gyro, bias.value(), config);
  if (!seg.ok()) return seg.error();
  if (segments) *segments = seg.value();
  return calibrateGyroTurntable(seg.value(), bias.value(), config);
}

Eigen::Matrix3d integrateGyro(const TriadSeries& gyro, std::size_t begin, std::size_t end,
                              const SensorErrorModel& model) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (end > gyro.size()) end = gyro.size();
  if (begin + 1 >= end) return q.toRotationMatrix();
  Eigen::Vector3d w0 = model.correct(gyro[begin].y);
  for (std::size_t k = begin; k + 1 < end; ++k) {
    const Eigen::Vector3d w1 = model.correct(gyro[k + 1].y);
    const Eigen::Vector3d phi = 0.5 * (w0 + w1) * (gyro[k + 1].t - gyro[k].t);
    const double angle = phi.norm();
    if (angle > 0.0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
    w0 = w1;
  }
  q.normalize();
  return q.toRotationMatrix();
}

namespace {

struct PosePair {
  std::size_t begin, end;        // gyro samples integrated
  Eigen::Vector3d g_from, g_to;  // unit gravity directions, accelerometer body frame
  std::size_t index;
  double t_begin, t_end;
};

// Residuals R^T g_from - g_to of every pair for the gyro model.
void poseResiduals(const TriadSeries& gyro, const std::vector<PosePair>& pairs,
                   const SensorErrorModel& m, Eigen::VectorXd& r) {
  r.resize(3 * static_cast<Eigen::Index>(pairs.size()));
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const Eigen::Matrix3d rot = integrateGyro(gyro, pairs[p].begin, pairs[p].end, m);
    r.segment<3>(3 * p) = rot.transpose() * pairs[p].g_from - pairs[p].g_to;
  }
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

Outcome<TriadCalibration> calibrateGyroFromPoses(const TriadSeries& gyro, const TriadSeries& accel,
                                                 const std::vector<StaticInterval>& intervals,
                                                 const SensorErrorModel& accel_model,
                                                 const GyroBiasEstimate& bias,
                                                 const GyroPosesConfig& c) {
  if (c.min_pose_pairs < 3 || c.initial_scale < 0.0 || !(c.min_rotation_deg >= 0.0)) {
    return makeError(Code::kBadConfig,
                     "turntable-free gyroscope calibration: min_pose_pairs must be >= 3, "
                     "initial_scale >= 0 (0 = search), min_rotation_deg >= 0");
  }
  if (gyro.size() != accel.size()) {
    return makeError(Code::kMismatchedSeries,
                     "turntable-free gyroscope calibration: " + std::to_string(gyro.size()) +
                         " gyroscope samples but " + std::to_string(accel.size()) +
                         " accelerometer samples; both must share one time base");
  }
  for (std::size_t i = 0; i < gyro.size(); ++i) {
    if (std::abs(gyro[i].t - accel[i].t) > 1e-6) {
      return makeError(Code::kMismatchedSeries,
                       "turntable-free gyroscope calibration: sample " + std::to_string(i) +
                           " is at t=" + fmt(gyro[i].t, 9) + " s in the gyroscope and t=" +
                           fmt(accel[i].t, 9) + " s in the accelerometer");
    }
  }
  CalibrationError err;
  if (findNonFinite(gyro, "gyroscope", &err) || findNonFinite(accel, "accelerometer", &err))
    return err;
  if (!accel_model.isValid() || !bias.bias.allFinite()) {
    return makeError(Code::kBadConfig,
                     "turntable-free gyroscope calibration: invalid accelerometer model or bias");
  }
  std::vector<PosePair> pairs;
  std::vector<std::string> rejected_notes;
  for (std::size_t i = 0; i + 1 < intervals.size(); ++i) {
    const StaticInterval& a = intervals[i];
    const StaticInterval& b = intervals[i + 1];
    if (a.end == 0 || b.begin >= gyro.size() || a.end > b.begin + 1) continue;
    PosePair p{a.end - 1,
               b.begin + 1,
               accel_model.correct(a.mean).normalized(),
               accel_model.correct(b.mean).normalized(),
               i,
               a.t_end,
               b.t_begin};
    if (angleBetween(p.g_from, p.g_to) * 180.0 / M_PI < c.min_rotation_deg) continue;
    bool saturated = false;
    for (std::size_t k = p.begin; k < p.end && !saturated; ++k) {
      saturated = (c.saturation_high && (gyro[k].y.array() >= *c.saturation_high).any()) ||
                  (c.saturation_low && (gyro[k].y.array() <= *c.saturation_low).any());
    }
    if (saturated) {
      rejected_notes.push_back("pose pair " + std::to_string(i) + " (t=" + fmt(p.t_begin, 6) + "-" +
                               fmt(p.t_end, 6) +
                               " s) left out: the gyroscope saturates during the move");
      continue;
    }
    pairs.push_back(p);
  }
  if (pairs.size() < c.min_pose_pairs) {
    const std::string msg =
        std::to_string(pairs.size()) + " pairs of consecutive still poses; need " +
        std::to_string(c.min_pose_pairs) + " (turn the sensor about different axes between poses)";
    if (!rejected_notes.empty()) {
      return makeError(Code::kSaturated,
                       msg + "; " + std::to_string(rejected_notes.size()) +
                           " saturated pair(s) left out: " + rejected_notes.front());
    }
    return makeError(Code::kTooFewIntervals, msg);
  }

  auto isotropic = [&](double k) {
    SensorErrorModel m;
    m.scale.setConstant(k);
    m.bias = bias.bias;
    return m;
  };
  auto cost = [&](double log_k) {
    Eigen::VectorXd r;
    poseResiduals(gyro, pairs, isotropic(std::pow(10.0, log_k)), r);
    return r.squaredNorm();
  };
  double k0 = c.initial_scale;
  if (k0 == 0.0) {
    // The raw units are unknown (counts per rad/s can be anything): coarse log grid, then golden
    // section around the best grid point.
    double best = -4.0, best_cost = INFINITY;
    for (int k = 0; k <= 200; ++k) {  // log10 of the scale from -4 to 6 in steps of 0.05
      const double lk = -4.0 + 0.05 * k;
      const double v = cost(lk);
      if (v < best_cost) best_cost = v, best = lk;
    }
    double lo = best - 0.05, hi = best + 0.05;
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 40; ++it) {
      const double a = hi - gr * (hi - lo), b = lo + gr * (hi - lo);
      if (cost(a) < cost(b))
        hi = b;
      else
        lo = a;
    }
    k0 = std::pow(10.0, 0.5 * (lo + hi));
  }

  const int np = 6 + (c.fit_bias ? 3 : 0) + (c.fit_frame_rotation ? 3 : 0);
  const int bias_at = 6, rot_at = c.fit_bias ? 9 : 6;
  detail::LeastSquaresProblem problem;
  problem.num_params = np;
  problem.num_groups = static_cast<int>(pairs.size());
  problem.group_size = 3;
  // Bias parameters relative to the still-start estimate, in units of k0 (rad/s).
  auto modelOf = [&](const Eigen::VectorXd& x) {
    SensorErrorModel m;
    m.scale = k0 * x.head<3>();
    m.nonorthogonality = x.segment<3>(3);
    m.bias = bias.bias;
    if (c.fit_bias) m.bias += k0 * x.segment<3>(bias_at);
    return m;
  };
  auto rotationOf = [&](const Eigen::VectorXd& x) {
    if (!c.fit_frame_rotation) return Eigen::Matrix3d::Identity().eval();
    const Eigen::Vector3d rho = x.segment<3>(rot_at);
    const double a = rho.norm();
    return a > 0.0 ? Eigen::AngleAxisd(a, rho / a).toRotationMatrix()
                   : Eigen::Matrix3d::Identity().eval();
  };
  // Gravity directions of the pairs in the gyro frame: C g.
  auto rotatedPairs = [&](const Eigen::Matrix3d& cr) {
    std::vector<PosePair> out = pairs;
    for (PosePair& p : out) {
      p.g_from = cr * p.g_from;
      p.g_to = cr * p.g_to;
    }
    return out;
  };
  problem.residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const SensorErrorModel m = modelOf(x);
    if (!m.isValid()) return false;
    poseResiduals(gyro, c.fit_frame_rotation ? rotatedPairs(rotationOf(x)) : pairs, m, r);
    return r.allFinite();
  };
  problem.numeric_step = Eigen::VectorXd::Constant(np, 1e-6);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(np);
  x0.head<3>().setOnes();
  const detail::LeastSquaresSolution sol = detail::solveRobust(problem, x0, c.fit);
  if (!sol.ok) {
    return makeError(Code::kNotConverged, "turntable-free gyroscope calibration: " + sol.failure);
  }
  if (!(sol.condition < 1e10)) {
    return makeError(Code::kPoorSpread,
                     "turntable-free gyroscope calibration: the rotations between poses do not "
                     "fix every parameter (condition number " +
                         fmt(sol.condition) +
                         "); turn the sensor about each of its axes between poses");
  }
  TriadCalibration out;
  out.model = modelOf(sol.x);
  out.intervals_rejected = rejected_notes.size();
  out.notes = rejected_notes;
  const Eigen::VectorXd sd = sol.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out.scale_stddev = k0 * sd.head<3>();
  out.nonorthogonality_stddev = sd.segment<3>(3);
  out.bias_stddev = c.fit_bias ? Eigen::Vector3d(k0 * sd.segment<3>(bias_at)) : bias.stddev;
  if (c.fit_frame_rotation) {
    out.frame_rotation = sol.x.segment<3>(rot_at);
    out.frame_rotation_stddev = sd.segment<3>(rot_at);
  }
  out.iterations = sol.iterations;
  const std::vector<PosePair> final_pairs = rotatedPairs(rotationOf(sol.x));
  const bool in_si = std::abs(k0 - 1.0) < 0.2;
  const SensorErrorModel before = in_si ? SensorErrorModel::identity() : isotropic(k0);
  out.before_reference = in_si ? "identity" : "isotropic scale and bias only";
  double sb = 0.0, sa = 0.0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const PosePair& q = pairs[p];
    const double eb =
        angleBetween(integrateGyro(gyro, q.begin, q.end, before).transpose() * q.g_from, q.g_to);
    const double ea = angleBetween(
        integrateGyro(gyro, q.begin, q.end, out.model).transpose() * final_pairs[p].g_from,
        final_pairs[p].g_to);
    out.per_interval.push_back(
        IntervalResidual{q.index, q.t_begin, q.t_end, eb, ea, sol.group_weights[p]});
    sb += eb * eb;
    sa += ea * ea;
  }
  out.intervals_used = pairs.size();
  out.residual_rms_before = std::sqrt(sb / pairs.size());
  out.residual_rms_after = std::sqrt(sa / pairs.size());
  if (!(out.residual_rms_after < 5.0 * M_PI / 180.0)) {
    return makeError(Code::kNotConverged,
                     "turntable-free gyroscope calibration: gravity directions still disagree by " +
                         fmt(out.residual_rms_after * 180.0 / M_PI) +
                         " deg RMS after the fit; the gyro and accelerometer may not be one "
                         "recording, or the poses were not still");
  }
  return out;
}

}  // namespace calibration
}  // namespace pdr_fusion
