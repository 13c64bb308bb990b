// The fusion pipeline (pdr_fusion) on simulated walks with ground truth: attitude, heading drift
// and step counts (Lai et al. 2015, sections 3.1-3.2 and Table 3's straight walks). The walks
// carry the paper's default sensor errors (SensorParams::paperDefaults: its Table 1 / 2 model,
// noise, bias random walk, quantisation), corrected with that model as the paper's calibrated
// module would be; the heading drift is also measured without the correction. Figures are
// printed as [ FIGURE ] lines.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

constexpr double kDeg = 180.0 / M_PI;

struct WalkFigures {
  std::size_t true_steps = 0, detected = 0;
  double tilt_rms_deg = 0.0;  // roll and pitch together, while walking
  double roll_rms_deg = 0.0, pitch_rms_deg = 0.0;
  double drift_deg_per_min = 0.0;  // |yaw error change| from the first to the last step
  double walk_minutes = 0.0;
  std::vector<double> step_times;  // [s] of the detected steps
};

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

WalkFigures runPipeline(const pdr_sim::Scenario& scenario, std::uint64_t seed, bool calibrated) {
  const pdr_sim::SimulationResult sim = pdr_sim::simulate(scenario, seed);
  pdr_fusion::PipelineConfig config;
  if (calibrated) {
    config.accel_calibration = scenario.sensor.accel.model;
    config.gyro_calibration = scenario.sensor.gyro.model;
  }
  // The true start heading (as a walker sets it on the map); drift is measured from there.
  const Eigen::Vector3d e0 = pdr_fusion::eulerFromQuaternion(sim.body_truth.front().orientation);
  config.heading.initial_yaw = wrap(e0.z());
  pdr_fusion::FusionPipeline pipeline(config);
  WalkFigures r;
  r.true_steps = sim.steps.size();
  const double walk_start = sim.steps.front().t - sim.steps.front().duration;
  const double walk_end = sim.steps.back().t;
  double sr = 0.0, sp = 0.0;
  std::size_t n = 0;
  double yaw_err_start = NAN, yaw_err_end = NAN;
  for (std::size_t i = 0; i < sim.samples.size(); ++i) {
    const pdr_sim::ImuSample& s = sim.samples[i];
    pdr_fusion::ImuSample in;
    in.t = s.t;
    in.accel = s.accel;
    in.gyro = s.gyro;
    const auto out = pipeline.process(in);
    if (!out) continue;
    r.detected += out->steps.size();
    for (const auto& st : out->steps) r.step_times.push_back(st.t);
    if (!out->initialised || s.t < walk_start || s.t > walk_end) continue;
    const Eigen::Vector3d truth = pdr_fusion::eulerFromQuaternion(sim.sensor_truth[i].orientation);
    sr += std::pow(wrap(out->roll() - truth.x()), 2);
    sp += std::pow(wrap(out->pitch() - truth.y()), 2);
    ++n;
    // Heading error of the level frame: estimated yaw against the sensor's true yaw.
    const double yaw_err = wrap(out->yaw() - truth.z());
    if (std::isnan(yaw_err_start)) yaw_err_start = yaw_err;
    yaw_err_end = yaw_err;
  }
  for (const auto& st : pipeline.finish()) {
    ++r.detected;
    r.step_times.push_back(st.t);
  }
  r.roll_rms_deg = std::sqrt(sr / n) * kDeg;
  r.pitch_rms_deg = std::sqrt(sp / n) * kDeg;
  r.tilt_rms_deg = std::sqrt((sr + sp) / (2.0 * n)) * kDeg;
  r.walk_minutes = (walk_end - walk_start) / 60.0;
  r.drift_deg_per_min = std::abs(wrap(yaw_err_end - yaw_err_start)) * kDeg / r.walk_minutes;
  return r;
}

TEST(FusionOnSimulation, FiftyOfFiftyStepsOnThePapersStraightWalks) {
  for (const char* name : {"straight_30cm", "straight_60cm", "straight_90cm"}) {
    const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
    for (std::uint64_t seed : {1u, 2u}) {
      const WalkFigures r = runPipeline(sc, seed, true);
      std::printf("[ FIGURE ] %s seed %d: %zu steps detected of %zu\n", name,
                  static_cast<int>(seed), r.detected, r.true_steps);
      EXPECT_EQ(r.true_steps, 50u) << name;
      EXPECT_EQ(r.detected, r.true_steps) << name << " seed " << seed;
    }
  }
}

