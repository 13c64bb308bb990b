#include "pdr_fusion/step_length_model.h"

#include <algorithm>
#include <cmath>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

StepLengthModel::StepLengthModel(const StepLengthConfig& config) : config_(config) {
  validate(config_);
}

double StepLengthModel::length(double frequency) const {
  const double h = config_.walker_height;
  const double f =
      std::isfinite(frequency) && frequency > 0.0 ? frequency : config_.reference_frequency;
  const double l = config_.ratio * h * std::sqrt(f / config_.reference_frequency);
  return std::clamp(l, config_.min_ratio * h, config_.max_ratio * h);
}

double StepLengthModel::variance(double frequency) const {
  const double s = config_.relative_sigma * length(frequency);
  return s * s;
}

}  // namespace pdr_fusion
