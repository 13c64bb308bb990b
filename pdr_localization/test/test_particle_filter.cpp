// The step-driven particle filter on synthetic floor plans.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "pdr_localization/particle_filter.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

using testing::Rect;
using testing::rectangles;
using testing::wallMap;

ParticleFilter makeFilter(const OccupancyGrid& g, uint64_t seed, int n = 2000,
                          ParticleFilterConfig c = ParticleFilterConfig()) {
  c.max_particles = n;
  c.min_particles = std::min(c.min_particles, n);
  return ParticleFilter(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                        std::make_shared<WallConstraint>(wallMap(g)), RandomEngine(seed));
}

StepInput step(double t, double length, double heading) {
  StepInput s;
  s.t = t;
  s.length = length;
  s.heading = heading;
  s.length_variance = 0.05 * 0.05;
  s.heading_variance = 0.05 * 0.05;
  return s;
}

// Corridor along x: y in [0, 2], x in [0, 40].
OccupancyGrid corridor() { return rectangles(40.0, 4.0, 0.1, {{0.0, 0.0, 40.0, 2.0}}); }

TEST(ParticleFilter, ConfigValidationNamesTheField) {
  ParticleFilterConfig c;
  c.min_particles = 10;
  c.max_particles = 5;
  EXPECT_NE(c.validate().find("min_particles = 10"), std::string::npos);
  c = ParticleFilterConfig();
  c.resample_ess_ratio = 1.5;
  EXPECT_NE(c.validate().find("resample_ess_ratio"), std::string::npos);
  EXPECT_THROW(makeFilter(corridor(), 1, 100, c), std::invalid_argument);
  StepMotionConfig m;
  m.scale_max = 0.4;
  EXPECT_NE(m.validate().find("scale_max"), std::string::npos);
}

TEST(ParticleFilter, KldBoundMatchesTheFormula) {
  ParticleFilterConfig c;
  c.min_particles = 1;
  c.max_particles = 100000;
  const ParticleFilter pf(
      c, std::make_shared<StepMotionModel>(StepMotionConfig()),
      std::make_shared<NoConstraint>(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)),
      RandomEngine(1));
  // n = (k-1)/(2 eps) (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3 with eps 0.01, z 2.326:
  // k = 2 -> 329.20, k = 10 -> 1084.70, k = 100 -> 6732.45.
  EXPECT_EQ(pf.kldParticleCount(2), 330);
  EXPECT_EQ(pf.kldParticleCount(10), 1085);
  EXPECT_EQ(pf.kldParticleCount(100), 6733);
  EXPECT_EQ(pf.kldParticleCount(1), 1);
  EXPECT_EQ(pf.kldParticleCount(100000), 100000);  // clamped to max
}

TEST(ParticleFilter, GaussianInitialisationHasTheRequestedMoments) {
  ParticleFilter pf = makeFilter(rectangles(20, 20, 0.1, {{0, 0, 20, 20}}), 3, 20000);
  Eigen::Matrix3d cov;
  cov << 0.25, 0.1, 0.0, 0.1, 0.5, 0.0, 0.0, 0.0, 0.04;
  pf.initGaussian(Eigen::Vector3d(10.0, 8.0, 1.0), cov, 0.3);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pf.particles()) mean += Eigen::Vector3d(p.x, p.y, p.heading_offset);
  mean /= pf.particles().size();
  EXPECT_NEAR(mean.x(), 10.0, 0.02);
  EXPECT_NEAR(mean.y(), 8.0, 0.02);
  EXPECT_NEAR(mean.z(), 0.7, 0.01);  // offset = yaw - reference heading
  const PoseEstimate& e = pf.estimate();
  EXPECT_NEAR(e.yaw, 1.0, 0.01);
  EXPECT_NEAR(e.covariance(0, 0), 0.25, 0.02);
  EXPECT_NEAR(e.covariance(0, 1), 0.1, 0.02);
  EXPECT_NEAR(e.covariance(1, 1), 0.5, 0.03);
  EXPECT_NEAR(e.covariance(2, 2), 0.04, 0.004);
}

