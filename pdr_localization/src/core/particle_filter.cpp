#include "pdr_localization/particle_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "pdr_fusion/sin_cos.h"

namespace pdr_localization {
namespace {

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

// A square root S of a symmetric positive semi-definite matrix (S S^T = C); negative eigenvalues
// from rounding are clipped to 0.
template <int N>
Eigen::Matrix<double, N, N> sqrtPsd(const Eigen::Matrix<double, N, N>& c) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(0.5 * (c + c.transpose()));
  Eigen::Matrix<double, N, 1> ev = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return es.eigenvectors() * ev.asDiagonal();
}

}  // namespace

bool ParticleFilter::reachableDraw(const Eigen::Vector2d& centre, const Eigen::Vector2d& d) const {
  // A draw is kept when it is free and, if the centre is free, reachable from the centre in a
  // straight line without touching a wall: the walker stands on the centre's side of every wall
  // (a start beside a shop front must not put particles inside the shop).
  if (!constraint_->isFree(d)) return false;
  if (!constraint_->isFree(centre)) return true;
  Particle a, b;
  a.x = centre.x();
  a.y = centre.y();
  b.x = d.x();
  b.y = d.y();
  return constraint_->weight(a, b) >= 1.0;  // no wall on the way (soft walls included)
}

std::string ParticleFilterConfig::validate() const {
  std::ostringstream e;
  if (max_particles < 1 || max_particles > 10000000) {
    e << "max_particles = " << max_particles << " is outside [1, 10000000]";
  } else if (min_particles < 1 || min_particles > max_particles) {
    e << "min_particles = " << min_particles << " is outside [1, max_particles = " << max_particles
      << "]";
  } else if (!(resample_ess_ratio > 0.0 && resample_ess_ratio <= 1.0)) {
    e << "resample_ess_ratio = " << resample_ess_ratio << " is outside (0, 1]";
  } else if (!(kld_error > 0.0 && kld_error < 1.0)) {
    e << "kld_error = " << kld_error << " is outside (0, 1)";
  } else if (!finitePositive(kld_z)) {
    e << "kld_z = " << kld_z << " is outside (0, inf)";
  } else if (!finitePositive(kld_bin_xy)) {
    e << "kld_bin_xy = " << kld_bin_xy << " m is outside (0, inf)";
  } else if (!finitePositive(kld_bin_heading)) {
    e << "kld_bin_heading = " << kld_bin_heading << " rad is outside (0, inf)";
  } else if (!finitePositive(cluster_cell_size)) {
    e << "cluster_cell_size = " << cluster_cell_size << " m is outside (0, inf)";
  } else if (!(mag_north_yaw >= -M_PI && mag_north_yaw <= M_PI)) {
    e << "mag_north_yaw = " << mag_north_yaw << " rad is outside [-pi, pi]";
  } else if (!finitePositive(mag_sigma)) {
    e << "mag_sigma = " << mag_sigma << " rad is outside (0, inf)";
  } else if (!(std::isfinite(initial_scale_sigma) && initial_scale_sigma >= 0.0)) {
    e << "initial_scale_sigma = " << initial_scale_sigma << " is outside [0, inf)";
  } else if (revival_backtrack_steps < 0 || revival_backtrack_steps > 1000) {
    e << "revival_backtrack_steps = " << revival_backtrack_steps << " is outside [0, 1000]";
  } else if (!finitePositive(revival_position_sigma)) {
    e << "revival_position_sigma = " << revival_position_sigma << " m is outside (0, inf)";
  } else if (!finitePositive(revival_heading_sigma)) {
    e << "revival_heading_sigma = " << revival_heading_sigma << " rad is outside (0, inf)";
  } else if (!(std::isfinite(heading_offset_mean) && heading_offset_mean >= -M_PI &&
               heading_offset_mean <= M_PI)) {
    e << "heading_offset_mean = " << heading_offset_mean << " rad is outside [-pi, pi]";
  } else if (!(heading_offset_sigma > 0.0 && heading_offset_sigma <= M_PI)) {
    e << "heading_offset_sigma = " << heading_offset_sigma << " rad is outside (0, pi]";
  }
  return e.str();
}

