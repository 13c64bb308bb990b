#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "pdr_sim/imu_simulator.h"
#include "pdr_sim/pose_sequence.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace pdr_sim {
namespace {

TEST(PoseSequence, CalibrationScenarioHoldsStillInSpreadOrientations) {
  Scenario sc = loadScenario("calibration_static");
  sc.sensor = SensorParams::ideal();
  const PoseSequence seq(sc);
  ASSERT_EQ(seq.stillIntervals().size(), 18u);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& [t0, t1] : seq.stillIntervals()) {
    const double mid = 0.5 * (t0 + t1);
    const TrueMotion m = trueMotion(seq, mid, sc.sensor);
    EXPECT_NEAR(m.specific_force.norm(), 9.80665, 1e-9);
    EXPECT_LT(m.angular_rate.norm(), 1e-9);
    const Eigen::Vector3d g = m.specific_force.normalized();
    scatter += g * g.transpose();
  }
  // Gravity directions spread over the sphere: the scatter matrix is close to isotropic
  // (18/3 = 6 on each eigenvalue for a perfect spread).
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  EXPECT_GT(ev.minCoeff(), 4.0);
  EXPECT_LT(ev.maxCoeff(), 8.0);
}

TEST(PoseSequence, MovesBetweenPoses) {
  Scenario sc = loadScenario("calibration_static");
  sc.sensor = SensorParams::ideal();
  const PoseSequence seq(sc);
  const auto& iv = seq.stillIntervals();
  const double between = 0.5 * (iv[0].second + iv[1].first);
  EXPECT_GT(trueMotion(seq, between, sc.sensor).angular_rate.norm(), 0.1);
  EXPECT_NEAR(seq.duration(), 10.0 + 17 * (4.0 + 2.0), 1e-9);
}

TEST(Simulation, CalibrationSimulationReportsStillIntervals) {
  const SimulationResult r = simulate(loadScenario("calibration_static"), 4);
  EXPECT_EQ(r.still_intervals.size(), 18u);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.samples.size(), r.body_truth.size());
}

TEST(Simulation, SameSeedSameSamplesOtherSeedOtherNoise) {
  const Scenario sc = loadScenario("straight_30cm");
  const SimulationResult a = simulate(sc, 21), b = simulate(sc, 21), c = simulate(sc, 22);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); i += 97) {
    EXPECT_EQ(a.samples[i].accel, b.samples[i].accel);
  }
  EXPECT_NE(a.samples[500].accel, c.samples[500].accel);
}

}  // namespace
}  // namespace pdr_sim
