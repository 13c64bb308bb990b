// switchMap (map_switch.h): the rule the particle_filter node and pdr_offline --barometer share
// when the walker changes floor.
#include <gtest/gtest.h>

#include <cmath>

#include "pdr_localization/map_switch.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

using testing::Rect;

struct Floors {
  // Ground floor: a 10 m x 4 m corridor. Upper floor: the same corridor and a room north of it.
  std::shared_ptr<const WallMap> ground =
      testing::wallMap(testing::rectangles(12, 12, 0.1, {{1, 1, 11, 5}}));
  std::shared_ptr<const WallMap> upper =
      testing::wallMap(testing::rectangles(12, 12, 0.1, {{1, 1, 11, 5}, {4, 4.9, 8, 11}}));
};

std::unique_ptr<ParticleFilter> walkedFilter(const Floors& f) {
  ParticleFilterConfig c;
  c.max_particles = 2000;
  auto filter =
      std::make_unique<ParticleFilter>(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                                       std::make_shared<WallConstraint>(f.ground), RandomEngine(7));
  filter->initGaussian(Eigen::Vector3d(2.0, 3.0, 0.0),
                       Eigen::Vector3d(0.05, 0.05, 0.01).asDiagonal(), 0.0);
  for (int k = 0; k < 8; ++k) {
    StepInput s;
    s.t = k + 1.0;
    s.length = 0.7;
    s.length_variance = 0.01;
    s.heading = 0.0;
    s.heading_variance = 0.001;
    filter->update(s);
  }
  return filter;
}

TEST(MapSwitch, RedrawCentresANewFilterOnTheRunningEstimate) {
  const Floors f;
  std::unique_ptr<ParticleFilter> old = walkedFilter(f);
  const PoseEstimate before = old->estimate();
  MapSwitchResult r = switchMap(std::move(old), f.upper, ParticleFilterConfig(),
                                std::make_shared<StepMotionModel>(StepMotionConfig()), 3, 0.0,
                                MapSwitchMode::kRedraw);
  ASSERT_TRUE(r.carried);
  ASSERT_TRUE(r.filter->initialized());
  const PoseEstimate& after = r.filter->estimate();
  // N draws around the estimate with its covariance + 0.04 m^2: the mean within 4 standard
  // errors, the variance within 4 standard errors of a sample variance (v sqrt(2 / N)).
  const double v = before.covariance(0, 0) + kRedrawPositionVariance;
  const double n = static_cast<double>(r.filter->particles().size());
  EXPECT_NEAR(after.x, before.x, 4.0 * std::sqrt(v / n));
  EXPECT_NEAR(after.y, before.y, 4.0 * std::sqrt((before.covariance(1, 1) + 0.04) / n));
  EXPECT_NEAR(after.covariance(0, 0), v, 4.0 * v * std::sqrt(2.0 / n));
  // The scales are the prior's again (1 +- the model's spread), not what the walk taught.
  double mean_scale = 0.0;
  for (const Particle& p : r.filter->particles()) mean_scale += p.scale;
  mean_scale /= r.filter->particles().size();
  EXPECT_NEAR(mean_scale, 1.0, 0.02);
}

TEST(MapSwitch, KeepCarriesEveryParticleOntoTheNewWalls) {
  const Floors f;
  std::unique_ptr<ParticleFilter> old = walkedFilter(f);
  const std::vector<Particle> particles = old->particles();
  const ParticleFilter* address = old.get();
  MapSwitchResult r = switchMap(std::move(old), f.upper, ParticleFilterConfig(),
                                std::make_shared<StepMotionModel>(StepMotionConfig()), 3, 0.0,
                                MapSwitchMode::kKeepParticles);
  ASSERT_TRUE(r.carried);
  EXPECT_EQ(r.filter.get(), address);
  ASSERT_EQ(r.filter->particles().size(), particles.size());
  for (std::size_t i = 0; i < particles.size(); i += 37) {
    EXPECT_EQ(r.filter->particles()[i].x, particles[i].x);
    EXPECT_EQ(r.filter->particles()[i].scale, particles[i].scale);
  }
  // The new walls weigh the next steps: north into the upper floor's room, a wall on the
  // ground floor (x ~ 7.6 m lies in the room's span 4-8 m).
  StepInput north;
  north.t = 20.0;
  north.length = 0.7;
  north.length_variance = 0.01;
  north.heading = M_PI / 2;
  north.heading_variance = 0.001;
  for (int k = 0; k < 6; ++k) {
    north.t += 1.0;
    r.filter->update(north);
  }
  EXPECT_EQ(r.filter->stats().deaths, 0);
  EXPECT_GT(r.filter->estimate().y, 6.0);
}

TEST(MapSwitch, WithoutARunningEstimateTheFilterIsNewAndUninitialised) {
  const Floors f;
  MapSwitchResult r = switchMap(nullptr, f.upper, ParticleFilterConfig(),
                                std::make_shared<StepMotionModel>(StepMotionConfig()), 3, 0.0,
                                MapSwitchMode::kKeepParticles);
  EXPECT_FALSE(r.carried);
  ASSERT_TRUE(r.filter);
  EXPECT_FALSE(r.filter->initialized());
  MapSwitchMode mode;
  EXPECT_TRUE(parseMapSwitchMode("keep", &mode));
  EXPECT_EQ(mode, MapSwitchMode::kKeepParticles);
  EXPECT_FALSE(parseMapSwitchMode("Keep", &mode));
  EXPECT_THROW(
      switchMap(nullptr, testing::wallMap(testing::rectangles(2, 2, 0.1, {})),
                ParticleFilterConfig(), std::make_shared<StepMotionModel>(StepMotionConfig()), 3,
                0.0, MapSwitchMode::kRedraw),
      std::invalid_argument);
}

}  // namespace
}  // namespace pdr_localization