TEST(ParticleFilter, GlobalInitialisationFillsFreeSpaceOnly) {
  const OccupancyGrid g = rectangles(10, 10, 0.1, {{1, 1, 4, 9}, {6, 1, 9, 4}});
  ParticleFilter pf = makeFilter(g, 5, 5000);
  pf.initGlobal(0.0);
  const WallMap m(g, WallMapConfig());
  int in_small = 0;
  double c = 0.0, s = 0.0;
  for (const auto& p : pf.particles()) {
    ASSERT_TRUE(m.isFree({p.x, p.y}));
    in_small += p.x > 5.0;
    c += std::cos(p.heading_offset);
    s += std::sin(p.heading_offset);
  }
  // The rooms have 3 x 8 and 3 x 3 m of free space: 9 / 33 of the particles in the small one.
  EXPECT_NEAR(in_small / 5000.0, 9.0 / 33.0, 0.03);
  EXPECT_LT(std::hypot(c, s) / 5000.0, 0.05);  // headings uniform over the circle
}

TEST(ParticleFilter, HeadingOffsetPriorReplacesTheUniformOffsets) {
  // An absolute (magnetic) heading source: the offsets of a start with the heading unknown are
  // drawn around the map's rotation from it, with its sigma, near the wrap of the circle too.
  ParticleFilterConfig c;
  c.heading_offset_prior = true;
  c.heading_offset_mean = 3.0;   // [rad] close to pi: the draws wrap
  c.heading_offset_sigma = 0.2;  // [rad]
  for (int mode = 0; mode < 2; ++mode) {
    ParticleFilter pf = makeFilter(rectangles(20, 20, 0.1, {{0, 0, 20, 20}}), 9, 20000, c);
    if (mode == 0)
      pf.initKnownPosition({10.0, 10.0}, Eigen::Matrix2d::Identity() * 0.25, 1.0);
    else
      pf.initGlobal(1.0);
    double sc = 0.0, ss = 0.0, m2 = 0.0;
    for (const auto& p : pf.particles()) {
      sc += std::cos(p.heading_offset);
      ss += std::sin(p.heading_offset);
      const double d = wrapAngle(p.heading_offset - 3.0);
      m2 += d * d;
    }
    const double n = pf.particles().size();
    // The offset does not depend on the reference heading (1.0): offset = map yaw - heading.
    EXPECT_NEAR(std::atan2(ss, sc), 3.0, 0.01) << mode;
    EXPECT_NEAR(std::sqrt(m2 / n), 0.2, 0.005) << mode;
  }
  c.heading_offset_sigma = 0.0;
  EXPECT_NE(c.validate().find("heading_offset_sigma = 0"), std::string::npos);
  c.heading_offset_sigma = 0.2;
  c.heading_offset_mean = 4.0;
  EXPECT_NE(c.validate().find("heading_offset_mean = 4"), std::string::npos);
  // Off (the default): uniform, as before.
  ParticleFilter pf = makeFilter(rectangles(20, 20, 0.1, {{0, 0, 20, 20}}), 9, 20000);
  pf.initKnownPosition({10.0, 10.0}, Eigen::Matrix2d::Identity() * 0.25, 1.0);
  double sc = 0.0, ss = 0.0;
  for (const auto& p : pf.particles()) {
    sc += std::cos(p.heading_offset);
    ss += std::sin(p.heading_offset);
  }
  EXPECT_LT(std::hypot(sc, ss) / pf.particles().size(), 0.03);
}

TEST(ParticleFilter, WallCrossingWeightSoftensTheWalls) {
  // Corridor y in [0, 2]: a step from (5, 1) to (5, 3) leaves it through the wall at y = 2.
  const OccupancyGrid g = corridor();
  Particle a, b, c;
  a.x = 5.0;
  a.y = 1.0;
  b.x = 5.0;
  b.y = 3.0;
  c.x = 6.0;
  c.y = 1.5;
  WallMapConfig wc;
  EXPECT_EQ(WallConstraint(std::make_shared<WallMap>(g, wc)).weight(a, b), 0.0);
  wc.crossing_weight = 0.25;
  const WallConstraint soft(std::make_shared<WallMap>(g, wc));
  EXPECT_EQ(soft.weight(a, b), 0.25);
  EXPECT_EQ(soft.weight(a, c), 1.0);
  // The fused loop of the filter gives the same factor: one particle moved 2 m along +y, no noise
  // worth speaking of, from the corridor's middle line.
  StepMotionConfig mc;
  mc.length_sigma_min = 1e-9;
  mc.heading_sigma_min = 1e-9;
  mc.scale_walk_sigma = 0.0;
  mc.offset_walk_sigma = 0.0;
  std::vector<Particle> ps(1, a);
  ps[0].weight = 1.0;
  StepInput st;
  st.length = 2.0;
  st.heading = M_PI / 2;
  RandomEngine rng(3);
  EXPECT_NEAR(StepMotionModel(mc).propagateAndWeigh(st, ps, soft, rng), 0.25, 1e-12);
  wc.crossing_weight = 1.0;
  EXPECT_NE(wc.validate().find("crossing_weight = 1"), std::string::npos);
}

