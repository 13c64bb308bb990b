// Stairs (Waypoint::z) and the barometer model on the two-floor scenario: the floor's height
// along the route, the refusal of a climb steeper than stairs, and the pressure against the
// hypsometric formula written out here (not pdr_sim's own function). Figures: [ FIGURE ] lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"
#include "pdr_sim/walk_trajectory.h"

namespace pdr_sim {
namespace {

// The expectation: static pressure of an isothermal column of dry air, p0 exp(-g z / (R T)).
double expectedPressure(double p0, double z, double celsius) {
  const double r_dry = 287.05;  // J/(kg K), dry air
  const double g = 9.80665;
  return p0 * std::exp(-g * z / (r_dry * (celsius + 273.15)));
}

TEST(Stairs, FloorHeightFollowsTheWaypointsAndTheClimbIsSmooth) {
  Scenario sc = loadScenario("two_floors");
  sc.sensor = SensorParams::ideal();
  std::mt19937_64 rng(1);
  const WalkTrajectory walk(sc, rng);
  const std::vector<TruthStep> steps = walk.truthSteps();
  ASSERT_FALSE(steps.empty());
  EXPECT_NEAR(walk.groundHeight(0.0), 0.0, 1e-12);
  EXPECT_NEAR(walk.groundHeight(walk.duration()), 4.0, 1e-12);
  EXPECT_NEAR(steps.back().z, 4.0, 1e-9);
  // The floor never leaves [0, 4] and never goes down; its height at the landing (the middle
  // of the route's third leg, (1.6, 16.5)) is the flight's 2 m.
  double prev = 0.0;
  int climbing = 0;
  for (const TruthStep& s : steps) {
    EXPECT_GE(s.z, prev - 1e-9);
    EXPECT_LE(s.z, 4.0 + 1e-9);
    if (s.z > prev + 1e-6) ++climbing;
    if (std::abs(s.position.x() - 1.6) < 0.2 && std::abs(s.position.y() - 16.5) < 0.1) {
      EXPECT_NEAR(s.z, 2.0, 0.05) << "step " << s.index;
    }
    prev = s.z;
  }
  // Two flights of 2.8 m in steps of about 0.28 m: some 20 steps climb (the blends at the foot
  // and top of each flight take in a step or two more).
  EXPECT_GE(climbing, 18);
  EXPECT_LE(climbing, 28);
  // The vertical velocity of the floor under the walker stays continuous and bounded: sampled
  // at 10 ms, no jump of the vertical speed beyond what 1 g for 10 ms gives.
  const double dt = 0.01;
  double max_rate = 0.0, max_jump = 0.0, v_prev = 0.0;
  for (double t = dt; t < walk.duration(); t += dt) {
    const double v = (walk.groundHeight(t) - walk.groundHeight(t - dt)) / dt;
    max_rate = std::max(max_rate, std::abs(v));
    if (t > dt) max_jump = std::max(max_jump, std::abs(v - v_prev));
    v_prev = v;
  }
  std::printf(
      "[ FIGURE ] two_floors stairs: %d climbing steps of %zu, floor rises at most %.3f m/s, "
      "largest change of its rate in 10 ms %.3f m/s\n",
      climbing, steps.size(), max_rate, max_jump);
  EXPECT_LT(max_jump, 9.81 * dt);
  // Stair climbing: about 0.2 m per step at 1.6 steps/s, 0.32 m/s; the speed oscillation adds 25 %.
  EXPECT_LT(max_rate, 0.6);
  EXPECT_GT(max_rate, 0.2);
}

TEST(Stairs, AClimbSteeperThanStairsIsRefusedNamingTheField) {
  Scenario sc = loadScenario("two_floors");
  sc.route[1].z = 4.0;  // 4 m over 2.8 m
  const std::string e = validate(sc);
  EXPECT_NE(e.find("route[1].z = 4"), std::string::npos) << e;
  EXPECT_NE(e.find("steeper than stairs"), std::string::npos) << e;
  sc.route[1].z = 2.8;  // exactly 1: accepted
  EXPECT_EQ(validate(sc), "");
  sc.repeat = true;  // a loop must come back to its start's height
  sc.route.push_back(Waypoint{sc.start, {}, 0.0, 0.0, 0.0});
  EXPECT_NE(validate(sc).find("start_z"), std::string::npos) << validate(sc);
}

TEST(Barometer, PressureFollowsTheTrueAltitudeWithTheConfiguredErrors) {
  const Scenario sc = loadScenario("two_floors");
  const BarometerParams& b = sc.sensor.barometer;
  ASSERT_TRUE(b.enabled);
  const SimulationResult sim = simulate(sc, 7);
  ASSERT_FALSE(sim.pressures.empty());
  const double duration = sim.trajectory->duration();
  EXPECT_EQ(sim.pressures.size(), static_cast<std::size_t>(std::floor(duration * b.rate)) + 1);
  double sum = 0.0, sum2 = 0.0, worst = 0.0;
  for (const PressureSample& s : sim.pressures) {
    // The truth: the sensor's height in the trajectory at the sample time.
    const double z = sim.trajectory->sensorPose(s.t).position.z();
    EXPECT_NEAR(s.altitude, z, 1e-12);
    EXPECT_EQ(s.pressure, std::round(s.pressure)) << "whole pascals";
    const double expected = expectedPressure(b.reference_pressure, z, b.air_temperature) +
                            b.offset + b.drift * s.t / 3600.0;
    const double e = s.pressure - expected;
    sum += e;
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
  }
  const double n = static_cast<double>(sim.pressures.size());
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  // Noise 1 Pa plus rounding to whole pascals (uniform, 1/12 Pa^2): sd sqrt(1 + 1/12) = 1.04.
  const double expected_sd = std::sqrt(b.noise_sd * b.noise_sd + 1.0 / 12.0);
  std::printf(
      "[ FIGURE ] two_floors barometer: %zu samples, error against the hypsometric truth mean "
      "%.3f Pa, sd %.3f Pa (expected %.3f), worst %.2f Pa\n",
      sim.pressures.size(), mean, sd, expected_sd, worst);
  // Mean: 4 standard errors. Sd: the sample sd of n ~ 3000 normal values is within 4 x
  // sd / sqrt(2n) of the truth. Worst: 5 sd (p ~ 1e-3 over the samples).
  EXPECT_LT(std::abs(mean), 4.0 * expected_sd / std::sqrt(n));
  EXPECT_NEAR(sd, expected_sd, 4.0 * expected_sd / std::sqrt(2.0 * n));
  EXPECT_LT(worst, 5.0 * expected_sd + 0.5);
  // The climb: 4 m of air at 20 degC is rho g h = p / (R T) g h ~ 47 Pa (first 5 s and last 3 s
  // standing still, averaged).
  double p_start = 0.0, p_end = 0.0;
  int n_start = 0, n_end = 0;
  for (const PressureSample& s : sim.pressures) {
    if (s.t < 5.0) p_start += s.pressure, ++n_start;
    if (s.t > duration - 2.5) p_end += s.pressure, ++n_end;
  }
  p_start /= n_start;
  p_end /= n_end;
  const double rho_g_h =
      b.reference_pressure / (287.05 * (b.air_temperature + 273.15)) * 9.80665 * 4.0;
  std::printf(
      "[ FIGURE ] two_floors barometer: pressure drop over the climb %.2f Pa (4 m of "
      "air: %.2f Pa)\n",
      p_start - p_end, rho_g_h);
  EXPECT_NEAR(p_start - p_end, rho_g_h, 1.0);
}

TEST(Barometer, OffUnlessTheScenarioTurnsItOnAndTheImuStreamIsUnchanged) {
  Scenario sc = loadScenario("two_floors");
  const SimulationResult with = simulate(sc, 3);
  sc.sensor.barometer.enabled = false;
  const SimulationResult without = simulate(sc, 3);
  EXPECT_TRUE(without.pressures.empty());
  ASSERT_EQ(with.samples.size(), without.samples.size());
  for (std::size_t i = 0; i < with.samples.size(); i += 97) {
    EXPECT_EQ(with.samples[i].accel, without.samples[i].accel);
  }
  EXPECT_TRUE(simulate(loadScenario("loop"), 1).pressures.empty());
}

}  // namespace
}  // namespace pdr_sim
