#include "pdr_sim/walk_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr_sim {
namespace {

double headingOf(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

// Pelvis drop at double support of an inverted pendulum of leg length l with the feet L apart.
double pendulumDrop(double leg, double step_length, double gain) {
  const double half = std::min(0.5 * step_length, 0.95 * leg);
  return gain * (leg - std::sqrt(leg * leg - half * half));
}

}  // namespace

WalkTrajectory::WalkTrajectory(const Scenario& scenario, std::mt19937_64& rng)
    : walker_(scenario.walker), mounting_(scenario.mounting), hip_height_(walker_.legLength()) {
  const std::string problem = validate(scenario);
  if (!problem.empty()) throw std::invalid_argument("scenario '" + scenario.name + "': " + problem);
  if (scenario.route.empty()) {
    throw std::invalid_argument("scenario '" + scenario.name + "': a walk needs a route");
  }
  const std::vector<SectionPlan> plans = buildSections(scenario);
  const double heading0 = headingOf(scenario.route.front().to - scenario.start);

  double t = 0.0;
  phases_.push_back({Phase::Kind::kStill, 0.0, scenario.still_before, scenario.start, heading0,
                     heading0, -1, 0, 0, scenario.start_z});
  t = scenario.still_before;
  const double walk_until = scenario.duration - scenario.still_after;
  while (true) {
    for (const SectionPlan& plan : plans) {
      t = planSection(plan.section, t, rng);
      const Route& route = sections_.back();
      const double h = route.endHeading();
      const double z = plan.section.ground.endHeight();
      if (plan.stop > 0.0) {
        phases_.push_back({Phase::Kind::kStill, t, t + plan.stop, route.end(), h, h, -1, 0, 0, z});
        t += plan.stop;
      }
      if (plan.turn != 0.0) {
        const double dt = std::max(1.0, std::abs(plan.turn) / walker_.turn_rate);
        phases_.push_back(
            {Phase::Kind::kTurn, t, t + dt, route.end(), h, h + plan.turn, -1, 0, 0, z});
        t += dt;
      }
    }
    if (!scenario.repeat || scenario.duration <= 0.0 || t >= walk_until) break;
    // The route is closed (validate() checks it): turn back to the first heading, walk again.
    const double h = sections_.back().endHeading();
    const double turn = angleDiff(heading0, h);
    if (std::abs(turn) > 1e-9) {
      const double dt = std::max(1.0, std::abs(turn) / walker_.turn_rate);
      phases_.push_back({Phase::Kind::kTurn, t, t + dt, sections_.back().end(), h, h + turn, -1, 0,
                         0, grounds_.back().endHeight()});
      t += dt;
    }
  }
  if (scenario.repeat && scenario.duration > 0.0) {
    truncateAt(walk_until);
    t = phases_.back().t1;
  }
  const Phase& last = phases_.back();
  Eigen::Vector2d end_position = last.position;
  double end_heading = last.heading1;
  double end_ground = last.ground;
  if (last.kind == Phase::Kind::kWalk) {
    const PlannedStep& final_step = steps_[last.first_step + last.step_count - 1];
    const double s_end = final_step.s0 + final_step.length;
    end_position = sections_[last.section].position(s_end);
    end_heading = sections_[last.section].heading(s_end);
    end_ground = grounds_[last.section].height(s_end);
  }
  phases_.push_back({Phase::Kind::kStill, t, t + scenario.still_after, end_position, end_heading,
                     end_heading, -1, 0, 0, end_ground});
  duration_ = t + scenario.still_after;
}

std::vector<WalkTrajectory::SectionPlan> WalkTrajectory::buildSections(
    const Scenario& scenario) const {
  std::vector<SectionPlan> plans;
  const std::vector<Waypoint>& route = scenario.route;
  auto gaitOf = [&](const Waypoint& w) {
    return std::make_pair(w.step_length > 0.0 ? w.step_length : scenario.step_length,
                          w.cadence > 0.0 ? w.cadence : scenario.cadence);
  };
  Section current;
  double d_in = 0.0;  // the current leg starts this far past its waypoint (previous fillet)
  double z = scenario.start_z;  // the floor's height at the previous waypoint
  for (size_t i = 0; i < route.size(); ++i) {
    // The floor's height: a knot at every waypoint (the middle of its fillet when rounded).
    if (current.ground.empty()) current.ground.addKnot(0.0, z);
    z = route[i].z.value_or(z);
    const Eigen::Vector2d a = i == 0 ? scenario.start : route[i - 1].to;
    const Eigen::Vector2d b = route[i].to;
    const Eigen::Vector2d dir = (b - a).normalized();
    const auto [length, cadence] = gaitOf(route[i]);
    const Eigen::Vector2d line_start = a + d_in * dir;
    const bool has_next = i + 1 < route.size();
    const double turn =
        has_next ? angleDiff(headingOf(route[i + 1].to - b), headingOf(b - a)) : 0.0;

    if (!has_next || route[i].stop > 0.0 || std::abs(turn) > scenario.turn_in_place) {
      current.route.addLine(line_start, b);
      current.zones.push_back({current.route.length(), length, cadence});
      current.ground.addKnot(current.route.length(), z);
      plans.push_back({std::move(current), route[i].stop, turn});
      current = Section{};
      d_in = 0.0;
      continue;
    }
    if (std::abs(turn) < 1e-9) {
      current.route.addLine(line_start, b);
      current.zones.push_back({current.route.length(), length, cadence});
      current.ground.addKnot(current.route.length(), z);
      d_in = 0.0;
      continue;
    }
    // Round the corner: the fillet's tangent points stay within 45 % of either leg.
    const double tan_half = std::tan(0.5 * std::abs(turn));
    const double next_length = (route[i + 1].to - b).norm();
    const double d =
        std::min(scenario.fillet_radius * tan_half, 0.45 * std::min((b - a).norm(), next_length));
    current.route.addLine(line_start, b - d * dir);
    current.zones.push_back({current.route.length(), length, cadence});
    const double arc_start = current.route.length();
    current.route.addArc(d / tan_half, turn);
    current.ground.addKnot(0.5 * (arc_start + current.route.length()), z);
    const auto [next_len, next_cad] = gaitOf(route[i + 1]);
    current.zones.push_back({current.route.length(), next_len, next_cad});
    d_in = d;
  }
  return plans;
}

double WalkTrajectory::planSection(const Section& section, double t_start, std::mt19937_64& rng) {
  const double total = section.route.length();
  // Each zone's expected steps (its length over its step length), cumulated: step k belongs to
  // the zone whose share of the count holds k + 1/2 (scaled to the rounded count), so a zone of
  // short steps (stairs) gets its many short steps.
  std::vector<double> cumulative_steps;
  double expected_steps = 0.0;
  double s_prev = 0.0;
  for (const GaitZone& z : section.zones) {
    expected_steps += (z.s_end - s_prev) / z.step_length;
    cumulative_steps.push_back(expected_steps);
    s_prev = z.s_end;
  }
  const int n = std::max(1, static_cast<int>(std::lround(expected_steps)));
  auto zoneOfStep = [&](int k) -> const GaitZone& {
    const double at = (k + 0.5) * expected_steps / n;
    for (std::size_t i = 0; i < section.zones.size(); ++i) {
      if (at < cumulative_steps[i]) return section.zones[i];
    }
    return section.zones.back();
  };

  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> lengths(n), nominal(n), durations(n);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const GaitZone& z = zoneOfStep(k);
    const double dl = normal(rng), dt = normal(rng);  // drawn always: a stable random stream
    lengths[k] = z.step_length * std::max(0.3, 1.0 + walker_.length_sd * dl);
    nominal[k] = std::max(0.3, 1.0 + walker_.cadence_sd * dt) / z.cadence;
    sum += lengths[k];
  }
  for (double& l : lengths) l *= total / sum;  // the section ends exactly on a heel strike

