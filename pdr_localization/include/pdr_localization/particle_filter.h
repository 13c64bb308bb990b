// Step-driven particle filter on a floor plan (map frame, metres, radians).
//
// Each step moves every particle through the motion model, the map constraint weighs the move
// (0 when the step segment touches a wall), weights are normalised, and the set is resampled
// (systematic) when the effective sample size falls below resample_ess_ratio * N. The number drawn
// at a resampling is the KLD-sampling bound (Fox 2003) for the number k of occupied histogram bins
// (x, y, heading offset) of the weighted set, clamped to [min_particles, max_particles].
// When every particle dies, the filter goes back revival_backtrack_steps steps, spreads particles
// around the estimate it had then and replays those steps (a revival); if none survive it injects
// particles uniformly over free space with uniform heading offsets (a global injection).
// The estimate is the weighted mean of the main cluster (8-connected cells of cluster_cell_size
// holding particles, the cluster of largest weight).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"

namespace pdr_localization {

struct ParticleFilterConfig {
  int min_particles = 500;   // [1, max_particles]
  int max_particles = 5000;  // [min_particles, 10^7]; also the count after (re)initialisation
  double resample_ess_ratio = 0.5;      // (0, 1]
  double kld_error = 0.01;              // (0, 1) bound on the KL divergence
  double kld_z = 2.326;                 // (0, inf) upper standard normal quantile (0.99 -> 2.326)
  double kld_bin_xy = 0.5;              // [m] > 0
  double kld_bin_heading = 0.1745;      // [rad] > 0 (10 degrees)
  double cluster_cell_size = 1.0;       // [m] > 0
  double initial_scale_sigma = 0.1;     // [-] >= 0, spread of the step-length scale at start
  int revival_backtrack_steps = 10;     // [0, 1000]
  double revival_position_sigma = 1.0;  // [m] > 0
  double revival_heading_sigma = 0.35;  // [rad] > 0

  // true: a step's heading_variance is taken as the absolute (accumulated) variance of the
  // heading source, and each step is moved with the part added since the previous step (see
  // ParticleFilter::update); false: as given, drawn independently at every step.
  bool heading_variance_increments = true;

  // Prior on the heading offset where the heading is otherwise unknown (initialisation at a known
  // position without a heading, global initialisation, global injection): offsets drawn from
  // N(heading_offset_mean, heading_offset_sigma^2) instead of uniformly over the circle. Meant for
  // an absolute heading source (a magnetometer-referenced heading: the offset is then the map
  // frame's rotation from the heading source's frame, a property of the building, e.g. the floor
  // plan's north arrow corrected by the local declination), never a per-walk answer.
  bool heading_offset_prior = false;
  double heading_offset_mean = 0.0;   // [rad] [-pi, pi]
  double heading_offset_sigma = 0.5;  // [rad] (0, pi]
  // The magnetic field through the walk as a weak observation of the heading offset: a step with
  // a finite StepInput::mag_yaw multiplies each particle's weight by
  // exp(-wrap(b - (mag_north_yaw - mag_yaw))^2 / (2 mag_sigma^2)), b its offset. mag_north_yaw
  // is the map yaw of the horizontal field (a building constant, as heading_offset_mean is for
  // a heading that starts magnetic); mag_sigma is per step and must be wide: the field's
  // disturbances (steel) are correlated from step to step, and N steps act as sigma / sqrt(N).
  bool mag_observation = false;
  double mag_north_yaw = 0.0;  // [rad] [-pi, pi]
  double mag_sigma = 1.0;      // [rad] (0, inf)