ParticleFilter::ParticleFilter(const ParticleFilterConfig& config,
                               std::shared_ptr<const MotionModel> motion,
                               std::shared_ptr<const MapConstraint> constraint, RandomEngine engine)
    : config_(config),
      motion_(std::move(motion)),
      constraint_(std::move(constraint)),
      rng_(engine) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("ParticleFilterConfig: " + error);
  if (!motion_ || !constraint_) throw std::invalid_argument("ParticleFilter: null model");
  bindFusedLoop();
}

void ParticleFilter::replaceConstraint(std::shared_ptr<const MapConstraint> constraint) {
  if (!constraint) throw std::invalid_argument("ParticleFilter::replaceConstraint: null map");
  constraint_ = std::move(constraint);
  bindFusedLoop();
}

void ParticleFilter::bindFusedLoop() {
  step_motion_ = nullptr;
  walls_ = nullptr;
  // The usual pair (exactly these classes, not subclasses): one fused loop without virtual calls.
  if (typeid(*motion_) == typeid(StepMotionModel) &&
      typeid(*constraint_) == typeid(WallConstraint)) {
    step_motion_ = static_cast<const StepMotionModel*>(motion_.get());
    walls_ = static_cast<const WallConstraint*>(constraint_.get());
  }
}

void ParticleFilter::beginBelief(double reference_heading) {
  reference_heading_ = reference_heading;
  history_.clear();
  have_last_heading_variance_ = false;
}

void ParticleFilter::endBelief() {
  initialized_ = true;
  computeEstimate();
  startLineage();
}

void ParticleFilter::initGaussian(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance,
                                  double reference_heading) {
  beginBelief(reference_heading);
  const Eigen::Matrix3d s = sqrtPsd<3>(covariance);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int n = config_.max_particles;
  particles_.assign(n, Particle());
  for (auto& p : particles_) {
    Eigen::Vector3d d;
    for (int tries = 0;; ++tries) {
      const Eigen::Vector3d z(n01(rng_), n01(rng_), n01(rng_));
      d = pose + s * z;
      if (reachableDraw(pose.head<2>(), d.head<2>()) || tries >= 100) break;
      ++stats_.init_in_wall;
    }
    p.x = d.x();
    p.y = d.y();
    p.heading_offset = wrapAngle(d.z() - reference_heading);
    p.scale = 1.0 + config_.initial_scale_sigma * n01(rng_);
    p.weight = 1.0 / n;
  }
  endBelief();
}

void ParticleFilter::initKnownPosition(const Eigen::Vector2d& xy, const Eigen::Matrix2d& covariance,
                                       double reference_heading) {
  beginBelief(reference_heading);
  const Eigen::Matrix2d s = sqrtPsd<2>(covariance);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> circle(-M_PI, M_PI);
  const int n = config_.max_particles;
  particles_.assign(n, Particle());
  for (auto& p : particles_) {
    Eigen::Vector2d d;
    for (int tries = 0;; ++tries) {
      const Eigen::Vector2d z(n01(rng_), n01(rng_));
      d = xy + s * z;
      if (reachableDraw(xy, d) || tries >= 100) break;
      ++stats_.init_in_wall;
    }
    p.x = d.x();
    p.y = d.y();
    p.heading_offset = unknownOffset(circle, n01);
    p.scale = 1.0 + config_.initial_scale_sigma * n01(rng_);
    p.weight = 1.0 / n;
  }
  endBelief();
}

double ParticleFilter::unknownOffset(std::uniform_real_distribution<double>& circle,
                                     std::normal_distribution<double>& n01) {
  if (!config_.heading_offset_prior) return circle(rng_);
  return wrapAngle(config_.heading_offset_mean + config_.heading_offset_sigma * n01(rng_));
}

