// ForwardAxisEstimator on synthetic motions with a known mounting, and its refusals: standing,
// a bounce without horizontal motion, a sway without a step-periodic horizontal motion, and a
// forward oscillation whose phase to the vertical one carries no sign. Then the pipeline's
// guard and forward_axis_auto on a walk made of the same motion.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/forward_axis_estimator.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

// A walker (world frame: x forward, z up) at step frequency f: vertical displacement
// z = -bounce cos(w t) (lowest at double support, t = 0, highest at mid-stance), forward velocity
// v + surge_sign * surge cos(w t + surge_phase) (surge_sign +1: fastest where lowest, the
// inverted pendulum), lateral sway sway sin(w t / 2) (the stride). Heading turns at yaw_rate.
struct Motion {
  double f = 1.8;            // [Hz]
  double bounce = 0.025;     // [m]
  double surge = 0.15;       // [m/s]
  double surge_phase = 0.0;  // [rad]
  double sway = 0.02;        // [m]
  double noise = 0.3;        // [m/s^2] white, per axis
  double yaw_rate = 0.0;     // [rad/s]
  bool walking = true;
};

struct Sample {
  double t;
  Eigen::Vector3d accel, gyro, up;  // body axes
};

// Specific force and rates in body axes for a body mounted with `mount` (body -> walker frame).
std::vector<Sample> simulate(const Motion& m, const Eigen::Matrix3d& mount, double duration,
                             unsigned seed, double rate = 100.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Sample> out;
  const double w = 2.0 * M_PI * m.f;
  for (int i = 0; i < static_cast<int>(duration * rate); ++i) {
    const double t = i / rate;
    Eigen::Vector3d a_walker = Eigen::Vector3d::Zero();  // [m/s^2] walker frame
    if (m.walking) {
      a_walker.x() = -m.surge * w * std::sin(w * t + m.surge_phase);
      a_walker.y() = -m.sway * 0.25 * w * w * std::sin(0.5 * w * t);
      a_walker.z() = m.bounce * w * w * std::cos(w * t);
    }
    const double psi = m.yaw_rate * t;
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // Centripetal acceleration of a turn at the walking speed 1.2 m/s.
    if (m.walking) a_walker.y() += 1.2 * m.yaw_rate;
    const Eigen::Matrix3d body_to_world = rz * mount;
    Sample s;
    s.t = t;
    s.accel = body_to_world.transpose() * (rz * a_walker + Eigen::Vector3d(0, 0, kG));
    s.accel += m.noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.gyro = body_to_world.transpose() * Eigen::Vector3d(0, 0, m.yaw_rate);
    s.up = body_to_world.transpose() * Eigen::Vector3d::UnitZ();
    out.push_back(s);
  }
  return out;
}

ForwardAxisEstimator run(const Motion& m, const Eigen::Matrix3d& mount, double duration,
                         unsigned seed = 1) {
  ForwardAxisEstimator e;
  double last = 0.0;
  bool first = true;
  for (const Sample& s : simulate(m, mount, duration, seed)) {
    e.update(first ? 0.0 : s.t - last, s.accel, s.up, m.yaw_rate, true);
    first = false;
    last = s.t;
  }
  return e;
}

std::vector<Eigen::Matrix3d> mounts() {
  auto aa = [](double deg, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(deg * kDeg, axis.normalized()).toRotationMatrix();
  };
  return {Eigen::Matrix3d::Identity(),       aa(90, Eigen::Vector3d::UnitZ()),
          aa(180, Eigen::Vector3d::UnitZ()), aa(-100, Eigen::Vector3d::UnitX()),
          aa(73, Eigen::Vector3d(1, -2, 3)), aa(150, Eigen::Vector3d(-0.3, 1, 0.2))};
}

TEST(ForwardAxisEstimator, FindsTheForwardAxisOfAnyMounting) {
  for (const Eigen::Matrix3d& mount : mounts()) {
    const ForwardAxisEstimator e = run(Motion{}, mount, 40.0);
    const Eigen::Vector3d truth = mount.transpose() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d up = mount.transpose() * Eigen::Vector3d::UnitZ();
    ASSERT_TRUE(e.axis().has_value()) << "windows " << e.estimate().windows << " sigma "
                                      << e.estimate().sigma << " sign " << e.estimate().sign_score;
    EXPECT_LT(horizontalAngle(*e.axis(), truth, up), 2.0 * kDeg);
    EXPECT_NEAR(e.axis()->dot(up), 0.0, 1e-6);  // horizontal
    EXPECT_LE(e.estimate().sigma, e.config().max_sigma);
  }
}