  // Keep each particle's line of ancestors (its position and heading offset after every step and
  // the particle it was resampled from) for smoothedTrack(): a fixed-interval smoother by genealogy
  // (Kitagawa 1996), for evaluation, an offline run (pdr_offline --smooth) and the node's ~smooth
  // (pdr/smoothed_path, recomputed as SmoothingSchedule says). 16 bytes per particle per step
  // at most; nodes without a descendant among today's particles are dropped (they cannot weigh in
  // the smoothed track), so with resampling far less is kept (see lineageBytes()). Off by default;
  // it changes no draw and no estimate of the filter itself.
  bool keep_lineage = false;
  // With keep_lineage: drop the nodes without a descendant among today's particles (the smoothed
  // track is the same, bit for bit: such nodes weigh 0). false keeps every node (for tests).
  bool prune_lineage = true;

  std::string validate() const;  // empty when valid, else field, value and range
};

// One point of a smoothed track: the state after step `step` (0 = the initialisation).
struct SmoothedPoint {
  long step = 0;
  double x = 0.0, y = 0.0;  // [m] map frame
  // [rad] map-frame walking direction: the step's reference heading + the weighted circular mean
  // of the ancestors' heading offsets (as PoseEstimate::yaw).
  double yaw = 0.0;
};

struct PoseEstimate {
  double x = 0.0, y = 0.0;  // [m]
  double yaw = 0.0;         // [rad] map-frame walking direction: reference heading + offset
  double heading_offset = 0.0;
  double scale = 1.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (x, y, yaw)
  double cluster_weight = 0.0;                           // weight share of the main cluster, (0, 1]
  int clusters = 0;
};

struct FilterStats {
  long steps = 0;
  long resamples = 0;
  long deaths = 0;             // steps at which every particle died
  long revivals = 0;           // deaths recovered by back-tracking
  long global_injections = 0;  // deaths (or requests) answered by uniform injection
  long init_in_wall = 0;       // initial draws in a wall or behind one (redrawn)
  double ess = 0.0;            // effective sample size after the last step
  double spread = 0.0;         // [m] sqrt of the trace of the position covariance (all particles)
};

class ParticleFilter {
 public:
  // Throws std::invalid_argument on an invalid config or null models.
  ParticleFilter(const ParticleFilterConfig& config, std::shared_ptr<const MotionModel> motion,
                 std::shared_ptr<const MapConstraint> constraint, RandomEngine engine);

  // Draws of the initialisations below are redrawn (up to 100 times) when they fall in a wall or
  // when the straight line from the given position to them touches one (a free centre only).
  // Gaussian pose (x, y, yaw in the map frame) with covariance of (x, y, yaw). reference_heading is
  // the heading source's current heading, so that offset = yaw - reference_heading.
  void initGaussian(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance,
                    double reference_heading);
  // Known position (covariance of x, y), heading unknown: offsets uniform over the circle (or
  // from the heading_offset_prior).
  void initKnownPosition(const Eigen::Vector2d& xy, const Eigen::Matrix2d& covariance,
                         double reference_heading);
  // Uniform over free space, offsets uniform over the circle.
  void initGlobal(double reference_heading);

  bool initialized() const { return initialized_; }
  // Another map under the same particles (map_switch.h's kKeepParticles): every particle,
  // weight, the history for revivals and the lineage stay. Throws std::invalid_argument on null.
  void replaceConstraint(std::shared_ptr<const MapConstraint> constraint);
  void update(const StepInput& step);  // throws std::logic_error before initialisation

  const PoseEstimate& estimate() const { return estimate_; }
  const std::vector<Particle>& particles() const { return particles_; }
  const FilterStats& stats() const { return stats_; }
  const ParticleFilterConfig& config() const { return config_; }
  double referenceHeading() const { return reference_heading_; }
  // KLD-sampling bound for k occupied bins, clamped to [min_particles, max_particles].
  int kldParticleCount(int occupied_bins) const;
  double effectiveSampleSize() const;
  // With keep_lineage: for the initialisation and every step since, the weighted mean position
  // (and circular mean heading offset, as yaw) of the ancestors of today's particles (weights of
  // today: what the whole walk so far, map and field, says about where the walker was then), one
  // point per step, oldest first. Where every particle died (a revival or global injection cut the
  // lines), the steps before the cut are smoothed with the weights of the last step before it.
  // Empty without keep_lineage.
  std::vector<SmoothedPoint> smoothedTrack() const;
  // Memory held by the lineage [bytes] now and at most so far (nodes and per-step overhead; 0
  // without keep_lineage).
  std::size_t lineageBytes() const;
  std::size_t lineagePeakBytes() const { return lineage_peak_bytes_; }