void ParticleFilter::initGlobal(double reference_heading) {
  beginBelief(reference_heading);
  injectGlobal();
  endBelief();
}

void ParticleFilter::injectGlobal() {
  if (!constraint_->hasFreeSpace()) {
    throw std::logic_error("ParticleFilter: the map has no free space to place particles in");
  }
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> circle(-M_PI, M_PI);
  const int n = config_.max_particles;
  particles_.assign(n, Particle());
  for (auto& p : particles_) {
    const Eigen::Vector2d xy = constraint_->sampleFree(rng_);
    p.x = xy.x();
    p.y = xy.y();
    p.heading_offset = unknownOffset(circle, n01);
    p.scale = 1.0 + config_.initial_scale_sigma * n01(rng_);
    p.weight = 1.0 / n;
  }
}

void ParticleFilter::drawAround(const PoseEstimate& c, double position_sigma, double heading_sigma,
                                int count) {
  std::normal_distribution<double> n01(0.0, 1.0);
  particles_.assign(count, Particle());
  for (auto& p : particles_) {
    p.x = c.x + position_sigma * n01(rng_);
    p.y = c.y + position_sigma * n01(rng_);
    p.heading_offset = wrapAngle(c.heading_offset + heading_sigma * n01(rng_));
    p.scale = c.scale + config_.initial_scale_sigma * n01(rng_);
    p.weight = 1.0 / count;
  }
}

bool ParticleFilter::applyStep(const StepInput& step) {
  double total = 0.0;
  if (step_motion_ && walls_) {
    total = step_motion_->propagateAndWeigh(step, particles_, *walls_, rng_);
  } else {
    for (auto& p : particles_) {
      const Particle before = p;
      motion_->propagate(step, p, rng_);
      p.weight *= constraint_->weight(before, p);
      total += p.weight;
    }
  }
  if (config_.mag_observation && std::isfinite(step.mag_yaw) && total > 0.0) {
    const double expected = config_.mag_north_yaw - step.mag_yaw;
    const double k = -0.5 / (config_.mag_sigma * config_.mag_sigma);
    total = 0.0;
    for (auto& p : particles_) {
      if (p.weight == 0.0) continue;
      const double d = wrapAngle(p.heading_offset - expected);
      p.weight *= std::exp(k * d * d);
      total += p.weight;
    }
  }
  if (!(total > 0.0)) return false;
  for (auto& p : particles_) p.weight /= total;
  return true;
}

void ParticleFilter::update(const StepInput& input) {
  if (!initialized_) throw std::logic_error("ParticleFilter::update before initialisation");
  ++stats_.steps;
  // A heading source's variance is that of its absolute heading: it accumulates (gyro bias and
  // angle random walk integrated since the start), i.e. it is correlated from step to step, and
  // the particles' heading offset already carries the accumulated part. Drawn afresh at every
  // step it would turn a slow drift into a wide per-step scatter (0.6 rad per step after a minute
  // with a 0.01 rad/s bias uncertainty). Each step gets the variance added since the previous
  // step (none when it went down: a magnetometer fix or a reset).
  StepInput step = input;
  if (config_.heading_variance_increments) {
    const double v = std::max(0.0, input.heading_variance);
    step.heading_variance =
        have_last_heading_variance_ ? std::max(0.0, v - last_heading_variance_) : 0.0;
    last_heading_variance_ = v;
    have_last_heading_variance_ = true;
  }
  if (config_.revival_backtrack_steps > 0) {
    history_.push_back({estimate_, step});
    while (static_cast<int>(history_.size()) > config_.revival_backtrack_steps)
      history_.pop_front();
  }
  reference_heading_ = step.heading;
  resampled_ = false;
  bool cut = false;
  if (!applyStep(step)) {
    ++stats_.deaths;
    if (config_.keep_lineage) {
      // Every line dies here: the steps so far are smoothed with the last living weights.
      const std::vector<SmoothedPoint> before = smoothLineage(lineage_weights_);
      smoothed_before_.insert(smoothed_before_.end(), before.begin(), before.end());
      cut = true;
    }
    revive();
  }
  stats_.ess = effectiveSampleSize();
  if (stats_.ess < config_.resample_ess_ratio * static_cast<double>(particles_.size())) resample();
  computeEstimate();
  if (config_.keep_lineage) recordLineage(cut);
}