TEST(ForwardAxisEstimator, SignFollowsThePendulumPhase) {
  // The same motion with the surge reversed (fastest where highest): the estimate turns round.
  // It is the phase that says forward, nothing else.
  Motion reversed;
  reversed.surge_phase = M_PI;
  const Eigen::Matrix3d mount = mounts()[4];
  const ForwardAxisEstimator e = run(reversed, mount, 40.0);
  ASSERT_TRUE(e.axis().has_value());
  const Eigen::Vector3d back = -(mount.transpose() * Eigen::Vector3d::UnitX());
  EXPECT_LT(horizontalAngle(*e.axis(), back, mount.transpose() * Eigen::Vector3d::UnitZ()),
            2.0 * kDeg);
}

TEST(ForwardAxisEstimator, ThroughSlowTurnsAndRefusingWindowsWithFastOnes) {
  Motion slow;
  slow.yaw_rate = 0.1;  // 0.2 rad per 2 s window: a curve, kept
  const Eigen::Matrix3d mount = mounts()[3];
  const ForwardAxisEstimator e = run(slow, mount, 40.0);
  ASSERT_TRUE(e.axis().has_value());
  EXPECT_LT(horizontalAngle(*e.axis(), mount.transpose() * Eigen::Vector3d::UnitX(),
                            mount.transpose() * Eigen::Vector3d::UnitZ()),
            2.0 * kDeg);
  Motion fast;
  fast.yaw_rate = 0.5;  // 1 rad per window: every window is a turn
  const ForwardAxisEstimator t = run(fast, mount, 40.0);
  EXPECT_FALSE(t.axis().has_value());
  EXPECT_EQ(t.estimate().windows, 0u);
  EXPECT_GE(t.estimate().turn_windows, 15u);
}

TEST(ForwardAxisEstimator, RefusesWhatTheMotionDoesNotDetermine) {
  const Eigen::Matrix3d mount = mounts()[4];
  Motion still;
  still.walking = false;
  {
    ForwardAxisEstimator e;
    double last = 0.0;
    for (const Sample& s : simulate(still, mount, 60.0, 2)) {
      e.update(s.t - last, s.accel, s.up, 0.0, false);  // the moving index says still
      last = s.t;
    }
    EXPECT_FALSE(e.axis().has_value());
    EXPECT_EQ(e.estimate().windows, 0u);
  }
  // Noise alone, even when said to be walking.
  EXPECT_FALSE(run(still, mount, 120.0, 3).axis().has_value());
  // A bounce without horizontal motion.
  Motion bounce;
  bounce.surge = 0.0;
  bounce.sway = 0.0;
  EXPECT_FALSE(run(bounce, mount, 120.0, 4).axis().has_value());
  // A lateral sway at the stride frequency and the bounce, no surge: the sway is not step
  // periodic, so it has no axis to give.
  Motion sway = bounce;
  sway.sway = 0.04;
  EXPECT_FALSE(run(sway, mount, 120.0, 5).axis().has_value());
  // A surge in quadrature with the bounce: the axis is there, the sign is not.
  Motion quadrature;
  quadrature.surge_phase = M_PI / 2.0;
  const ForwardAxisEstimator q = run(quadrature, mount, 120.0, 6);
  EXPECT_FALSE(q.axis().has_value());
  EXPECT_LT(q.estimate().sigma, 0.05);  // the axis alone is well determined
  EXPECT_LT(q.estimate().sign_score, 3.0);
}

TEST(ForwardAxisEstimator, BadParametersNameThemselves) {
  ForwardAxisConfig c;
  c.window = 0.1;
  try {
    ForwardAxisEstimator e(c);
    FAIL() << "no error";
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("forward_estimate.window = 0.1"), std::string::npos)
        << err.what();
  }
  PipelineConfig p;
  p.forward_estimate.max_sigma = -1.0;
  EXPECT_THROW(FusionPipeline{p}, ConfigError);
  try {
    validate(p, "parameter /step_node/", "/");
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("/step_node/forward_estimate/max_sigma"),
              std::string::npos)
        << err.what();
  }
  PipelineConfig tol;
  tol.forward_axis_tolerance = 0.0;
  EXPECT_THROW(FusionPipeline{tol}, ConfigError);
}

// The pipeline on the motion above (3 s standing first, for the attitude's start).
std::vector<ImuSample> walk(const Eigen::Matrix3d& mount, double duration, unsigned seed) {
  Motion stand;
  stand.walking = false;
  stand.noise = 0.02;
  std::vector<ImuSample> out;
  for (const Sample& s : simulate(stand, mount, 3.0, seed)) {
    out.push_back({s.t, s.accel, s.gyro, std::nullopt});
  }
  Motion m;
  m.noise = 0.1;
  for (const Sample& s : simulate(m, mount, duration, seed + 1)) {
    out.push_back({3.0 + s.t, s.accel, s.gyro, std::nullopt});
  }
  return out;
}

