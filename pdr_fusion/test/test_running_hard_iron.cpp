// RunningHardIron against fields synthesised from a known offset and world field: a device
// turned about every axis converges to the offset; a phone held flat leaves h_z unestimated;
// nothing is reported before the rotations excite a direction; forgetting follows a changed
// offset; a turn of the orientations' yaw frame told with turnWorld() costs nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/running_hard_iron.h"

namespace pdr_fusion {
namespace {

const Eigen::Vector3d kWorld(0.0, 22.0, -41.0);   // uT: a mid-latitude field, north and down
const Eigen::Vector3d kOffset(13.0, -27.0, 8.0);  // uT: the device's own
constexpr double kRate = 50.0;                    // [Hz]

Eigen::Vector3d measured(const Eigen::Quaterniond& q, const Eigen::Vector3d& offset) {
  return q.conjugate() * kWorld + offset;  // m = R^T B + h
}

// A flat phone's orientation: yaw `yaw`, small sway (roll and pitch of `sway` rad at 1.7 and
// 2.3 Hz, as a hand's).
Eigen::Quaterniond flat(double t, double yaw, double sway) {
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(sway * std::sin(2 * M_PI * 1.7 * t), Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(sway * std::sin(2 * M_PI * 2.3 * t), Eigen::Vector3d::UnitY()));
}

// Runs `seconds` of samples from t0 at kRate: orientation(t), offset(t), optional noise.
double feed(RunningHardIron& est, double t0, double seconds,
            const std::function<Eigen::Quaterniond(double)>& orientation,
            const std::function<Eigen::Vector3d(double)>& offset, double noise = 0.0,
            unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const int count = static_cast<int>(seconds * kRate);
  double t = t0;
  for (int i = 0; i < count; ++i) {
    t = t0 + i / kRate;
    const Eigen::Quaterniond q = orientation(t);
    est.add(t, q, measured(q, offset(t)) + noise * Eigen::Vector3d(n(rng), n(rng), n(rng)));
  }
  return t + 1.0 / kRate;
}

// Tumbling about every axis (rates incommensurate: the orientations cover the sphere).
Eigen::Quaterniond tumbling(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(0.45 * t, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(0.31 * t, Eigen::Vector3d::UnitY()));
}

// A flat phone's estimate (noise-free readings): two directions estimated, the third, unexcited
// one (z, tilted by the sway by a few 1e-4 rad from one solve to the next) kept as it was, 0
// from the start: h_x, h_y within 0.01 uT, h_z within 0.1 uT of 0 (h_z = 8 uT never enters).
void expectFlatEstimate(const RunningHardIron& est) {
  ASSERT_TRUE(est.known());
  EXPECT_EQ(est.estimatedDirections(), 2);
  const Eigen::Vector3d v0 = est.directions().col(0);
  EXPECT_GT(std::abs(v0.z()), std::cos(5e-3));
  EXPECT_NEAR(est.offset().x(), kOffset.x(), 0.01);
  EXPECT_NEAR(est.offset().y(), kOffset.y(), 0.01);
  EXPECT_NEAR(est.offset().z(), 0.0, 0.1);
}

TEST(RunningHardIron, ADeviceTurnedAboutEveryAxisConvergesToItsOffset) {
  RunningHardIron est({});
  feed(
      est, 0.0, 120.0, tumbling, [](double) { return kOffset; }, 1.0);
  ASSERT_TRUE(est.known());
  EXPECT_EQ(est.estimatedDirections(), 3);
  // 1 uT noise over 6000 samples (weights forgotten over 300 s): a few hundredths of a uT.
  EXPECT_LT((est.offset() - kOffset).norm(), 0.2) << est.offset().transpose();
  EXPECT_LT((est.worldField() - kWorld).norm(), 0.2) << est.worldField().transpose();
  EXPECT_GT(est.excitation().minCoeff(), 0.3);
  EXPECT_GE(est.solves(), 119u);  // once a second
}

TEST(RunningHardIron, APhoneHeldFlatLeavesTheVerticalOffsetUnestimated) {
  // Walked round a square (90-degree turns every 10 s), swaying 3 degrees: h_x, h_y are seen,
  // h_z is not (the sway excites it by ~0.001, below min_excitation) and stays 0.
  RunningHardIron est({});
  feed(
      est, 0.0, 80.0, [](double t) { return flat(t, M_PI / 2 * std::floor(t / 10.0), 0.05); },
      [](double) { return kOffset; });
  expectFlatEstimate(est);
  EXPECT_LT(est.excitation()(0), 0.01);
}

TEST(RunningHardIron, NothingIsReportedBeforeTheRotationsDetermineTheOffset) {
  // A straight walk (one heading, sway only) for a minute: no direction excited, no estimate.
  RunningHardIron est({});
  const auto straight = [](double t) { return flat(t, 0.4, 0.05); };
  const auto offset = [](double) { return kOffset; };
  double t = feed(est, 0.0, 60.0, straight, offset);
  EXPECT_FALSE(est.known());
  EXPECT_EQ(est.offset(), Eigen::Vector3d::Zero());
  EXPECT_GT(est.solves(), 50u);
  EXPECT_LT(est.excitation().maxCoeff(), 0.01);
  // A U-turn: both horizontal axes turn round. After 3 s back the mean direction over the
  // minute and the 3 s is still 57/63 of a unit vector (e = 0.18): not yet; after 12 s
  // (48/72: e = 0.56) it is.
  const auto back = [](double t) { return flat(t, 0.4 + M_PI, 0.05); };
  t = feed(est, t, 3.0, back, offset);
  EXPECT_FALSE(est.known());
  feed(est, t, 9.0, back, offset);
  expectFlatEstimate(est);
}

TEST(RunningHardIron, ForgettingFollowsAChangedOffset) {
  // The offset moves by 10 uT at t = 200 s (a magnet in a case): 400 s later the estimate with
  // a 60 s forgetting time is the new one (its old samples weigh e^-6.7); without forgetting
  // it is still a third of the way back.
  const Eigen::Vector3d moved = kOffset + Eigen::Vector3d(6.0, 8.0, 0.0);
  const auto offset = [&](double t) { return t < 200.0 ? kOffset : moved; };
  RunningHardIronConfig c;
  c.forgetting_time = 60.0;
  RunningHardIron forgetting(c);
  c.forgetting_time = 1e6;
  RunningHardIron keeping(c);
  feed(forgetting, 0.0, 600.0, tumbling, offset, 1.0);
  feed(keeping, 0.0, 600.0, tumbling, offset, 1.0);
  ASSERT_TRUE(forgetting.known());
  EXPECT_LT((forgetting.offset() - moved).norm(), 0.2) << forgetting.offset().transpose();
  EXPECT_GT((keeping.offset() - moved).norm(), 2.0) << keeping.offset().transpose();
}

TEST(RunningHardIron, ATurnOfTheYawFrameToldWithTurnWorldCostsNothing) {
  // At t = 60 s the orientations' heading jumps by 1 rad (a magnetic start heading taken late):
  // the same device, the same readings, the world frame turned.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  RunningHardIron told({}), untold({}), reference({});
  for (int i = 0; i < 120 * 50; ++i) {
    const double t = i / kRate;
    const Eigen::Quaterniond q = tumbling(t);
    const Eigen::Vector3d m = measured(q, kOffset);
    reference.add(t, q, m);
    if (i == 60 * 50) told.turnWorld(1.0);
    const Eigen::Quaterniond reported = t >= 60.0 ? turn * q : q;
    told.add(t, reported, m);
    untold.add(t, reported, m);
  }
  ASSERT_TRUE(told.known());
  EXPECT_LT((told.offset() - reference.offset()).norm(), 1e-6);
  EXPECT_LT((told.worldField() - turn * kWorld).norm(), 1e-6);
  EXPECT_GT((untold.offset() - kOffset).norm(), 1.0) << untold.offset().transpose();
}

TEST(RunningHardIron, SolvesAtTheConfiguredInterval) {
  RunningHardIronConfig c;
  c.solve_interval = 0.0;
  RunningHardIron every(c);
  feed(every, 0.0, 10.0, tumbling, [](double) { return kOffset; });
  EXPECT_EQ(every.solves(), 500u);
  c.solve_interval = 2.5;
  RunningHardIron sparse(c);
  feed(sparse, 0.0, 10.0, tumbling, [](double) { return kOffset; });
  EXPECT_EQ(sparse.solves(), 3u);  // at 2.5, 5, 7.5 s
}

TEST(RunningHardIron, AKnownStartIsTheOffsetFromTheFirstSampleAndThroughAReset) {
  const Eigen::Vector3d prior(10.0, -20.0, 5.0);
  RunningHardIron est({}, prior);
  EXPECT_TRUE(est.known());
  EXPECT_EQ(est.offset(), prior);
  feed(est, 0.0, 5.0, tumbling, [](double) { return kOffset; });
  EXPECT_NE(est.offset(), prior);
  est.reset();
  EXPECT_TRUE(est.known());
  EXPECT_EQ(est.offset(), prior);
  EXPECT_THROW(RunningHardIron({}, Eigen::Vector3d(0.0, NAN, 0.0)), ConfigError);
}

TEST(RunningHardIron, AKnownStartWeighsAsPriorTimeSecondsOfSamples) {
  // Tumbling (every direction turned round: excitation near 1), no forgetting: after T seconds
  // a start worth prior_time = T seconds of such samples leaves the estimate half way between
  // it and the offset the samples show; prior_time T / 4 a fifth of the way from the offset.
  const Eigen::Vector3d prior = kOffset + Eigen::Vector3d(8.0, -6.0, 4.0);
  const auto offset = [](double) { return kOffset; };
  for (const double share : {1.0, 0.25}) {
    RunningHardIronConfig c;
    c.forgetting_time = 1e6;
    c.prior_time = 60.0 * share;
    RunningHardIron est(c, prior);
    feed(est, 0.0, 60.0, tumbling, offset);
    ASSERT_GT(est.excitation().minCoeff(), 0.9);
    const Eigen::Vector3d expected = kOffset + (prior - kOffset) * share / (1.0 + share);
    EXPECT_LT((est.offset() - expected).norm(), 0.1 * (prior - kOffset).norm())
        << "prior_time " << c.prior_time << ": " << est.offset().transpose();
  }
}

TEST(RunningHardIron, AFlatPhoneKeepsTheKnownStartWhereItsTurnsSeeNothing) {
  // The square walk of APhoneHeldFlatLeavesTheVerticalOffsetUnestimated, started from the true
  // offset but for z: h_x, h_y stay at the offset (the samples agree with the start), h_z keeps
  // the start's (not 0 as without one); with prior_time 0 h_x, h_y are the estimate's without
  // a start, h_z the start's.
  const Eigen::Vector3d prior(kOffset.x(), kOffset.y(), 3.0);
  const auto square = [](double t) { return flat(t, M_PI / 2 * std::floor(t / 10.0), 0.05); };
  const auto offset = [](double) { return kOffset; };
  RunningHardIron with_start({}, prior);
  feed(with_start, 0.0, 80.0, square, offset);
  EXPECT_NEAR(with_start.offset().x(), kOffset.x(), 0.01);
  EXPECT_NEAR(with_start.offset().y(), kOffset.y(), 0.01);
  EXPECT_NEAR(with_start.offset().z(), 3.0, 0.1);
  const Eigen::Vector3d wrong = prior + Eigen::Vector3d(5.0, 5.0, 0.0);
  RunningHardIronConfig c;
  c.prior_time = 0.0;
  RunningHardIron unweighted(c, wrong), none({});
  feed(unweighted, 0.0, 80.0, square, offset);
  feed(none, 0.0, 80.0, square, offset);
  // (The unexcited direction is z tilted by the sway: its kept 3 uT leaks ~1e-4 uT into x, y.)
  EXPECT_NEAR(unweighted.offset().x(), none.offset().x(), 0.01);
  EXPECT_NEAR(unweighted.offset().y(), none.offset().y(), 0.01);
  EXPECT_NEAR(unweighted.offset().z(), 3.0, 0.1);
}

TEST(RunningHardIron, InvalidParametersNameThemselves) {
  const auto message = [](RunningHardIronConfig c) {
    try {
      RunningHardIron est(c);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RunningHardIronConfig c;
  c.forgetting_time = 0.0;
  EXPECT_EQ(message(c), "hard_iron.forgetting_time = 0 is outside (0, 1e+06]");
  c = {};
  c.min_excitation = 1.0;
  EXPECT_EQ(message(c), "hard_iron.min_excitation = 1 is outside (0, 1)");
  c = {};
  c.solve_interval = -1.0;
  EXPECT_EQ(message(c), "hard_iron.solve_interval = -1 is outside [0, 3600]");
  c = {};
  c.prior_time = -1.0;
  EXPECT_EQ(message(c), "hard_iron.prior_time = -1 is outside [0, 1e+06]");
  c = {};
  c.min_excitation = NAN;
  EXPECT_NE(message(c).find("hard_iron.min_excitation"), std::string::npos);
}

}  // namespace
}  // namespace pdr_fusion