void ParticleFilter::startLineage() {
  lineage_peak_bytes_ = 0;
  lineage_.clear();
  lineage_reference_.clear();
  smoothed_before_.clear();
  lineage_weights_.clear();
  lineage_nodes_ = lineage_nodes_pruned_ = lineage_steps_pruned_ = 0;
  if (!config_.keep_lineage || particles_.empty()) return;
  lineage_origin_x_ = estimate_.x;
  lineage_origin_y_ = estimate_.y;
  resampled_ = false;
  recordLineage(true);
}

void ParticleFilter::recordLineage(bool cut) {
  if (cut) {
    lineage_.clear();
    lineage_reference_.clear();
    lineage_nodes_ = lineage_nodes_pruned_ = lineage_steps_pruned_ = 0;
    lineage_first_step_ = stats_.steps;
  }
  std::vector<LineageNode> nodes(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    nodes[i].x = static_cast<float>(particles_[i].x - lineage_origin_x_);
    nodes[i].y = static_cast<float>(particles_[i].y - lineage_origin_y_);
    nodes[i].offset = static_cast<float>(particles_[i].heading_offset);
    nodes[i].parent = cut ? -1 : resampled_ ? resample_parent_[i] : static_cast<int>(i);
  }
  lineage_.push_back(std::move(nodes));
  lineage_reference_.push_back(reference_heading_);
  lineage_nodes_ += particles_.size();
  lineage_weights_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) lineage_weights_[i] = particles_[i].weight;
  lineage_peak_bytes_ = std::max(lineage_peak_bytes_, lineageBytes());
  // Pruned when the nodes held have doubled since the last pruning (and at most every 8 steps):
  // each node is visited a bounded number of times on average.
  if (config_.prune_lineage && lineage_nodes_ >= 2 * lineage_nodes_pruned_ + 8 * particles_.size())
    pruneLineage();
}

void ParticleFilter::pruneLineage() {
  // Backwards from today's particles: a node of step k - 1 is kept when a node of step k (all of
  // which are kept by then) names it as parent; step k's parents are renumbered to the kept ones.
  // Below the last step of the previous pruning every node had a descendant then, so once a step
  // there loses no node, no earlier step can lose one either.
  const std::size_t steps = lineage_.size();
  std::vector<int> renumber;
  for (std::size_t k = steps - 1; k >= 1; --k) {
    std::vector<LineageNode>& older = lineage_[k - 1];
    renumber.assign(older.size(), -1);
    for (const LineageNode& n : lineage_[k])
      if (n.parent >= 0) renumber[static_cast<std::size_t>(n.parent)] = 0;
    int kept = 0;
    for (int& r : renumber)
      if (r == 0) r = kept++;
    if (static_cast<std::size_t>(kept) == older.size() && k - 1 < lineage_steps_pruned_) break;
    for (LineageNode& n : lineage_[k])
      if (n.parent >= 0) n.parent = renumber[static_cast<std::size_t>(n.parent)];
    if (static_cast<std::size_t>(kept) < older.size()) {
      std::size_t j = 0;
      for (std::size_t i = 0; i < older.size(); ++i)
        if (renumber[i] >= 0) older[j++] = older[i];
      lineage_nodes_ -= older.size() - j;
      older.resize(j);
      older.shrink_to_fit();
    }
  }
  lineage_nodes_pruned_ = lineage_nodes_;
  lineage_steps_pruned_ = steps;
}

