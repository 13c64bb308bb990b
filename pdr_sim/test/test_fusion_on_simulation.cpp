// The fusion pipeline (pdr_fusion) on simulated walks with ground truth: attitude, heading drift
// and step counts (Lai et al. 2015, sections 3.1-3.2 and Table 3's straight walks). The walks
// carry the paper's default sensor errors (SensorParams::paperDefaults: its Table 1 / 2 model,
// noise, bias random walk, quantisation), corrected with that model as the paper's calibrated
// module would be; the heading drift is also measured without the correction. Figures are
// printed as [ FIGURE ] lines.
#include <gtest/gtest.h>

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
  r.detected += pipeline.finish().size();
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