  const int section_index = static_cast<int>(sections_.size());
  sections_.push_back(section.route);
  grounds_.push_back(section.ground);
  const double c = walker_.speed_oscillation;
  const double leg = hip_height_;
  auto boundarySpeed = [&](int j) {  // speed at the boundary before step j
    if (j <= 0 || j >= n) return 0.0;
    return (1.0 + c) * 0.5 * (lengths[j - 1] / nominal[j - 1] + lengths[j] / nominal[j]);
  };
  // Starting and stopping: the speed ramps linearly between rest and the boundary speed, so
  // the step takes 2 / (1 + c) of its nominal time (gait initiation is slower than gait).
  for (int k = 0; k < n; ++k) {
    durations[k] = nominal[k] * ((k == 0 || k == n - 1) ? 2.0 / (1.0 + c) : 1.0);
  }
  auto boundaryDrop = [&](int j) {
    if (j <= 0 || j >= n) return 0.0;
    return pendulumDrop(leg, 0.5 * (lengths[j - 1] + lengths[j]), walker_.vertical_gain);
  };

  const int first = static_cast<int>(steps_.size());
  double t = t_start, s = 0.0;
  for (int k = 0; k < n; ++k) {
    PlannedStep step;
    step.index = first + k;
    step.section = section_index;
    step.in_section = k;
    step.t0 = t;
    step.duration = durations[k];
    step.s0 = s;
    step.length = lengths[k];
    step.v0 = boundarySpeed(k);
    step.v1 = boundarySpeed(k + 1);
    step.depth0 = boundaryDrop(k);
    step.depth1 = boundaryDrop(k + 1);
    step.first = k == 0;
    step.last = k == n - 1;
    step.impact = walker_.heel_strike_accel +
                  walker_.heel_strike_accel_per_speed * step.length / step.duration;
    step.impact_heading = section.route.heading(std::min(s + step.length, total));
    steps_.push_back(step);
    t += durations[k];
    s += lengths[k];
  }
  Phase walk;
  walk.kind = Phase::Kind::kWalk;
  walk.t0 = t_start;
  walk.t1 = t;
  walk.section = section_index;
  walk.first_step = first;
  walk.step_count = n;
  phases_.push_back(walk);
  return t;
}