std::size_t ParticleFilter::lineageBytes() const {
  return lineage_nodes_ * sizeof(LineageNode) +
         lineage_.size() * (sizeof(std::vector<LineageNode>) + sizeof(double)) +
         smoothed_before_.size() * sizeof(SmoothedPoint);
}

std::vector<SmoothedPoint> ParticleFilter::smoothLineage(const std::vector<double>& weights) const {
  // Backwards through the lineage: the weight of a particle at step s is the summed weight of its
  // descendants today; the smoothed position at s is the weighted mean under those weights, the
  // smoothed offset their weighted circular mean.
  std::vector<SmoothedPoint> out(lineage_.size());
  if (lineage_.empty() || weights.size() != lineage_.back().size()) return {};
  std::vector<double> w = weights, w_prev;
  for (std::size_t k = lineage_.size(); k-- > 0;) {
    const std::vector<LineageNode>& nodes = lineage_[k];
    double sw = 0.0, sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (w[i] == 0.0) continue;
      double s, c;
      pdr_fusion::sinCos(nodes[i].offset, s, c);
      sw += w[i];
      sx += w[i] * nodes[i].x;
      sy += w[i] * nodes[i].y;
      ss += w[i] * s;
      sc += w[i] * c;
    }
    out[k].step = lineage_first_step_ + static_cast<long>(k);
    out[k].x = sw > 0.0 ? lineage_origin_x_ + sx / sw : NAN;
    out[k].y = sw > 0.0 ? lineage_origin_y_ + sy / sw : NAN;
    out[k].yaw = sw > 0.0 ? wrapAngle(lineage_reference_[k] + std::atan2(ss, sc)) : NAN;
    if (k == 0) break;
    w_prev.assign(lineage_[k - 1].size(), 0.0);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].parent >= 0) w_prev[static_cast<std::size_t>(nodes[i].parent)] += w[i];
    w.swap(w_prev);
  }
  return out;
}

std::vector<SmoothedPoint> ParticleFilter::smoothedTrack() const {
  if (!config_.keep_lineage) return {};
  std::vector<double> w(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) w[i] = particles_[i].weight;
  std::vector<SmoothedPoint> out = smoothed_before_;
  const std::vector<SmoothedPoint> now = smoothLineage(w);
  out.insert(out.end(), now.begin(), now.end());
  return out;
}

void ParticleFilter::revive() {
  if (!history_.empty()) {
    // Back-track: particles around the estimate of revival_backtrack_steps steps ago, widened by
    // its own spread, replayed through the steps since (the current one included).
    const PoseEstimate& then = history_.front().before;
    const double spread = std::sqrt(std::fmax(0.0, then.covariance(0, 0) + then.covariance(1, 1)));
    const double sigma = std::fmax(config_.revival_position_sigma, spread);
    const double heading_sigma =
        std::fmax(config_.revival_heading_sigma, std::sqrt(std::fmax(0.0, then.covariance(2, 2))));
    drawAround(then, sigma, heading_sigma, config_.max_particles);
    bool alive = true;
    for (const auto& h : history_) {
      if (!applyStep(h.step)) {
        alive = false;
        break;
      }
    }
    if (alive) {
      ++stats_.revivals;
      return;
    }
  }
  ++stats_.global_injections;
  injectGlobal();
}