TEST(ForwardAxisEstimator, PipelineGuardNamesAWrongAxis) {
  const Eigen::Matrix3d mount = mounts()[4];
  const Eigen::Vector3d truth = mount.transpose() * Eigen::Vector3d::UnitX();
  for (const bool wrong : {false, true}) {
    PipelineConfig c;
    // Wrong: the body axis 90 degrees from forward about the vertical (the lateral one).
    c.forward_axis = wrong ? Eigen::Vector3d(mount.transpose() * Eigen::Vector3d::UnitY()) : truth;
    FusionPipeline p{c};
    for (const ImuSample& s : walk(mount, 40.0, 7)) p.process(s);
    ASSERT_TRUE(p.forwardAxisMismatch().has_value());
    EXPECT_EQ(p.forwardAxisMismatched(), wrong);
    EXPECT_NEAR(*p.forwardAxisMismatch(), wrong ? M_PI / 2 : 0.0, 3.0 * kDeg);
  }
}

TEST(ForwardAxisEstimator, PipelineAutoTakesTheEstimateOnceKnown) {
  const Eigen::Matrix3d mount = mounts()[5];
  PipelineConfig c;
  c.forward_axis_auto = true;
  FusionPipeline p{c};
  int before_lock_valid = 0, after_lock_invalid = 0, steps = 0;
  std::vector<double> directions;
  for (const ImuSample& s : walk(mount, 40.0, 9)) {
    const auto o = p.process(s);
    if (!o || !o->initialised) continue;
    for (const StepEvent& e : o->steps) {
      ++steps;
      if (!p.forwardAxisLocked() && e.heading_valid) ++before_lock_valid;
    }
    if (p.forwardAxisLocked() && !o->heading_valid) ++after_lock_invalid;
  }
  ASSERT_TRUE(p.forwardAxisLocked());
  EXPECT_EQ(before_lock_valid, 0);
  EXPECT_EQ(after_lock_invalid, 0);
  // The axis taken is the mounting's forward axis; the walk's heading is then the world's
  // forward (the walker faces +x from its start: yaw 0 relative to the start heading).
  const Eigen::Vector3d truth = mount.transpose() * Eigen::Vector3d::UnitX();
  EXPECT_LT(horizontalAngle(p.forwardAxis(), truth, mount.transpose() * Eigen::Vector3d::UnitZ()),
            2.0 * kDeg);
  // Steps were counted all along (vertical acceleration before the lock): 1.8 per second.
  EXPECT_NEAR(steps, 1.8 * 40.0, 4.0);
}

// Time going back (a bag played in a loop) restarts the pipeline as at start, the forward axis
// from the walk and, with forward_axis_auto, its lock included: the second pass gives the same
// steps (times, indices, validity) and the same lock as the first.
TEST(ForwardAxisEstimator, PipelineAutoRestartsWhenTimeGoesBack) {
  const Eigen::Matrix3d mount = mounts()[5];
  PipelineConfig c;
  c.forward_axis_auto = true;
  FusionPipeline p{c};
  struct Pass {
    std::vector<StepEvent> steps;
    double lock_time = -1.0;
    bool locked_at_first_sample = false;
  };
  const std::vector<ImuSample> samples = walk(mount, 40.0, 9);
  std::vector<Pass> passes(2);
  for (Pass& pass : passes) {
    bool first = true;
    for (const ImuSample& s : samples) {
      const auto o = p.process(s);
      if (first) pass.locked_at_first_sample = p.forwardAxisLocked();
      first = false;
      if (o) pass.steps.insert(pass.steps.end(), o->steps.begin(), o->steps.end());
    }
    ASSERT_TRUE(p.forwardAxisLocked());
    pass.lock_time = p.forwardAxisLockTime();
  }
  EXPECT_FALSE(passes[1].locked_at_first_sample);
  EXPECT_EQ(p.counters().time_backwards, 1u);
  EXPECT_DOUBLE_EQ(passes[1].lock_time, passes[0].lock_time);
  ASSERT_EQ(passes[1].steps.size(), passes[0].steps.size());
  for (std::size_t i = 0; i < passes[0].steps.size(); ++i) {
    EXPECT_DOUBLE_EQ(passes[1].steps[i].t, passes[0].steps[i].t) << i;
    EXPECT_EQ(passes[1].steps[i].index, passes[0].steps[i].index) << i;
    EXPECT_EQ(passes[1].steps[i].heading_valid, passes[0].steps[i].heading_valid) << i;
  }
}

}  // namespace
}  // namespace pdr_fusion