TEST(FusionOnSimulation, TiltErrorWhileWalking) {
  for (const char* name : {"straight_30cm", "straight_60cm", "straight_90cm", "loop"}) {
    const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
    const WalkFigures r = runPipeline(sc, 3, true);
    std::printf(
        "[ FIGURE ] %s: roll RMS error %.3f deg, pitch RMS error %.3f deg while walking (goal "
        "<= 0.5 deg)\n",
        name, r.roll_rms_deg, r.pitch_rms_deg);
    // Both meet the goal. Pitch used to stay at about 0.65 deg on the 60 and 90 cm walks: each
    // sample's accelerometer trust (|f|, the innovation gate) was smallest at the heel strike's
    // push, where its braking is, and rectified the forward acceleration into a steady tilt; the
    // gravity reference is now the world-frame specific force averaged over 2 s (see
    // pdr_fusion's attitude_filter.h).
    EXPECT_LE(r.roll_rms_deg, 0.5) << name;
    EXPECT_LE(r.pitch_rms_deg, 0.5) << name;
  }
}

TEST(FusionOnSimulation, WalkingAccelerationIsAsStrongAsOnRealWalks) {
  // The real waist walks of ipol-gait-dev (0.7-1.4 m/s) show a standard deviation of the
  // specific-force magnitude of 1.4-3.6 m/s^2 while walking straight (measured on the 46 trials,
  // from the third step to the U-turn). The simulated 60 cm walk (1.08 m/s) must fall in that
  // range; the slower and faster ones are printed for comparison.
  for (const char* name : {"straight_30cm", "straight_60cm", "straight_90cm"}) {
    const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
    const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, 5);
    const double t0 = sim.steps[2].t, t1 = sim.steps[sim.steps.size() - 3].t;
    double s = 0.0, ss = 0.0;
    int n = 0;
    for (const auto& x : sim.samples) {
      if (x.t < t0 || x.t > t1) continue;
      const double a = x.accel.norm();
      s += a;
      ss += a * a;
      ++n;
    }
    const double sd = std::sqrt(ss / n - (s / n) * (s / n));
    const double speed = sc.step_length * sc.cadence;
    std::printf(
        "[ FIGURE ] %s (%.2f m/s): sd of |f| while walking %.2f m/s^2 (real walks at "
        "0.7-1.4 m/s: 1.4-3.6)\n",
        name, speed, sd);
    if (std::string(name) == "straight_60cm") {
      EXPECT_GE(sd, 1.4);
      EXPECT_LE(sd, 3.6);
    }
  }
}

TEST(FusionOnSimulation, HeadingDriftWithTheDefaultSensorErrors) {
  // Three minutes of the loop (turns in both directions, rooms, corridor), on several walks: one
  // walk's drift is one draw of the gyro's bias random walk (2e-5 rad/s/sqrt(s): about 1.6 deg
  // in 3 min, 1 sigma) and of the simulator's 100 Hz sampling of the body rate, whose jumps where
  // a corner's arc meets a straight cannot be integrated exactly (about 0.6 deg per corner,
  // 1 sigma; at 1000 Hz this vanishes). The median over the walks is the figure.
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.duration = 190.0;
  std::vector<double> calibrated, uncalibrated;
  double minutes = 0.0;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) {
    const WalkFigures c = runPipeline(sc, seed, true);
    const WalkFigures u = runPipeline(sc, seed, false);
    calibrated.push_back(c.drift_deg_per_min);
    uncalibrated.push_back(u.drift_deg_per_min);
    minutes = c.walk_minutes;
    std::printf(
        "[ FIGURE ] loop seed %d: heading drift %.3f deg/min calibrated, %.3f uncalibrated\n",
        static_cast<int>(seed), c.drift_deg_per_min, u.drift_deg_per_min);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf(
      "[ FIGURE ] loop %.1f min walking, median of 7 walks: heading drift %.3f deg/min "
      "calibrated with the true model, %.3f uncalibrated (goal <= 1 deg/min)\n",
      minutes, median(calibrated), median(uncalibrated));
  EXPECT_LE(median(calibrated), 1.0);
  // An error-free sensor leaves only the sampling of the corners.
  sc.sensor = pdr_sim::SensorParams::ideal();
  const WalkFigures ideal = runPipeline(sc, 4, false);
  std::printf("[ FIGURE ] loop seed 4, error-free sensor: heading drift %.3f deg/min\n",
              ideal.drift_deg_per_min);
  EXPECT_LE(ideal.drift_deg_per_min, 1.0);
}

}  // namespace

