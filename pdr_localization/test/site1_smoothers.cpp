#include "site1_smoothers.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace pdr_localization {
namespace {

// The steps the evaluation filters: those from the first waypoint on.
std::vector<StepInput> walkSteps(const std::vector<StepInput>& steps,
                                 const std::vector<Waypoint>& wps) {
  std::vector<StepInput> out;
  for (const auto& s : steps)
    if (s.t >= wps.front().t) out.push_back(s);
  return out;
}

void initAtStart(ParticleFilter& pf, const std::vector<Waypoint>& wps, double start_sigma) {
  pf.initKnownPosition(Eigen::Vector2d(wps.front().x, wps.front().y),
                       Eigen::Matrix2d::Identity() * start_sigma * start_sigma, 0.0);
}

// The weighted circular mean and circular standard deviation of the particles' heading offsets,
// the weighted mean and standard deviation of their scales.
struct OffsetScalePosterior {
  double offset = 0.0, offset_sigma = M_PI, scale = 1.0, scale_sigma = 0.0;
};
OffsetScalePosterior posteriorOf(const std::vector<Particle>& ps) {
  double sw = 0, c = 0, s = 0, m = 0, mm = 0;
  for (const auto& p : ps) {
    sw += p.weight;
    c += p.weight * std::cos(p.heading_offset);
    s += p.weight * std::sin(p.heading_offset);
    m += p.weight * p.scale;
    mm += p.weight * p.scale * p.scale;
  }
  OffsetScalePosterior out;
  if (!(sw > 0)) return out;
  const double r = std::min(1.0, std::hypot(c, s) / sw);
  out.offset = std::atan2(s, c);
  out.offset_sigma = r > 0 ? std::min(M_PI, std::sqrt(-2.0 * std::log(r))) : M_PI;
  out.scale = m / sw;
  out.scale_sigma = std::sqrt(std::max(0.0, mm / sw - out.scale * out.scale));
  return out;
}

// A forward run's estimate after each step (the first point: the start waypoint), lengths times
// length_factor.
std::vector<TrackPoint> causalTrack(const std::vector<StepInput>& walk,
                                    const std::vector<Waypoint>& wps,
                                    std::shared_ptr<const MapConstraint> constraint,
                                    const ParticleFilterConfig& fc, const StepMotionConfig& mc,
                                    uint64_t seed, double start_sigma, double length_factor,
                                    OffsetScalePosterior* end = nullptr) {
  ParticleFilter pf(fc, std::make_shared<StepMotionModel>(mc), std::move(constraint),
                    RandomEngine(seed));
  initAtStart(pf, wps, start_sigma);
  std::vector<TrackPoint> track{{wps.front().t, wps.front().x, wps.front().y}};
  for (StepInput s : walk) {
    s.length *= length_factor;
    s.length_variance *= length_factor * length_factor;
    pf.update(s);
    track.push_back({s.t, pf.estimate().x, pf.estimate().y});
  }
  if (end) *end = posteriorOf(pf.particles());
  return track;
}

// Forward-filter backward-simulation over the stored clouds: clouds[k] the particles after step
// k (k = 0: the initialisation), walk[k] the step from clouds[k] to clouds[k + 1] with its
// heading variance as the filter used it (the increment). The backward kernel weighs a particle i
// of step k for the chosen j of step k + 1 by w_i f(x_j | x_i) g(x_i, x_j): f the motion model's
// density (offset and scale random walks, the step's length and heading noise in polar form with
// its Jacobian 1 / d), g the map's factor of the segment. Returns the mean of `m` trajectories.
std::vector<TrackPoint> backwardSimulation(const std::vector<std::vector<Particle>>& clouds,
                                           const std::vector<StepInput>& walk,
                                           const std::vector<double>& step_times,
                                           const MapConstraint& map, const StepMotionConfig& mc,
                                           int m, uint64_t seed) {
  const std::size_t steps = walk.size();
  std::vector<double> sx(steps + 1, 0.0), sy(steps + 1, 0.0);
  RandomEngine rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto draw = [&](const std::vector<double>& lw, const std::vector<std::size_t>& idx) {
    double mx = -INFINITY;
    for (double v : lw) mx = std::max(mx, v);
    double total = 0;
    for (double v : lw) total += std::exp(v - mx);
    double u = u01(rng) * total;
    for (std::size_t q = 0; q < lw.size(); ++q) {
      u -= std::exp(lw[q] - mx);
      if (u <= 0) return idx[q];
    }
    return idx.back();
  };
  const double sb2 = mc.offset_walk_sigma * mc.offset_walk_sigma;
  const double ss2 = mc.scale_walk_sigma * mc.scale_walk_sigma;
  std::vector<double> lw, lw0;
  std::vector<std::size_t> idx, all;
  for (int traj = 0; traj < m; ++traj) {
    const std::vector<Particle>& last = clouds[steps];
    lw.clear();
    all.clear();
    for (std::size_t i = 0; i < last.size(); ++i)
      if (last[i].weight > 0) {
        lw.push_back(std::log(last[i].weight));
        all.push_back(i);
      }
    std::size_t j = draw(lw, all);
    sx[steps] += last[j].x;
    sy[steps] += last[j].y;
    for (std::size_t k = steps; k-- > 0;) {
      const Particle& pj = clouds[k + 1][j];
      const std::vector<Particle>& cand = clouds[k];
      const StepInput& st = walk[k];
      const double sl =
          std::sqrt(std::max(0.0, st.length_variance) + mc.length_sigma_min * mc.length_sigma_min) *
          (st.scaled ? pj.scale : 1.0);
      const double sh2 =
          std::max(0.0, st.heading_variance) + mc.heading_sigma_min * mc.heading_sigma_min;
      const double len = (st.scaled ? pj.scale : 1.0) * st.length;
      const double yaw = st.heading + pj.heading_offset;
      lw0.clear();
      all.clear();
      double best = -INFINITY;
      for (std::size_t i = 0; i < cand.size(); ++i) {
        const Particle& pi = cand[i];
        if (!(pi.weight > 0)) continue;
        const double db = wrapAngle(pj.heading_offset - pi.heading_offset);
        double l = std::log(pi.weight) - 0.5 * db * db / std::max(sb2, 1e-300);
        if (ss2 > 0) l -= 0.5 * (pj.scale - pi.scale) * (pj.scale - pi.scale) / ss2;
        const double dx = pj.x - pi.x, dy = pj.y - pi.y;
        const double d = std::hypot(dx, dy);
        const double da = wrapAngle(std::atan2(dy, dx) - yaw);
        l -= 0.5 * (d - len) * (d - len) / (sl * sl) + 0.5 * da * da / sh2 + std::log(d + 1e-6);
        lw0.push_back(l);
        all.push_back(i);
        best = std::max(best, l);
      }
      lw.clear();
      idx.clear();
      for (std::size_t q = 0; q < lw0.size(); ++q) {
        if (lw0[q] < best - 30.0) continue;
        const double g = map.weight(cand[all[q]], pj);
        if (!(g > 0)) continue;
        lw.push_back(lw0[q] + std::log(g));
        idx.push_back(all[q]);
      }
      if (lw.empty()) {  // no candidate the map lets through: the most likely move
        j = all[static_cast<std::size_t>(std::max_element(lw0.begin(), lw0.end()) - lw0.begin())];
      } else {
        j = draw(lw, idx);
      }
      sx[k] += cand[j].x;
      sy[k] += cand[j].y;
    }
  }
  std::vector<TrackPoint> out;
  for (std::size_t k = 0; k <= steps; ++k) out.push_back({step_times[k], sx[k] / m, sy[k] / m});
  return out;
}

}  // namespace