// The field through the walk observes the offset: map yaw of the field (mag_north_yaw) minus the
// field's yaw in the heading source's frame. From offsets uniform over the circle, 40 steps at a
// per-step sigma of 0.5 rad (0.08 rad over 40) gather the cloud around 2.0 - 1.2 = 0.8 rad; a
// step without a field (NaN) leaves the filter exactly as without the observation.
TEST(ParticleFilter, MagneticObservationGathersTheHeadingOffset) {
  ParticleFilterConfig c;
  c.mag_observation = true;
  c.mag_north_yaw = 2.0;
  c.mag_sigma = 0.5;
  const OccupancyGrid room = rectangles(200, 200, 1.0, {{0, 0, 200, 200}});
  ParticleFilter pf = makeFilter(room, 4, 5000, c);
  pf.initKnownPosition({100.0, 100.0}, Eigen::Matrix2d::Identity() * 0.25, 0.0);
  for (int k = 0; k < 40; ++k) {
    StepInput s = step(0.5 * k, 0.7, 0.0);
    s.mag_yaw = 1.2;
    pf.update(s);
  }
  double sc = 0.0, ss = 0.0, m2 = 0.0;
  for (const auto& p : pf.particles()) {
    sc += p.weight * std::cos(p.heading_offset);
    ss += p.weight * std::sin(p.heading_offset);
    m2 += p.weight * std::pow(wrapAngle(p.heading_offset - 0.8), 2);
  }
  EXPECT_NEAR(std::atan2(ss, sc), 0.8, 0.05);
  EXPECT_LT(std::sqrt(m2), 0.2);
  // No field: identical to the filter without the observation.
  ParticleFilterConfig off;
  ParticleFilter a = makeFilter(room, 4, 2000, c), b = makeFilter(room, 4, 2000, off);
  a.initKnownPosition({100.0, 100.0}, Eigen::Matrix2d::Identity() * 0.25, 0.0);
  b.initKnownPosition({100.0, 100.0}, Eigen::Matrix2d::Identity() * 0.25, 0.0);
  for (int k = 0; k < 20; ++k) {
    a.update(step(0.5 * k, 0.7, 0.1 * k));
    b.update(step(0.5 * k, 0.7, 0.1 * k));
  }
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t k = 0; k < a.particles().size(); ++k) {
    ASSERT_EQ(a.particles()[k].x, b.particles()[k].x);
    ASSERT_EQ(a.particles()[k].weight, b.particles()[k].weight);
  }
  c.mag_sigma = 0.0;
  EXPECT_NE(c.validate().find("mag_sigma = 0"), std::string::npos);
  c.mag_sigma = 0.5;
  c.mag_north_yaw = -4.0;
  EXPECT_NE(c.validate().find("mag_north_yaw = -4"), std::string::npos);
}

TEST(ParticleFilter, SameSeedGivesIdenticalResultsAndAnotherSeedDoesNot) {
  const OccupancyGrid g = corridor();
  auto run = [&](uint64_t seed) {
    ParticleFilter pf = makeFilter(g, seed, 1000);
    pf.initKnownPosition({2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.1, 0.0);
    for (int k = 0; k < 30; ++k) pf.update(step(k * 0.6, 0.7, 0.02 * std::sin(k)));
    return pf;
  };
  const ParticleFilter a = run(42), b = run(42), c = run(43);
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t k = 0; k < a.particles().size(); ++k) {
    ASSERT_EQ(a.particles()[k].x, b.particles()[k].x);
    ASSERT_EQ(a.particles()[k].heading_offset, b.particles()[k].heading_offset);
    ASSERT_EQ(a.particles()[k].weight, b.particles()[k].weight);
  }
  EXPECT_EQ(a.estimate().x, b.estimate().x);
  EXPECT_EQ(a.stats().resamples, b.stats().resamples);
  EXPECT_NE(a.estimate().x, c.estimate().x);
}