double ParticleFilter::effectiveSampleSize() const {
  double s2 = 0.0;
  for (const auto& p : particles_) s2 += p.weight * p.weight;
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

int ParticleFilter::occupiedBins() const {
  // Open addressing over a table reused from step to step (no allocation per particle). A key
  // packs the three bin indices (21 + 21 + 20 bits, two's complement wrap: bins 2^20 bins apart
  // alias, i.e. 500 km at 0.5 m) and a used flag in bit 63.
  std::size_t size = 64;
  while (size < 2 * particles_.size()) size *= 2;
  bin_table_.assign(size, 0);
  const std::size_t mask = size - 1;
  int count = 0;
  for (const auto& p : particles_) {
    if (p.weight <= 0.0) continue;
    const auto bx =
        static_cast<std::uint64_t>(static_cast<long>(std::floor(p.x / config_.kld_bin_xy)));
    const auto by =
        static_cast<std::uint64_t>(static_cast<long>(std::floor(p.y / config_.kld_bin_xy)));
    const auto bh = static_cast<std::uint64_t>(
        static_cast<long>(std::floor((p.heading_offset + M_PI) / config_.kld_bin_heading)));
    const std::uint64_t key =
        (bx & 0x1FFFFF) | (by & 0x1FFFFF) << 21 | (bh & 0xFFFFF) << 42 | (1ULL << 63);
    std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
    for (;;) {
      if (bin_table_[h] == key) break;
      if (bin_table_[h] == 0) {
        bin_table_[h] = key;
        ++count;
        break;
      }
      h = (h + 1) & mask;
    }
  }
  return count;
}

int ParticleFilter::kldParticleCount(int k) const {
  double n = config_.min_particles;
  if (k > 1) {
    const double b = 2.0 / (9.0 * (k - 1));
    const double x = 1.0 - b + std::sqrt(b) * config_.kld_z;
    n = std::ceil((k - 1) / (2.0 * config_.kld_error) * x * x * x);
  }
  n = std::fmin(std::fmax(n, config_.min_particles), config_.max_particles);
  return static_cast<int>(n);
}

void ParticleFilter::resample() {
  const int n = kldParticleCount(occupiedBins());
  std::vector<Particle>& out = resample_buffer_;
  out.clear();
  out.reserve(n);
  if (config_.keep_lineage) resample_parent_.resize(static_cast<std::size_t>(n));
  std::uniform_real_distribution<double> u01(0.0, 1.0 / n);
  const double u0 = u01(rng_);
  double cumulative = particles_.front().weight;
  std::size_t k = 0;
  for (int m = 0; m < n; ++m) {
    const double u = u0 + static_cast<double>(m) / n;
    while (u > cumulative && k + 1 < particles_.size()) cumulative += particles_[++k].weight;
    out.push_back(particles_[k]);
    out.back().weight = 1.0 / n;
    if (config_.keep_lineage) resample_parent_[static_cast<std::size_t>(m)] = static_cast<int>(k);
  }
  resampled_ = config_.keep_lineage;
  particles_.swap(out);
  ++stats_.resamples;
}

void ParticleFilter::computeEstimate() {
  // One pass: total weight, moments (spread of the whole set) and the bounding box of the living.
  double sw = 0.0, mx = 0.0, my = 0.0, mxx = 0.0, myy = 0.0;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& p : particles_) {
    if (p.weight <= 0.0) continue;
    sw += p.weight;
    mx += p.weight * p.x;
    my += p.weight * p.y;
    mxx += p.weight * p.x * p.x;
    myy += p.weight * p.y * p.y;
    x0 = std::min(x0, p.x);  // inline, unlike fmin / fmax (libm calls)
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  if (!(sw > 0.0)) return;
  mx /= sw;
  my /= sw;
  stats_.spread = std::sqrt(std::fmax(0.0, mxx / sw - mx * mx + myy / sw - my * my));

  // Clusters: 8-connected occupied cells of a dense grid over the particles' bounding box (the
  // cell size doubles until the box has at most 2^22 cells).
  double cell = config_.cluster_cell_size;
  long nx = 0, ny = 0;
  for (;;) {
    nx = static_cast<long>(std::floor((x1 - x0) / cell)) + 1;
    ny = static_cast<long>(std::floor((y1 - y0) / cell)) + 1;
    if (nx * ny <= (1L << 22)) break;
    cell *= 2.0;
  }
  const double inv_cell = 1.0 / cell;
  // Scratch buffers kept from step to step (no allocation per step once grown).
  // The grid has a border of empty cells (no bounds test in the flood fill); labels are the same
  // whatever the fill's order, cluster numbers follow particle order.
  const int stride = static_cast<int>(nx) + 2;
  std::vector<int>& label = label_;
  std::vector<int>& cell_of = cell_of_;  // padded cell, then (after labelling) cluster; -1 dead
  label.assign(static_cast<std::size_t>(stride) * static_cast<std::size_t>(ny + 2),
               -2);  // -2 empty, -1 unlabelled
  cell_of.resize(particles_.size());
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const auto& p = particles_[k];
    if (p.weight <= 0.0) {
      cell_of[k] = -1;
      continue;
    }
    const long cx = std::min(nx - 1, static_cast<long>((p.x - x0) * inv_cell));
    const long cy = std::min(ny - 1, static_cast<long>((p.y - y0) * inv_cell));
    cell_of[k] = static_cast<int>(cy + 1) * stride + static_cast<int>(cx + 1);
    label[cell_of[k]] = -1;
  }
  const int neighbours[8] = {-stride - 1, -stride,    -stride + 1, -1,
                             1,           stride - 1, stride,      stride + 1};
  int clusters = 0;
  // Each cell is pushed at most once: a stack of one slot per living particle suffices.
  std::vector<int>& stack = stack_;
  if (stack.size() < particles_.size()) stack.resize(particles_.size());
  std::vector<double>& cluster_weight = cluster_weight_;
  cluster_weight.clear();
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const int start = cell_of[k];
    if (start < 0) continue;
    if (label[start] == -1) {
      label[start] = clusters;
      int* const base = stack.data();
      int* top = base;
      *top++ = start;
      while (top != base) {
        const int c = *--top;
        for (const int d : neighbours) {
          const int u = c + d;
          if (label[u] == -1) {
            label[u] = clusters;
            *top++ = u;
          }
        }
      }
      ++clusters;
      cluster_weight.push_back(0.0);
    }
    cell_of[k] = label[start];
    cluster_weight[cell_of[k]] += particles_[k].weight;
  }
  // The largest weight; labels follow particle order, so ties go to the earliest particle.
  int best = 0;
  for (int c = 1; c < clusters; ++c) {
    if (cluster_weight[c] > cluster_weight[best]) best = c;
  }
  // Weighted mean and covariance of the main cluster in one pass (moments about a reference:
  // its first particle for x, y, and for the heading offset, whose mean is taken on the circle's
  // tangent at that reference: the offsets d = wrap(b - b_ref) averaged, exact for a cluster
  // narrower than a half turn, and no sine or cosine per particle).
  std::size_t first = 0;
  while (cell_of[first] != best) ++first;
  const double rx = particles_[first].x, ry = particles_[first].y;
  const double rb = particles_[first].heading_offset;
  double w = 0.0, sc = 0.0;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mm = Eigen::Matrix3d::Zero();
  for (std::size_t k = first; k < particles_.size(); ++k) {
    const auto& p = particles_[k];
    if (cell_of[k] != best) continue;
    const Eigen::Vector3d d(p.x - rx, p.y - ry, wrapAngle(p.heading_offset - rb));
    w += p.weight;
    sc += p.weight * p.scale;
    m += p.weight * d;
    mm.noalias() += p.weight * d * d.transpose();
  }
  m /= w;
  PoseEstimate e;
  e.x = rx + m.x();
  e.y = ry + m.y();
  e.scale = sc / w;
  e.heading_offset = wrapAngle(rb + m.z());
  e.yaw = wrapAngle(reference_heading_ + e.heading_offset);
  e.covariance = mm / w - m * m.transpose();
  e.covariance = 0.5 * (e.covariance + e.covariance.transpose()).eval();
  for (int r = 0; r < 3; ++r) e.covariance(r, r) = std::fmax(0.0, e.covariance(r, r));
  e.cluster_weight = w / sw;
  e.clusters = clusters;
  estimate_ = e;
}

}  // namespace pdr_localization