 private:
  struct History {
    PoseEstimate before;  // estimate before the step
    StepInput step;
  };
  // The three initialisations: a new belief forgets the steps before it (beginBelief), and once
  // its particles are drawn it is initialised with its estimate and a new lineage (endBelief).
  void beginBelief(double reference_heading);
  void endBelief();
  void bindFusedLoop();  // step_motion_ / walls_ from motion_ / constraint_
  void drawAround(const PoseEstimate& centre, double position_sigma, double heading_sigma,
                  int count);
  bool applyStep(const StepInput& step);  // false when every particle died
  void normalize();
  void resample();
  int occupiedBins() const;
  void computeEstimate();
  // Free and reachable from centre in a straight line (see the initialisations).
  bool reachableDraw(const Eigen::Vector2d& centre, const Eigen::Vector2d& draw) const;
  void revive();
  void injectGlobal();
  // An offset where the heading is unknown: uniform, or from the prior when configured.
  double unknownOffset(std::uniform_real_distribution<double>& circle,
                       std::normal_distribution<double>& n01);

  ParticleFilterConfig config_;
  std::shared_ptr<const MotionModel> motion_;
  std::shared_ptr<const MapConstraint> constraint_;
  // Set when motion_ / constraint_ are exactly these classes (applyStep's fused loop).
  const StepMotionModel* step_motion_ = nullptr;
  const WallConstraint* walls_ = nullptr;
  RandomEngine rng_;
  std::vector<Particle> particles_;
  std::deque<History> history_;
  PoseEstimate estimate_;
  FilterStats stats_;
  double reference_heading_ = 0.0;
  bool initialized_ = false;
  bool have_last_heading_variance_ = false;
  double last_heading_variance_ = 0.0;
  // Scratch space reused from step to step (occupiedBins, resample, computeEstimate).
  mutable std::vector<std::uint64_t> bin_table_;
  std::vector<Particle> resample_buffer_;
  std::vector<int> label_, cell_of_, stack_;
  std::vector<double> cluster_weight_;
  // Lineage (keep_lineage): per step since the last cut, each particle's position, heading offset
  // and parent index in the previous step's array (-1 at the first step after a cut).
  struct LineageNode {
    float x, y;    // [m] relative to lineage_origin_ (float: mm at km)
    float offset;  // [rad] heading offset
    int parent;
  };
  void startLineage();
  void recordLineage(bool cut);
  // Drops the nodes of the older steps that have no descendant among today's particles.
  void pruneLineage();
  std::vector<SmoothedPoint> smoothLineage(const std::vector<double>& weights) const;
  std::vector<std::vector<LineageNode>> lineage_;
  std::vector<double> lineage_reference_;  // reference heading at each of lineage_'s steps
  std::size_t lineage_nodes_ = 0;          // nodes held in lineage_
  std::size_t lineage_nodes_pruned_ = 0;   // nodes held after the last pruning
  std::size_t lineage_steps_pruned_ = 0;   // lineage_.size() at the last pruning
  std::size_t lineage_peak_bytes_ = 0;
  long lineage_first_step_ = 0;                 // step number of lineage_.front()
  std::vector<SmoothedPoint> smoothed_before_;  // steps before the last cut, frozen
  std::vector<int> resample_parent_;            // index each particle was drawn from
  std::vector<double> lineage_weights_;         // weights at lineage_.back()
  bool resampled_ = false;
  double lineage_origin_x_ = 0.0, lineage_origin_y_ = 0.0;
};

}  // namespace pdr_localization
