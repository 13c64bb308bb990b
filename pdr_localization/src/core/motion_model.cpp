#include "pdr_localization/motion_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pdr_fusion/sin_cos.h"

namespace pdr_localization {

double wrapAngleReduce(double a) {
  if (a >= -M_PI && a < M_PI) return a;  // the common case, exactly as given
  const double two_pi = 2.0 * M_PI;
  double r = std::fmod(a + M_PI, two_pi);
  if (r < 0.0) r += two_pi;
  r -= M_PI;
  return r >= M_PI ? r - two_pi : r;
}

std::string invalidStepInput(const StepInput& step) {
  std::ostringstream m;
  if (!(std::isfinite(step.length) && step.length >= 0.0)) {
    m << "length = " << step.length << " is not a finite length >= 0 m";
  } else if (!std::isfinite(step.heading)) {
    m << "heading = " << step.heading << " is not finite";
  } else if (!std::isfinite(step.length_variance) || !std::isfinite(step.heading_variance)) {
    m << "length_variance = " << step.length_variance
      << ", heading_variance = " << step.heading_variance << ": not finite";
  }
  return m.str();
}

std::string StepMotionConfig::validate() const {
  std::ostringstream e;
  auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(length_sigma_min) || length_sigma_min <= 0.0) {
    e << "length_sigma_min = " << length_sigma_min << " m is outside (0, inf)";
  } else if (bad(heading_sigma_min) || heading_sigma_min <= 0.0) {
    e << "heading_sigma_min = " << heading_sigma_min << " rad is outside (0, inf)";
  } else if (bad(scale_walk_sigma) || scale_walk_sigma < 0.0) {
    e << "scale_walk_sigma = " << scale_walk_sigma << " is outside [0, inf)";
  } else if (bad(offset_walk_sigma) || offset_walk_sigma < 0.0) {
    e << "offset_walk_sigma = " << offset_walk_sigma << " rad is outside [0, inf)";
  } else if (bad(scale_min) || scale_min <= 0.0) {
    e << "scale_min = " << scale_min << " is outside (0, inf)";
  } else if (bad(scale_max) || scale_max <= scale_min) {
    e << "scale_max = " << scale_max << " is outside (scale_min = " << scale_min << ", inf)";
  }
  return e.str();
}

StepMotionModel::StepMotionModel(const StepMotionConfig& config) : config_(config) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("StepMotionConfig: " + error);
}

namespace {

// The step's noise sigmas, the same for every particle.
struct StepSigmas {
  double length, heading;
};
inline StepSigmas stepSigmas(const StepMotionConfig& config, const StepInput& step) {
  return {std::sqrt(std::max(step.length_variance, 0.0) +
                    config.length_sigma_min * config.length_sigma_min),
          std::sqrt(std::max(step.heading_variance, 0.0) +
                    config.heading_sigma_min * config.heading_sigma_min)};
}

// One particle's move (the model's definition; propagate, propagateAll and propagateAndWeigh all
// run this).
[[gnu::always_inline]] inline void moveParticle(const StepMotionConfig& config,
                                                const NormalSampler& n01, const StepInput& step,
                                                const StepSigmas& sigma, Particle& p,
                                                RandomEngine& rng) {
  p.scale += config.scale_walk_sigma * n01(rng);
  // std::min / max inline (fmin / fmax are libm calls); same results, NaN included.
  p.scale = std::min(config.scale_max, std::max(config.scale_min, p.scale));
  p.heading_offset = wrapAngle(p.heading_offset + config.offset_walk_sigma * n01(rng));
  const double scale = step.scaled ? p.scale : 1.0;
  const double length = std::max(0.0, scale * (step.length + sigma.length * n01(rng)));
  const double heading = step.heading + p.heading_offset + sigma.heading * n01(rng);
  double sn, cs;
  pdr_fusion::sinCos(heading, sn, cs);
  p.x += length * cs;
  p.y += length * sn;
}

}  // namespace

void MotionModel::propagateAll(const StepInput& step, std::vector<Particle>& particles,
                               RandomEngine& rng) const {
  for (auto& p : particles) propagate(step, p, rng);
}

void StepMotionModel::propagate(const StepInput& step, Particle& p, RandomEngine& rng) const {
  moveParticle(config_, n01_, step, stepSigmas(config_, step), p, rng);
}

void StepMotionModel::propagateAll(const StepInput& step, std::vector<Particle>& particles,
                                   RandomEngine& rng) const {
  const StepSigmas sigma = stepSigmas(config_, step);
  for (auto& p : particles) moveParticle(config_, n01_, step, sigma, p, rng);
}

double StepMotionModel::propagateAndWeigh(const StepInput& step, std::vector<Particle>& particles,
                                          const WallConstraint& walls, RandomEngine& rng) const {
  const StepSigmas sigma = stepSigmas(config_, step);
  const WallMap& map = walls.map();
  const double crossing = map.config().crossing_weight;
  double total = 0.0;
  if (map.config().unknown_depth_sigma > 0.0) {
    for (auto& p : particles) {
      const double x0 = p.x, y0 = p.y;
      moveParticle(config_, n01_, step, sigma, p, rng);
      if (p.weight == 0.0) continue;
      p.weight *= map.segmentFactor(Eigen::Vector2d(x0, y0), Eigen::Vector2d(p.x, p.y));
      total += p.weight;
    }
    return total;
  }
  for (auto& p : particles) {
    const double x0 = p.x, y0 = p.y;
    moveParticle(config_, n01_, step, sigma, p, rng);
    if (p.weight == 0.0) continue;  // 0 * factor = 0: no test needed, total += 0
    if (map.segmentCrossesWall(Eigen::Vector2d(x0, y0), Eigen::Vector2d(p.x, p.y))) {
      p.weight *= crossing;  // as weight(before, after) (keeps the sign of a negative zero)
    }
    total += p.weight;
  }
  return total;
}

WallConstraint::WallConstraint(std::shared_ptr<const WallMap> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("WallConstraint: null map");
}

double WallConstraint::weight(const Particle& before, const Particle& after) const {
  return map_->segmentFactor(Eigen::Vector2d(before.x, before.y),
                             Eigen::Vector2d(after.x, after.y));
}

Eigen::Vector2d WallConstraint::sampleFree(RandomEngine& rng) const {
  const auto& cells = map_->freeCells();
  if (cells.empty()) throw std::logic_error("WallConstraint::sampleFree: the map has no free cell");
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Eigen::Vector2i c = cells[pick(rng)];
  const double gx = c.x() + u01(rng), gy = c.y() + u01(rng);
  return map_->grid().gridToWorld(Eigen::Vector2d(gx, gy));
}

Eigen::Vector2d NoConstraint::sampleFree(RandomEngine& rng) const {
  std::uniform_real_distribution<double> ux(min_.x(), max_.x()), uy(min_.y(), max_.y());
  const double x = ux(rng);
  return Eigen::Vector2d(x, uy(rng));
}

}  // namespace pdr_localization