void WalkTrajectory::truncateAt(double t_end) {
  // Keep every phase that starts before t_end and, in a walk, the steps that end by then (at
  // least one); the final step then slows to a stop.
  while (phases_.size() > 1 && phases_.back().t0 >= t_end) phases_.pop_back();
  Phase& last = phases_.back();
  if (last.kind == Phase::Kind::kWalk) {
    int keep = last.first_step;
    while (keep < last.first_step + last.step_count &&
           steps_[keep].t0 + steps_[keep].duration <= t_end) {
      ++keep;
    }
    keep = std::max(keep, last.first_step + 1);
    PlannedStep& final_step = steps_[keep - 1];
    final_step.last = true;
    final_step.v1 = 0.0;
    final_step.depth1 = 0.0;
    last.step_count = keep - last.first_step;
    last.t1 = final_step.t0 + final_step.duration;
  }
  int steps_kept = 0;
  for (const Phase& p : phases_) {
    if (p.kind == Phase::Kind::kWalk) steps_kept = p.first_step + p.step_count;
  }
  steps_.resize(steps_kept);
}

WalkTrajectory::BodyState WalkTrajectory::walkState(const PlannedStep& step, double t) const {
  const double tau = std::clamp((t - step.t0) / step.duration, 0.0, 1.0);
  // No speed oscillation while starting or stopping: the speed ramps (see planSection).
  const double c = (step.first || step.last) ? 0.0 : walker_.speed_oscillation;
  const double L = step.length;
  const double T = step.duration;
  // Cubic Hermite from 0 to L with end slopes (in tau) that, with the oscillation's slope c L,
  // give the boundary speeds.
  const double m0 = step.v0 * T - c * L;
  const double m1 = step.v1 * T - c * L;
  const double t2 = tau * tau, t3 = t2 * tau;
  double progress = (t3 - 2.0 * t2 + tau) * m0 + (-2.0 * t3 + 3.0 * t2) * L + (t3 - t2) * m1;
  // Starting from (or stopping to) rest: a quartic a tau^3 + b tau^4 with zero speed and zero
  // acceleration at rest, so the walker's forward acceleration builds up smoothly (no jump of
  // jerk at the start) and, with the planned duration (v T = 2 L), is zero again at the heel
  // strike: gait initiation accelerates the body mostly in the middle of the first step.
  if (step.first && !step.last && step.v0 == 0.0) {
    progress = (4.0 * L - m1) * t3 + (m1 - 3.0 * L) * t3 * tau;
  } else if (step.last && !step.first && step.v1 == 0.0) {
    const double u = 1.0 - tau, u3 = u * u * u;
    progress = L - ((4.0 * L - m0) * u3 + (m0 - 3.0 * L) * u3 * u);
  }
  const double s = step.s0 + progress + c * L / (2.0 * M_PI) * std::sin(2.0 * M_PI * tau);

  const Route& route = sections_[step.section];
  const double h = route.heading(s);
  const double envelope =
      (step.first ? smootherStep(tau) : 1.0) * (step.last ? smootherStep(1.0 - tau) : 1.0);
  const double stride_phase = M_PI * (step.in_section + tau);
  const double sway = walker_.lateral_sway * std::sin(stride_phase) * envelope;
  const double w = t2 * (3.0 - 2.0 * tau);
  const double drop =
      (step.depth0 * (1.0 - w) + step.depth1 * w) * 0.5 * (1.0 + std::cos(2.0 * M_PI * tau));

  BodyState b;
  b.ground = grounds_[step.section].height(s);
  b.xy = route.position(s) + sway * Eigen::Vector2d(-std::sin(h), std::cos(h));
  b.dz = -drop;
  b.yaw = h + walker_.trunk_yaw * std::sin(stride_phase) * envelope;
  b.roll = walker_.trunk_roll * std::cos(stride_phase) * envelope;
  b.pitch = walker_.trunk_pitch * std::sin(2.0 * M_PI * tau) * envelope;
  return b;
}