TEST(ParticleFilter, CorridorKeepsTheEstimateInsideDespiteAHeadingBias) {
  // The walker goes straight along the corridor centre; the reported heading is biased by 6
  // degrees, so dead reckoning leaves the 2 m corridor after about 10 m.
  const OccupancyGrid g = corridor();
  ParticleFilter pf = makeFilter(g, 7, 2000);
  pf.initGaussian(Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal(),
                  0.0);
  const double bias = 6.0 * M_PI / 180.0;
  double dr_y = 1.0, truth_x = 1.0;
  for (int k = 0; k < 50; ++k) {
    pf.update(step(k * 0.6, 0.7, bias));
    truth_x += 0.7;
    dr_y += 0.7 * std::sin(bias);
    const PoseEstimate& e = pf.estimate();
    ASSERT_GT(e.y, 0.0) << "step " << k;
    ASSERT_LT(e.y, 2.0) << "step " << k;
  }
  EXPECT_GT(dr_y, 3.0);  // dead reckoning alone is outside
  // Along a straight corridor the step-length scale is unobservable: the along-track spread is
  // the initial scale spread (initial_scale_sigma 0.1) times the 35 m walked, 3.5 m. The estimate
  // must report about that, and the truth must lie within two of its standard deviations.
  const double sd_x = std::sqrt(pf.estimate().covariance(0, 0));
  EXPECT_GT(sd_x, 0.5 * 0.1 * 35.0);
  EXPECT_LT(sd_x, 1.5 * 0.1 * 35.0);
  EXPECT_NEAR(pf.estimate().x, truth_x, 2.0 * sd_x);
  EXPECT_NEAR(pf.estimate().heading_offset, -bias, 0.05);  // the bias was learnt
}

TEST(ParticleFilter, RevivesByBacktrackingWhenEveryParticleDies) {
  // Corridor y in [0, 2] along x to 30, a side corridor x in [20, 22] going up to y = 20. The
  // filter starts 3.5 m behind the walker with a tight cloud, so it turns into the wall: every
  // particle dies at the first steps north; back-tracking with a 2 m spread finds the turn. The
  // step-length scale is known here (tiny spread), so no particle can catch up by scaling.
  const OccupancyGrid g = rectangles(30, 22, 0.1, {{0, 0, 30, 2}, {20, 0, 22, 22}});
  ParticleFilterConfig c;
  c.revival_position_sigma = 2.0;
  c.revival_backtrack_steps = 10;
  c.initial_scale_sigma = 0.005;
  ParticleFilter pf = makeFilter(g, 11, 3000, c);
  double x = 6.0, y = 1.0;
  pf.initGaussian(Eigen::Vector3d(x - 3.5, y, 0.0),
                  Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal(), 0.0);
  int k = 0;
  for (; x < 20.9; ++k) {
    pf.update(step(k * 0.6, 0.75, 0.0));
    x += 0.75;
  }
  ASSERT_EQ(pf.stats().deaths, 0);
  for (int n = 0; n < 12; ++n, ++k) {
    pf.update(step(k * 0.6, 0.75, M_PI / 2));
    y += 0.75;
  }
  EXPECT_EQ(pf.stats().deaths, 1);
  EXPECT_EQ(pf.stats().revivals, 1);
  EXPECT_EQ(pf.stats().global_injections, 0);
  EXPECT_NEAR(pf.estimate().x, x, 1.0);
  EXPECT_NEAR(pf.estimate().y, y, 1.5);
}