std::map<std::string, std::vector<double>> candidateSmootherErrors(
    const std::vector<StepInput>& steps, const std::vector<Waypoint>& wps,
    std::shared_ptr<const MapConstraint> constraint, ParticleFilterConfig fc,
    const StepMotionConfig& mc, uint64_t seed, double start_sigma,
    const SmootherCandidates& which) {
  const std::vector<StepInput> walk = walkSteps(steps, wps);
  const std::size_t n = walk.size();
  std::map<std::string, std::vector<double>> out;
  fc.keep_lineage = true;
  // The forward run (as evaluateTrace's): causal, fixed-lag and whole-walk genealogy, the clouds.
  ParticleFilter pf(fc, std::make_shared<StepMotionModel>(mc), constraint, RandomEngine(seed));
  initAtStart(pf, wps, start_sigma);
  std::vector<double> step_times{wps.front().t};
  std::vector<TrackPoint> causal{{wps.front().t, wps.front().x, wps.front().y}};
  std::vector<std::vector<TrackPoint>> lagged(which.lags.size(), std::vector<TrackPoint>(n + 1));
  std::vector<std::vector<Particle>> clouds;
  std::vector<StepInput> walk_used;  // the steps with the heading variance the filter moved by
  if (which.ffbsi_trajectories > 0) clouds.push_back(pf.particles());
  bool have_v = false;
  double last_v = 0;
  for (const StepInput& s : walk) {
    pf.update(s);
    step_times.push_back(s.t);
    causal.push_back({s.t, pf.estimate().x, pf.estimate().y});
    if (which.ffbsi_trajectories > 0) {
      clouds.push_back(pf.particles());
      StepInput u = s;
      if (fc.heading_variance_increments) {
        const double v = std::max(0.0, s.heading_variance);
        u.heading_variance = have_v ? std::max(0.0, v - last_v) : 0.0;
        last_v = v;
        have_v = true;
      }
      walk_used.push_back(u);
    }
    if (which.lags.empty()) continue;
    const long now = static_cast<long>(step_times.size()) - 1;
    const std::vector<SmoothedPoint> tr = pf.smoothedTrack();
    for (std::size_t li = 0; li < which.lags.size(); ++li) {
      const long k = now - which.lags[li];
      if (k < 0) continue;
      for (const auto& q : tr)
        if (q.step == k) lagged[li][static_cast<std::size_t>(k)] = {step_times[k], q.x, q.y};
    }
  }
  const std::vector<SmoothedPoint> whole = pf.smoothedTrack();
  std::vector<TrackPoint> genealogy;
  for (const auto& q : whole) {
    if (q.step < 0 || q.step > static_cast<long>(n))
      throw std::logic_error("candidateSmootherErrors: smoothed step out of range");
    genealogy.push_back({step_times[static_cast<std::size_t>(q.step)], q.x, q.y});
  }
  out["causal"] = waypointErrors(causal, wps);
  out["genealogy"] = waypointErrors(genealogy, wps);
  for (std::size_t li = 0; li < which.lags.size(); ++li) {
    const long lag = which.lags[li];
    for (const auto& q : whole)  // the last `lag` steps: the whole walk's
      if (q.step > static_cast<long>(n) - lag && q.step >= 0)
        lagged[li][static_cast<std::size_t>(q.step)] = {step_times[q.step], q.x, q.y};
    out["lag" + std::to_string(lag)] = waypointErrors(lagged[li], wps);
  }
  if (which.two_pass) {
    // The second pass: the filter again from the start, its start offset drawn from the first
    // pass's final offset posterior widened by the offset random walk over the walk's n steps
    // (b_0 = b_n - the walk's increments). A different seed from the first pass.
    const OffsetScalePosterior end = posteriorOf(pf.particles());
    const double walk_var = static_cast<double>(n) * mc.offset_walk_sigma * mc.offset_walk_sigma;
    const uint64_t seed2 = seed + 7919;
    auto second = [&](const OffsetScalePosterior& p, bool field, bool scale) {
      ParticleFilterConfig c = fc;
      c.keep_lineage = false;
      c.heading_offset_prior = true;
      c.heading_offset_mean = p.offset;
      c.heading_offset_sigma =
          std::min(M_PI, std::sqrt(p.offset_sigma * p.offset_sigma + walk_var));
      c.heading_offset_sigma = std::max(c.heading_offset_sigma, 1e-3);
      c.mag_observation = fc.mag_observation && field;
      double factor = 1.0;
      if (scale) {
        // The scale's posterior as the prior: lengths times its mean, the spread relative to it,
        // widened by the scale's random walk.
        factor = p.scale;
        c.initial_scale_sigma =
            std::sqrt(p.scale_sigma * p.scale_sigma +
                      static_cast<double>(n) * mc.scale_walk_sigma * mc.scale_walk_sigma) /
            p.scale;
      }
      return waypointErrors(causalTrack(walk, wps, constraint, c, mc, seed2, start_sigma, factor),
                            wps);
    };
    // Map and field both in the prior; the second pass weighs the map again (its heading
    // evidence counted twice) but not the field.
    out["2pass"] = second(end, false, false);
    // The same, the field observed again as well (both counted twice).
    out["2pass+field"] = second(end, true, false);
    // The prior from a first pass without the map (start prior and field only), the second pass
    // with the map and without the field: each observation counted once.
    if (fc.mag_observation) {
      ParticleFilterConfig c = fc;
      c.keep_lineage = false;
      OffsetScalePosterior field_only;
      causalTrack(
          walk, wps,
          std::make_shared<NoConstraint>(Eigen::Vector2d(-1e4, -1e4), Eigen::Vector2d(1e4, 1e4)), c,
          mc, seed, start_sigma, 1.0, &field_only);
      out["2pass-once"] = second(field_only, false, false);
    }
    // Map and field in the prior, offset and scale.
    out["2pass+scale"] = second(end, false, true);
  }
  if (which.ffbsi_trajectories > 0) {
    out["ffbsi"] = waypointErrors(backwardSimulation(clouds, walk_used, step_times, *constraint, mc,
                                                     which.ffbsi_trajectories, seed + 104729),
                                  wps);
  }
  return out;
}

}  // namespace pdr_localization