void WalkTrajectory::addImpacts(double t, BodyState& b) const {
  const double w = walker_.heel_strike_width;
  if (!(walker_.heel_strike_accel > 0.0 || walker_.heel_strike_accel_per_speed > 0.0)) return;
  // Contacts (step ends) are in time order: the first one that ends after t - 6 w.
  auto it =
      std::lower_bound(steps_.begin(), steps_.end(), t - 6.0 * w,
                       [](const PlannedStep& st, double v) { return st.t0 + st.duration < v; });
  for (; it != steps_.end() && it->t0 + it->duration <= t + 6.0 * w; ++it) {
    const double u = (t - (it->t0 + it->duration)) / w;
    const double shape = w * w * std::exp(-0.5 * u * u);
    b.dz -= it->impact * shape;
    const double along = walker_.heel_strike_braking * it->impact * shape;
    b.xy += along * Eigen::Vector2d(std::cos(it->impact_heading), std::sin(it->impact_heading));
  }
}

WalkTrajectory::BodyState WalkTrajectory::bodyState(double t) const {
  auto it = std::upper_bound(phases_.begin(), phases_.end(), t,
                             [](double v, const Phase& p) { return v < p.t0; });
  const Phase& p = it == phases_.begin() ? phases_.front() : *(it - 1);
  BodyState b{p.position, 0.0, p.heading0, 0.0, 0.0, p.ground};
  switch (p.kind) {
    case Phase::Kind::kStill:
      return b;
    case Phase::Kind::kTurn:
      b.yaw = p.heading0 + (p.heading1 - p.heading0) * smootherStep((t - p.t0) / (p.t1 - p.t0));
      return b;
    case Phase::Kind::kWalk: {
      const auto first = steps_.begin() + p.first_step;
      const auto end = first + p.step_count;
      auto s = std::upper_bound(first, end, t,
                                [](double v, const PlannedStep& st) { return v < st.t0; });
      return walkState(s == first ? *first : *(s - 1), t);
    }
  }
  return b;
}

Pose WalkTrajectory::bodyPose(double t) const {
  BodyState b = bodyState(t);
  addImpacts(t, b);
  Pose pose;
  pose.position = Eigen::Vector3d(b.xy.x(), b.xy.y(), b.ground + hip_height_ + b.dz);
  pose.orientation = fromYawPitchRoll(b.yaw, b.pitch, b.roll);
  return pose;
}

double WalkTrajectory::groundHeight(double t) const { return bodyState(t).ground; }

Pose WalkTrajectory::sensorPose(double t) const {
  const Pose body = bodyPose(t);
  Pose sensor;
  sensor.orientation =
      body.orientation * fromYawPitchRoll(mounting_.yaw, mounting_.pitch, mounting_.roll);
  sensor.position = body.position + body.orientation * mounting_.lever_arm;
  return sensor;
}

std::vector<TruthStep> WalkTrajectory::truthSteps() const {
  std::vector<TruthStep> out;
  out.reserve(steps_.size());
  for (const PlannedStep& st : steps_) {
    const Route& route = sections_[st.section];
    const Eigen::Vector2d a = route.position(st.s0);
    const Eigen::Vector2d b = route.position(st.s0 + st.length);
    TruthStep truth;
    truth.index = st.index;
    truth.t = st.t0 + st.duration;
    truth.duration = st.duration;
    truth.length = (b - a).norm();
    truth.heading = headingOf(b - a);
    truth.position = b;
    truth.z = grounds_[st.section].height(st.s0 + st.length);
    out.push_back(truth);
  }
  return out;
}

}  // namespace pdr_sim