TEST(ParticleFilter, InjectsGloballyWhenBacktrackingFails) {
  // A closed 4 x 4 m room: a 6 m step cannot be made from anywhere in it.
  const OccupancyGrid g = rectangles(6, 6, 0.1, {{1, 1, 5, 5}});
  ParticleFilter pf = makeFilter(g, 13, 1000);
  pf.initGaussian(Eigen::Vector3d(3, 3, 0), Eigen::Matrix3d::Identity() * 0.01, 0.0);
  pf.update(step(0.0, 0.5, 0.0));
  pf.update(step(0.6, 6.0, 0.0));
  EXPECT_EQ(pf.stats().deaths, 1);
  EXPECT_EQ(pf.stats().revivals, 0);
  EXPECT_EQ(pf.stats().global_injections, 1);
  const WallMap m(g, WallMapConfig());
  double total = 0.0;
  for (const auto& p : pf.particles()) {
    EXPECT_TRUE(m.isFree({p.x, p.y}));
    total += p.weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
  EXPECT_EQ(pf.particles().size(), 1000u);
}

TEST(ParticleFilter, UnknownHeadingConvergesInAnLShapedCorridor) {
  // L: east corridor y in [0, 2], x in [0, 30]; north corridor x in [28, 30] up to y = 30.
  // The heading source's frame is rotated by -1.2 rad from the map (reported = true - 1.2).
  const OccupancyGrid g = rectangles(31, 31, 0.1, {{0, 0, 30, 2}, {28, 0, 30, 30}});
  for (uint64_t seed : {1u, 2u, 3u}) {
    ParticleFilter pf = makeFilter(g, seed, 5000);
    double x = 2.0, y = 1.0;
    pf.initKnownPosition({x, y}, Eigen::Matrix2d::Identity() * 0.09, 0.0);
    const double rot = -1.2;
    std::mt19937_64 noise(100 + seed);
    std::normal_distribution<double> n(0.0, 0.03);
    int k = 0;
    for (; x < 28.7; ++k) {
      pf.update(step(k * 0.6, 0.7 + n(noise), 0.0 + rot + n(noise)));
      x += 0.7;
    }
    for (int m = 0; m < 25; ++m, ++k) {
      pf.update(step(k * 0.6, 0.7 + n(noise), M_PI / 2 + rot + n(noise)));
      y += 0.7;
    }
    const PoseEstimate& e = pf.estimate();
    EXPECT_NEAR(e.x, x, 1.0) << "seed " << seed;
    EXPECT_NEAR(e.y, y, 1.5) << "seed " << seed;
    EXPECT_NEAR(wrapAngle(e.yaw - M_PI / 2), 0.0, 0.1) << "seed " << seed;
    EXPECT_GT(e.cluster_weight, 0.9) << "seed " << seed;
    EXPECT_GT(pf.stats().resamples, 0) << "seed " << seed;
    EXPECT_GE(static_cast<int>(pf.particles().size()), pf.config().min_particles);
  }
}

TEST(ParticleFilter, InitialDrawsStayOnTheStartsSideOfAWall) {
  // Two rooms x in [0, 10] and [10.2, 20] (y in [0, 10]) split by a 0.2 m wall; the start is
  // 0.5 m from the wall with a 1 m position sigma: a third of a Gaussian lies beyond the wall.
  const OccupancyGrid g = rectangles(20.0, 10.0, 0.1, {{0, 0, 10, 10}, {10.2, 0, 20, 10}});
  for (bool known_heading : {false, true}) {
    ParticleFilter pf = makeFilter(g, 4, 3000);
    if (known_heading) {
      pf.initGaussian({9.5, 5.0, 0.0}, Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal(), 0.0);
    } else {
      pf.initKnownPosition({9.5, 5.0}, Eigen::Matrix2d::Identity(), 0.0);
    }
    for (const auto& p : pf.particles()) ASSERT_LT(p.x, 10.0) << "known heading " << known_heading;
    // P(x > 10) = P(z > 0.5) = 0.3085 of the draws were redrawn at least once.
    EXPECT_GT(pf.stats().init_in_wall, 0.25 * 3000);
  }
}

TEST(ParticleFilter, HeadingVarianceIsTakenAsAccumulatedByDefault) {
  // A heading source whose variance grows by dv per step (v_k = k dv, as a gyro's integrated
  // noise): by default each step is moved with dv (the first with none), exactly as a filter
  // told to take the variances as given with the stream 0, dv, dv, ...
  const double dv = 0.02 * 0.02;
  const NoConstraint free_space(Eigen::Vector2d(-100, -100), Eigen::Vector2d(100, 100));
  auto run = [&](bool increments) {
    ParticleFilterConfig c;
    c.max_particles = 500;
    c.min_particles = 500;
    c.heading_variance_increments = increments;
    ParticleFilter pf(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                      std::make_shared<NoConstraint>(free_space), RandomEngine(9));
    pf.initGaussian({0, 0, 0}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal(), 0.0);
    for (int k = 0; k < 50; ++k) {
      StepInput s = step(k * 0.5, 0.7, 0.0);
      s.heading_variance = increments ? k * dv : (k == 0 ? 0.0 : dv);
      pf.update(s);
    }
    return pf.particles();
  };
  const auto a = run(true), b = run(false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // k dv - (k - 1) dv differs from dv by rounding only.
    EXPECT_NEAR(a[i].x, b[i].x, 1e-9);
    EXPECT_NEAR(a[i].y, b[i].y, 1e-9);
  }
}

TEST(ParticleFilter, LineageChangesNothingAndWithoutResamplingGivesEachStepsMean) {
  // keep_lineage only records: the same seed gives the same particles, estimates and counters
  // with it on and off (a corridor walk with a heading bias: resamples happen).
  const OccupancyGrid g = corridor();
  auto run = [&](bool lineage) {
    ParticleFilterConfig c;
    c.keep_lineage = lineage;
    ParticleFilter pf = makeFilter(g, 5, 1500, c);
    pf.initKnownPosition({2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.1, 0.0);
    for (int k = 0; k < 40; ++k) pf.update(step(k * 0.6, 0.7, 0.1));
    return pf;
  };
  const ParticleFilter a = run(false), b = run(true);
  ASSERT_GT(b.stats().resamples, 0);
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t k = 0; k < a.particles().size(); ++k) {
    ASSERT_EQ(a.particles()[k].x, b.particles()[k].x);
    ASSERT_EQ(a.particles()[k].weight, b.particles()[k].weight);
  }
  EXPECT_EQ(a.estimate().x, b.estimate().x);
  EXPECT_EQ(a.stats().resamples, b.stats().resamples);
  EXPECT_TRUE(a.smoothedTrack().empty());
  const std::vector<SmoothedPoint> track = b.smoothedTrack();
  ASSERT_EQ(track.size(), 41u);
  for (std::size_t k = 0; k < track.size(); ++k) EXPECT_EQ(track[k].step, static_cast<long>(k));
  // The last point is today's weighted mean of every particle.
  double sx = 0.0, sw = 0.0;
  for (const auto& p : b.particles()) {
    sx += p.weight * p.x;
    sw += p.weight;
  }
  EXPECT_NEAR(track.back().x, sx / sw, 1e-5);

  // No map and no resampling (the weights stay uniform, ESS = N): each particle is its own
  // ancestor, so the smoothed point of step k is the plain mean of the particles after step k.
  ParticleFilterConfig c;
  c.keep_lineage = true;
  c.max_particles = 500;
  ParticleFilter free_pf(
      c, std::make_shared<StepMotionModel>(StepMotionConfig()),
      std::make_shared<NoConstraint>(Eigen::Vector2d(-100, -100), Eigen::Vector2d(100, 100)),
      RandomEngine(9));
  free_pf.initKnownPosition({0.0, 0.0}, Eigen::Matrix2d::Identity(), 0.0);
  std::vector<Eigen::Vector2d> means;
  auto mean = [&]() {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& p : free_pf.particles()) m += Eigen::Vector2d(p.x, p.y);
    return Eigen::Vector2d(m / static_cast<double>(free_pf.particles().size()));
  };
  means.push_back(mean());
  for (int k = 0; k < 20; ++k) {
    free_pf.update(step(k * 0.6, 0.7, 0.3 * k));
    means.push_back(mean());
  }
  ASSERT_EQ(free_pf.stats().resamples, 0);
  const std::vector<SmoothedPoint> free_track = free_pf.smoothedTrack();
  ASSERT_EQ(free_track.size(), means.size());
  for (std::size_t k = 0; k < means.size(); ++k) {
    EXPECT_NEAR(free_track[k].x, means[k].x(), 1e-4) << "step " << k;  // float storage
    EXPECT_NEAR(free_track[k].y, means[k].y(), 1e-4) << "step " << k;
  }
  // The smoothed yaw of the last step: its reference heading plus the circular mean of the
  // offsets (uniform weights).
  double ss = 0.0, sc = 0.0;
  for (const auto& p : free_pf.particles()) {
    ss += std::sin(p.heading_offset);
    sc += std::cos(p.heading_offset);
  }
  EXPECT_NEAR(std::remainder(free_track.back().yaw - (0.3 * 19 + std::atan2(ss, sc)), 2 * M_PI),
              0.0, 1e-5);
}