// pdr_fusion's forward axis from the walk (ForwardAxisEstimator) on the simulated walks, the
// samples (corrected with the simulated error model) also turned by fixed mountings R (the sensor
// turned on the belt): forward is then R x. NOT an independent test of the estimator's physics: the
// simulated walker (pdr_sim's walk_trajectory.cpp) is an inverted pendulum by construction: its
// speed is highest at the step boundary (the speed oscillation c cos(2 pi tau)) where its height is
// lowest (the pendulum drop (1 + cos(2 pi tau)) / 2), and its lateral sway is at the stride
// frequency; the estimator's sign rule and its axis rest on exactly these. What it tests is the
// frames: the mounting, the tilt, the sensor errors, the turns of the loop.
TEST(FusionOnSimulation, ForwardAxisFromTheWalkForTurnedMountings) {
  auto aa = [](double deg, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(deg / kDeg, axis.normalized()).toRotationMatrix();
  };
  const std::vector<std::pair<const char*, Eigen::Matrix3d>> turns = {
      {"as simulated", Eigen::Matrix3d::Identity()},
      {"90 deg about z", aa(90, Eigen::Vector3d::UnitZ())},
      {"180 deg about x", aa(180, Eigen::Vector3d::UnitX())},
      {"73 deg about (1,-2,3)", aa(73, Eigen::Vector3d(1, -2, 3))}};
  for (const char* name : {"straight_30cm", "straight_60cm", "straight_90cm", "loop"}) {
    const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
    for (const auto& [turn_name, r] : turns) {
      std::vector<double> err, known_after;
      int wrong_sign = 0, unknown = 0;
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);
        pdr_fusion::PipelineConfig config;
        pdr_fusion::FusionPipeline p(config);
        const double walk_start = sim.steps.front().t - sim.steps.front().duration;
        double first_known = NAN;
        for (const pdr_sim::ImuSample& s : sim.samples) {
          pdr_fusion::ImuSample in;
          in.t = s.t;
          // Corrected with the simulated error model (the paper's calibrated module), then
          // turned.
          in.accel = r * sc.sensor.accel.model.correct(s.accel);
          in.gyro = r * sc.sensor.gyro.model.correct(s.gyro);
          p.process(in);
          if (std::isnan(first_known) && p.forwardAxisEstimator().estimate().known)
            first_known = s.t - walk_start;
        }
        const auto axis = p.forwardAxisEstimator().axis();
        if (!axis) {
          ++unknown;
          continue;
        }
        const double e = pdr_fusion::horizontalAngle(*axis, r * Eigen::Vector3d::UnitX(),
                                                     p.forwardAxisEstimator().meanUp()) *
                         kDeg;
        err.push_back(e);
        known_after.push_back(first_known);
        if (e > 90.0) ++wrong_sign;
      }
      std::sort(err.begin(), err.end());
      std::sort(known_after.begin(), known_after.end());
      std::printf(
          "[ FIGURE ] forward axis from the walk, %s, mounting %s (seeds 1-3): error %.2f - "
          "%.2f deg, first known %.1f - %.1f s after the walk began; %d unknown\n",
          name, turn_name, err.empty() ? NAN : err.front(), err.empty() ? NAN : err.back(),
          known_after.empty() ? NAN : known_after.front(),
          known_after.empty() ? NAN : known_after.back(), unknown);
      EXPECT_EQ(unknown, 0) << name << " " << turn_name;
      EXPECT_EQ(wrong_sign, 0) << name << " " << turn_name;
      for (double e : err) EXPECT_LT(e, 5.0) << name << " " << turn_name;
    }
  }
}

// Stairs: 20 steps of 0.28 m tread (horizontally less than half a level step) and 0.2 m rise at
// 1.6 steps/s, the pelvis rising with them. The detector must still count them: within 2 of the
// truth over the whole walk and over the stairs (the steps whose end is higher than their start,
// from the first one's start to the last one's end, half a step's slack either side).
TEST(FusionOnSimulation, StepsOnTheStairsAreCounted) {
  const pdr_sim::Scenario sc = pdr_sim::loadScenario("two_floors");
  for (std::uint64_t seed : {1u, 2u}) {
    const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);  // the truth
    const std::vector<double> detected = runPipeline(sc, seed, true).step_times;
    double t0 = INFINITY, t1 = -INFINITY, prev_z = sim.scenario.start_z, tread = 0.0;
    int true_stairs = 0;
    for (const pdr_sim::TruthStep& s : sim.steps) {
      if (s.z > prev_z + 1e-6) {
        t0 = std::min(t0, s.t - s.duration);
        t1 = std::max(t1, s.t);
        ++true_stairs;
        tread += s.length;
      }
      prev_z = s.z;
    }
    const double slack = 0.3;
    const auto on_stairs = std::count_if(detected.begin(), detected.end(), [&](double t) {
      return t >= t0 - slack && t <= t1 + slack;
    });
    std::printf(
        "[ FIGURE ] two_floors seed %d: %zu steps detected of %zu; on the stairs (%.1f-%.1f s, "
        "mean tread %.3f m) %ld of %d\n",
        static_cast<int>(seed), detected.size(), sim.steps.size(), t0, t1, tread / true_stairs,
        static_cast<long>(on_stairs), true_stairs);
    EXPECT_LE(std::abs(static_cast<long>(detected.size()) - static_cast<long>(sim.steps.size())),
              2);
    EXPECT_LE(std::abs(static_cast<long>(on_stairs) - true_stairs), 2);
  }
}
