// Motion model and map constraint of the step-driven particle filter, kept apart and swappable as
// amcl's pf / sensor split does. Units: metres, radians (ENU yaw, 0 = +x, counter-clockwise).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pdr_localization/normal_sampler.h"
#include "pdr_localization/random_engine.h"
#include "pdr_localization/wall_map.h"

namespace pdr_localization {

class WallConstraint;

// Injected into the filter: one seed, identical results.
using RandomEngine = Xoshiro256pp;

// One step as the step detector and step-length estimator report it.
struct StepInput {
  double t = 0.0;                 // [s] end of the step
  double length = 0.0;            // [m]
  double length_variance = 0.0;   // [m^2]
  double heading = 0.0;           // [rad] walking direction in the heading source's frame
  double heading_variance = 0.0;  // [rad^2]
  // [rad] yaw of the horizontal magnetic field in the heading source's frame over the step (NaN =
  // none): with ParticleFilterConfig::mag_observation, an observation of the heading offset.
  double mag_yaw = NAN;
  // False: the length is not the level-walking model's (a step on stairs, climb_detector.h), so a
  // particle's step-length scale, which stands for the walker's level stride against the model,
  // neither applies to it nor is selected by it.
  bool scaled = true;
};

// "" when the step can be integrated; else what is wrong with it ("length = nan is not a finite
// length >= 0 m"): a length, heading or variance that is NaN or infinite, or a negative length,
// would leave the position NaN (or walking backwards) for good.
std::string invalidStepInput(const StepInput& step);

// A hypothesis: position in the map frame, the offset between the heading source's frame and the
// map frame (map yaw = step heading + heading_offset), and a step-length scale (true length = scale
// * reported length).
struct Particle {
  double x = 0.0;               // [m]
  double y = 0.0;               // [m]
  double heading_offset = 0.0;  // [rad] in [-pi, pi)
  double scale = 1.0;           // [-]
  double weight = 0.0;
};

// To [-pi, pi). Inline for the common case (a already in range, returned as given); the reduction
// of other values is out of line.
double wrapAngleReduce(double a);
inline double wrapAngle(double a) { return a >= -M_PI && a < M_PI ? a : wrapAngleReduce(a); }

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  // Moves one particle by one step, drawing its noise from `rng`.
  virtual void propagate(const StepInput& step, Particle& p, RandomEngine& rng) const = 0;
  // Moves every particle by the step, in order: the same as propagate on each in turn (same draws,
  // same results); a model may override it with a faster loop.
  virtual void propagateAll(const StepInput& step, std::vector<Particle>& particles,
                            RandomEngine& rng) const;
};

struct StepMotionConfig {
  double length_sigma_min = 0.05;    // [m] > 0, added in quadrature to the step's own length sigma
  double heading_sigma_min = 0.035;  // [rad] > 0, added in quadrature to the step's heading sigma
  double scale_walk_sigma = 0.005;   // [-/step] >= 0, random walk of each particle's scale
  double offset_walk_sigma = 0.005;  // [rad/step] >= 0, random walk of each particle's offset
  double scale_min = 0.5;            // [-] > 0, clamp of the scale
  double scale_max = 1.5;            // [-] > scale_min
  std::string validate() const;      // empty when valid, else field, value and range
};

// x += s L' cos(h + b + e_h), y += s L' sin(h + b + e_h) with L' = L + e_L (s = 1 for a step
// that is not `scaled`). Normal draws by the ziggurat (NormalSampler).
class StepMotionModel : public MotionModel {
 public:
  explicit StepMotionModel(const StepMotionConfig& config);  // throws std::invalid_argument
  void propagate(const StepInput& step, Particle& p, RandomEngine& rng) const override;
  void propagateAll(const StepInput& step, std::vector<Particle>& particles,
                    RandomEngine& rng) const override;
  // propagateAll and, for each particle of non-zero weight, weight *= walls.weight(before, after)
  // in the same loop (the particle still in cache); particles of weight 0 move (the same draws)
  // but skip the wall test, whose factor could not change their weight. Returns the sum of the
  // weights after the step (summed in particle order). Identical to propagate then weight per
  // particle.
  double propagateAndWeigh(const StepInput& step, std::vector<Particle>& particles,
                           const WallConstraint& walls, RandomEngine& rng) const;
  const StepMotionConfig& config() const { return config_; }

 private:
  StepMotionConfig config_;
  NormalSampler n01_;
};

class MapConstraint {
 public:
  virtual ~MapConstraint() = default;
  // Likelihood factor of the move before -> after: 0 = impossible, 1 = no information.
  virtual double weight(const Particle& before, const Particle& after) const = 0;
  virtual bool isFree(const Eigen::Vector2d& xy) const = 0;
  // A position drawn uniformly over free space.
  virtual Eigen::Vector2d sampleFree(RandomEngine& rng) const = 0;
  virtual bool hasFreeSpace() const = 0;
};

// Kills a particle whose step segment touches a wall cell.
class WallConstraint : public MapConstraint {
 public:
  explicit WallConstraint(std::shared_ptr<const WallMap> map);
  double weight(const Particle& before, const Particle& after) const override;
  bool isFree(const Eigen::Vector2d& xy) const override { return map_->isFree(xy); }
  Eigen::Vector2d sampleFree(RandomEngine& rng) const override;
  bool hasFreeSpace() const override { return !map_->freeCells().empty(); }
  const WallMap& map() const { return *map_; }

 private:
  std::shared_ptr<const WallMap> map_;
};

// No map: every move is possible; free space is the given rectangle.
class NoConstraint : public MapConstraint {
 public:
  NoConstraint(const Eigen::Vector2d& min, const Eigen::Vector2d& max) : min_(min), max_(max) {}
  double weight(const Particle&, const Particle&) const override { return 1.0; }
  bool isFree(const Eigen::Vector2d&) const override { return true; }
  Eigen::Vector2d sampleFree(RandomEngine& rng) const override;
  bool hasFreeSpace() const override { return true; }

 private:
  Eigen::Vector2d min_, max_;
};

}  // namespace pdr_localization