TEST(ParticleFilter, SmoothedTrackResolvesAnAmbiguityTheMapSettlesLater) {
  // Corridor y in [0, 2], x in [0, 40], closed at both ends, and one branch north at its east end
  // (x in [36, 40]). The walker starts in the middle (20, 1) with the heading unknown and walks
  // 17.5 m east, then 10 m north. Along the first leg east and west are equally possible (the
  // corridor is symmetric), so the filter holds two clusters; at the turn the western hypothesis
  // (which turns south into the wall at x = 2.5) dies. The smoothed track then places the first
  // leg in the east, within 0.5 m of the truth, where the causal estimate could not know it.
  const OccupancyGrid g = rectangles(41, 21, 0.1, {{0, 0, 40, 2}, {36, 0, 40, 20}});
  for (uint64_t seed : {1u, 2u, 3u}) {
    ParticleFilterConfig c;
    c.keep_lineage = true;
    c.initial_scale_sigma = 0.03;
    ParticleFilter pf = makeFilter(g, seed, 4000, c);
    pf.initKnownPosition({20.0, 1.0}, Eigen::Matrix2d::Identity() * 0.04, 0.0);
    const double rot = 0.8;  // reported heading = map yaw - rot
    std::vector<Eigen::Vector2d> truth{{20.0, 1.0}};
    double min_cluster_weight = 1.0;
    int k = 0;
    for (; k < 25; ++k) {
      pf.update(step(k * 0.6, 0.7, 0.0 - rot));
      truth.push_back(truth.back() + Eigen::Vector2d(0.7, 0.0));
      if (k >= 10) min_cluster_weight = std::min(min_cluster_weight, pf.estimate().cluster_weight);
    }
    for (int m = 0; m < 14; ++m, ++k) {
      pf.update(step(k * 0.6, 0.7, M_PI / 2 - rot));
      truth.push_back(truth.back() + Eigen::Vector2d(0.0, 0.7));
    }
    EXPECT_LT(min_cluster_weight, 0.8) << "seed " << seed << ": the first leg was not ambiguous";
    EXPECT_GT(pf.estimate().cluster_weight, 0.95) << "seed " << seed;
    const std::vector<SmoothedPoint> track = pf.smoothedTrack();
    ASSERT_EQ(track.size(), truth.size());
    for (std::size_t i = 5; i < truth.size(); ++i) {
      // Tolerance: two sigmas of the scale (0.03) over the 17.5 m of the leg, and half a metre.
      EXPECT_NEAR(track[i].x, truth[i].x(), 0.5 + 2 * 0.03 * 17.5)
          << "seed " << seed << " step " << i;
      EXPECT_NEAR(track[i].y, truth[i].y(), 0.5 + 2 * 0.03 * 10)
          << "seed " << seed << " step " << i;
      // The walking direction: east on the first leg, north on the second (the step's reported
      // heading + rot), within 0.2 rad.
      const double yaw = i <= 25 ? 0.0 : M_PI / 2;
      EXPECT_NEAR(std::remainder(track[i].yaw - yaw, 2 * M_PI), 0.0, 0.2)
          << "seed " << seed << " step " << i;
    }
  }
}

