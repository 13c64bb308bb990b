#include "pdr_fusion/calibration/static_detector.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pdr_fusion {
namespace calibration {

std::vector<double> windowVarianceNorm(const TriadSeries& series, std::size_t half_window) {
  const std::size_t n = series.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  // Prefix sums around the first reading, so raw counts (about 33000) lose no precision.
  const Eigen::Vector3d offset = series.front().y;
  std::vector<Eigen::Vector3d> s1(n + 1, Eigen::Vector3d::Zero()),
      s2(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = series[i].y - offset;
    s1[i + 1] = s1[i] + d;
    s2[i + 1] = s2[i] + d.cwiseAbs2();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half_window ? i - half_window : 0;
    const std::size_t hi = std::min(n, i + half_window + 1);
    const double m = static_cast<double>(hi - lo);
    if (m < 2) continue;
    const Eigen::Vector3d mean = (s1[hi] - s1[lo]) / m;
    const Eigen::Vector3d var =
        ((s2[hi] - s2[lo]) / m - mean.cwiseAbs2()).cwiseMax(0.0) * (m / (m - 1.0));
    out[i] = var.norm();
  }
  return out;
}

Outcome<StaticDetection> detectStaticIntervals(const TriadSeries& series,
                                               const StaticDetectorConfig& config) {
  if (!(config.initial_still_duration > 0.0) || !(config.window_duration > 0.0) ||
      !(config.threshold_multiplier > 0.0) || !(config.min_interval_duration >= 0.0)) {
    return makeError(CalibrationErrorCode::kBadConfig,
                     "static detector: initial_still_duration, window_duration and "
                     "threshold_multiplier must be > 0 and min_interval_duration >= 0");
  }
  CalibrationError err;
  if (findNonFinite(series, "static detection:", &err)) return err;
  if (series.size() < 3) {
    return makeError(CalibrationErrorCode::kTooFewSamples,
                     "static detection: " + std::to_string(series.size()) +
                         " samples; a recording of a still start and several poses is needed");
  }
  std::vector<double> dts;
  dts.reserve(series.size() - 1);
  for (std::size_t i = 1; i < series.size(); ++i) dts.push_back(series[i].t - series[i - 1].t);
  std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
  const double dt = dts[dts.size() / 2];
  if (!(dt > 0.0)) {
    return makeError(
        CalibrationErrorCode::kTooFewSamples,
        "static detection: time stamps do not increase (median step " + std::to_string(dt) + " s)");
  }
  const std::size_t half = std::max<std::size_t>(1, std::lround(0.5 * config.window_duration / dt));
  std::size_t n_init = 0;
  while (n_init < series.size() &&
         series[n_init].t - series.front().t < config.initial_still_duration)
    ++n_init;
  const double duration = series.back().t - series.front().t;
  if (n_init < 2 * half + 1 || duration < config.initial_still_duration + config.window_duration) {
    std::ostringstream msg;
    msg << "static detection: the recording lasts " << duration << " s with " << series.size()
        << " samples; need a still start of " << config.initial_still_duration
        << " s (at least one " << config.window_duration << " s window) and poses after it";
    return makeError(CalibrationErrorCode::kTooFewSamples, msg.str());
  }

  StaticDetection det;
  det.sample_period = dt;
  det.initial_variance = summarizeInterval(series, 0, n_init).variance.norm();
  const std::vector<double> wv = windowVarianceNorm(series, half);
  // A still start has its overall variance close to its windows' (white noise); a movement in it
  // inflates the former.
  std::vector<double> init_wv(wv.begin() + half, wv.begin() + (n_init - half));
  std::nth_element(init_wv.begin(), init_wv.begin() + init_wv.size() / 2, init_wv.end());
  const double init_median = init_wv[init_wv.size() / 2];
  if (det.initial_variance > 10.0 * init_median && det.initial_variance > 0.0) {
    std::ostringstream msg;
    msg << "static detection: the first " << config.initial_still_duration
        << " s are not still (their variance " << det.initial_variance
        << " is more than 10 times the typical 1-window variance " << init_median
        << "); start the recording at rest or shorten the still start";
    return makeError(CalibrationErrorCode::kNoStillStart, msg.str());
  }
  // Floor for noise-free (synthetic) input, far below any real sensor's noise.
  const double floor = 1e-18 * (1.0 + summarizeInterval(series, 0, n_init).mean.squaredNorm());
  det.threshold = std::max(config.threshold_multiplier * det.initial_variance, floor);
  const std::size_t min_len =
      std::max<std::size_t>(2, std::lround(config.min_interval_duration / dt));
  std::size_t i = 0;
  while (i < series.size()) {
    if (wv[i] > det.threshold) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < series.size() && wv[j] <= det.threshold) ++j;
    if (j - i >= min_len) det.intervals.push_back(summarizeInterval(series, i, j));
    i = j;
  }
  return det;
}

}  // namespace calibration
}  // namespace pdr_fusion