TEST(ParticleFilter, LineagePruningKeepsTheSmoothedTrackAndHoldsLess) {
  // The ambiguity walk above (resampling, two clusters, one dying at the turn) and the revival
  // walk below (a cut): dropping the nodes without a descendant leaves the smoothed track the
  // same bit for bit. Kept whole, the lineage holds 16 bytes per particle per step (and 32 per
  // step); pruned, less.
  struct Run {
    std::vector<SmoothedPoint> track;
    std::size_t peak = 0, end = 0, nodes = 0, steps = 0;
    long deaths = 0;
  };
  auto ambiguity = [](bool prune) {
    const OccupancyGrid g = rectangles(41, 21, 0.1, {{0, 0, 40, 2}, {36, 0, 40, 20}});
    ParticleFilterConfig c;
    c.keep_lineage = true;
    c.prune_lineage = prune;
    c.initial_scale_sigma = 0.03;
    ParticleFilter pf = makeFilter(g, 2, 4000, c);
    pf.initKnownPosition({20.0, 1.0}, Eigen::Matrix2d::Identity() * 0.04, 0.0);
    Run r;
    r.nodes = pf.particles().size();
    for (int k = 0; k < 39; ++k) {
      pf.update(step(k * 0.6, 0.7, (k < 25 ? 0.0 : M_PI / 2) - 0.8));
      r.nodes += pf.particles().size();
    }
    r.track = pf.smoothedTrack();
    r.peak = pf.lineagePeakBytes();
    r.end = pf.lineageBytes();
    r.steps = 40;
    return r;
  };
  auto revival = [](bool prune) {
    const OccupancyGrid g = rectangles(30, 22, 0.1, {{0, 0, 30, 2}, {20, 0, 22, 22}});
    ParticleFilterConfig c;
    c.revival_position_sigma = 2.0;
    c.initial_scale_sigma = 0.005;
    c.keep_lineage = true;
    c.prune_lineage = prune;
    ParticleFilter pf = makeFilter(g, 11, 3000, c);
    pf.initGaussian(Eigen::Vector3d(2.5, 1.0, 0.0),
                    Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal(), 0.0);
    int k = 0;
    for (double x = 6.0; x < 20.9; ++k, x += 0.75) pf.update(step(k * 0.6, 0.75, 0.0));
    for (int n = 0; n < 12; ++n, ++k) pf.update(step(k * 0.6, 0.75, M_PI / 2));
    Run r;
    r.track = pf.smoothedTrack();
    r.deaths = pf.stats().deaths;
    return r;
  };
  for (const auto& walk :
       {std::function<Run(bool)>(ambiguity), std::function<Run(bool)>(revival)}) {
    const Run kept = walk(false), pruned = walk(true);
    ASSERT_EQ(kept.track.size(), pruned.track.size());
    for (std::size_t i = 0; i < kept.track.size(); ++i) {
      EXPECT_EQ(kept.track[i].step, pruned.track[i].step);
      EXPECT_EQ(kept.track[i].x, pruned.track[i].x) << "step " << i;
      EXPECT_EQ(kept.track[i].y, pruned.track[i].y) << "step " << i;
      EXPECT_EQ(kept.track[i].yaw, pruned.track[i].yaw) << "step " << i;
    }
    if (kept.steps > 0) {
      EXPECT_EQ(kept.peak, 16 * kept.nodes + 32 * kept.steps);
      EXPECT_EQ(kept.end, kept.peak);
      std::printf("lineage: kept whole %zu bytes, pruned %zu at the end (%zu at most)\n", kept.end,
                  pruned.end, pruned.peak);
      EXPECT_LE(pruned.peak, kept.peak);
      EXPECT_LT(pruned.end, kept.end);
    } else {
      EXPECT_EQ(kept.deaths, 1);
    }
  }
}

TEST(ParticleFilter, SmoothedTrackSpansARevival) {
  // As RevivesByBacktrackingWhenEveryParticleDies: every particle dies once; the smoothed track
  // still has one finite point per step (the part before the cut frozen with the last weights).
  const OccupancyGrid g = rectangles(30, 22, 0.1, {{0, 0, 30, 2}, {20, 0, 22, 22}});
  ParticleFilterConfig c;
  c.revival_position_sigma = 2.0;
  c.initial_scale_sigma = 0.005;
  c.keep_lineage = true;
  ParticleFilter pf = makeFilter(g, 11, 3000, c);
  pf.initGaussian(Eigen::Vector3d(2.5, 1.0, 0.0), Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal(),
                  0.0);
  int k = 0;
  for (double x = 6.0; x < 20.9; ++k, x += 0.75) pf.update(step(k * 0.6, 0.75, 0.0));
  for (int n = 0; n < 12; ++n, ++k) pf.update(step(k * 0.6, 0.75, M_PI / 2));
  ASSERT_EQ(pf.stats().deaths, 1);
  const std::vector<SmoothedPoint> track = pf.smoothedTrack();
  ASSERT_EQ(track.size(), static_cast<std::size_t>(k + 1));
  for (std::size_t i = 0; i < track.size(); ++i) {
    EXPECT_EQ(track[i].step, static_cast<long>(i));
    EXPECT_TRUE(std::isfinite(track[i].x) && std::isfinite(track[i].y)) << "step " << i;
  }
  EXPECT_NEAR(track.back().x, pf.estimate().x, 1.0);
}

// A step that is not `scaled` (on stairs, climb_detector.h) moves a particle by its length
// whatever the particle's step-length scale; a scaled one by scale x length. Noise made
// negligible, so the moves are the expectation.
TEST(StepMotionModel, AnUnscaledStepIgnoresTheParticlesScale) {
  StepMotionConfig c;
  c.length_sigma_min = 1e-12;
  c.heading_sigma_min = 1e-12;
  c.scale_walk_sigma = 0.0;
  c.offset_walk_sigma = 0.0;
  const StepMotionModel model(c);
  RandomEngine rng(1);
  StepInput s;
  s.length = 0.6;
  Particle p;
  p.scale = 0.5;
  model.propagate(s, p, rng);
  EXPECT_NEAR(p.x, 0.3, 1e-9);
  s.scaled = false;
  model.propagate(s, p, rng);
  EXPECT_NEAR(p.x, 0.9, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_EQ(p.scale, 0.5);
}

TEST(ParticleFilter, UpdateBeforeInitialisationThrows) {
  ParticleFilter pf = makeFilter(corridor(), 1, 100);
  EXPECT_THROW(pf.update(step(0, 1, 0)), std::logic_error);
}

}  // namespace
}  // namespace pdr_localization
