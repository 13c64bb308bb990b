// The building's constants (fitWalk, fitBuilding) on synthetic walks whose rotation from the
// steps' heading frame, field direction and step-length scale are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pdr_localization/building_constants.h"

namespace pdr_localization {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A walk in the map frame along three legs from (5, 3), 0.7 m steps at 2 steps/s, reported as
// the pipeline would see it: lengths / scale, headings in a frame rotated by -rotation from the
// map, the field at map yaw `north` + field_error (NaN: no field).
SurveyedWalk syntheticWalk(double rotation, double scale, double north, double field_error) {
  SurveyedWalk w;
  const double legs[3][2] = {{20.0, 10.0 * kDeg}, {14.0, 100.0 * kDeg}, {25.0, -35.0 * kDeg}};
  double t = 100.0, x = 5.0, y = 3.0;
  w.waypoints.push_back({t, x, y});
  for (const auto& leg : legs) {
    const int n = static_cast<int>(std::round(leg[0] / 0.7));
    for (int k = 0; k < n; ++k) {
      t += 0.5;
      x += 0.7 * std::cos(leg[1]);
      y += 0.7 * std::sin(leg[1]);
      StepInput s;
      s.t = t;
      s.length = 0.7 / scale;
      s.heading = wrapAngle(leg[1] - rotation);
      s.mag_yaw = std::isnan(field_error) ? NAN : wrapAngle(north + field_error - rotation);
      w.steps.push_back(s);
    }
    w.waypoints.push_back({t, x, y});
  }
  return w;
}

TEST(BuildingConstants, OneWalkRecoversItsRotationScaleAndField) {
  // 37.5 deg lies on the oracle's 0.5 degree grid: recovered to rounding.
  const WalkFit f = fitWalk(syntheticWalk(37.5 * kDeg, 1.25, 100.0 * kDeg, 0.0));
  EXPECT_NEAR(f.rotation, 37.5 * kDeg, 1e-9);
  EXPECT_NEAR(f.scale, 1.25, 1e-9);
  EXPECT_NEAR(f.field_yaw, 100.0 * kDeg, 1e-9);
  EXPECT_EQ(f.field_steps, 29u + 20u + 36u);
  // Off the grid: within half a grid step.
  const WalkFit g = fitWalk(syntheticWalk(-12.3 * kDeg, 0.8, 100.0 * kDeg, 0.0));
  EXPECT_NEAR(wrapAngle(g.rotation + 12.3 * kDeg), 0.0, 0.25 * kDeg + 1e-9);
  EXPECT_NEAR(g.scale, 0.8, 1e-9);
  EXPECT_NEAR(g.field_yaw, 100.0 * kDeg, 0.25 * kDeg + 1e-9);
}

// Four walks around a rotation of 179 deg (two at +4, two at -4 deg: across the wrap at 180),
// scales 0.8 / 0.9 / 1.1 / 1.3, the field 100 deg off by +2 / -2 deg, one walk without it.
std::vector<WalkFit> fourWalks() {
  const double d = 4.0 * kDeg, r0 = 179.0 * kDeg, north = 100.0 * kDeg;
  return {fitWalk(syntheticWalk(r0 + d, 0.8, north, 2.0 * kDeg)),
          fitWalk(syntheticWalk(r0 - d, 1.3, north, -2.0 * kDeg)),
          fitWalk(syntheticWalk(r0 + d, 1.1, north, NAN)),
          fitWalk(syntheticWalk(r0 - d, 0.9, north, 0.0))};
}

TEST(BuildingConstants, AllWalks) {
  const BuildingConstants c = fitBuilding(fourWalks());
  const double d = 4.0 * kDeg;
  EXPECT_EQ(c.walks, 4u);
  EXPECT_NEAR(c.heading_offset_mean, 179.0 * kDeg, 1e-9);  // an arithmetic mean gives about 0
  // Two pairs at +-d: mean resultant length cos d.
  EXPECT_NEAR(c.heading_offset_sigma, std::sqrt(-2.0 * std::log(std::cos(d))), 1e-9);
  EXPECT_NEAR(c.rotation_deviation_median, d, 1e-9);
  EXPECT_EQ(c.field_walks, 3u);
  // +2, -2 and 0 deg about 100 deg: the mean is 100 deg.
  EXPECT_NEAR(c.mag_north_yaw, 100.0 * kDeg, 1e-9);
  const double r = (1.0 + 2.0 * std::cos(2.0 * kDeg)) / 3.0;
  EXPECT_NEAR(c.mag_north_spread, std::sqrt(-2.0 * std::log(r)), 1e-9);
  EXPECT_EQ(c.scale_walks, 4u);
  EXPECT_NEAR(c.step_scale, 1.0, 1e-9);       // (0.9 + 1.1) / 2
  EXPECT_NEAR(c.step_scale_p10, 0.83, 1e-9);  // 0.8 + 0.3 (0.9 - 0.8)
  EXPECT_NEAR(c.step_scale_p90, 1.24, 1e-9);  // 1.1 + 0.7 (1.3 - 1.1)
}

TEST(BuildingConstants, LeaveOneOut) {
  const double d = 4.0 * kDeg;
  // Without walk 0 (+d, scale 0.8, field +2 deg): rotations -d, +d, -d about 179 deg.
  const BuildingConstants c = fitBuilding(fourWalks(), 0);
  EXPECT_EQ(c.walks, 3u);
  EXPECT_NEAR(c.heading_offset_mean, 179.0 * kDeg - std::atan(std::tan(d) / 3.0), 1e-9);
  const double r = std::hypot(3.0 * std::cos(d), std::sin(d)) / 3.0;
  EXPECT_NEAR(c.heading_offset_sigma, std::sqrt(-2.0 * std::log(r)), 1e-9);
  EXPECT_EQ(c.field_walks, 2u);                                   // -2 and 0 deg
  EXPECT_NEAR(c.mag_north_yaw, 100.0 * kDeg - 1.0 * kDeg, 1e-9);  // their bisector
  EXPECT_NEAR(c.step_scale, 1.1, 1e-9);                           // 0.9, 1.1, 1.3
  // Leaving out a walk the others do not contain changes nothing.
  EXPECT_DOUBLE_EQ(fitBuilding(fourWalks(), 7).heading_offset_mean,
                   fitBuilding(fourWalks()).heading_offset_mean);
}

// Walks that agree exactly: the spread is 0. Their mean resultant length can round to just
// above 1, where sqrt(-2 ln R) is NaN, which must not come out as the cap (pi: "no idea"). The
// prior's sigma is floored at the oracle grid's rounding, 0.5 deg / sqrt(12) = 0.00252 rad: a
// sigma of 0 is refused by the building file's readers and the particle filter (two real walks
// of site 1 can agree to the 0.5 degree grid); the field's spread (information only) stays +0,
// not the -0 sqrt(-0) gave, which the file showed as "-0".
TEST(BuildingConstants, IdenticalWalksHaveNoSpread) {
  const double grid_rounding_sd = 0.5 * kDeg / std::sqrt(12.0);
  // Three walks at -3.119599324476793 rad give R = 1 + 2.2e-16 (found by a scan of angles).
  for (double rotation :
       {-3.119599324476793, -3.0850383787277931, 0.3, 179.0 * kDeg, 15.0 * kDeg}) {
    WalkFit w;
    w.rotation = rotation;
    w.scale = 1.0;
    w.field_yaw = rotation;
    w.field_steps = 10;
    for (const BuildingConstants& c : {fitBuilding({w, w, w}), fitBuilding({w, w})}) {
      EXPECT_NEAR(c.heading_offset_mean, rotation, 1e-12);
      EXPECT_NEAR(c.heading_offset_sigma, grid_rounding_sd, 1e-12) << "rotation " << rotation;
      EXPECT_NEAR(c.mag_north_spread, 0.0, 1e-6) << "rotation " << rotation;
      EXPECT_FALSE(std::signbit(c.mag_north_spread)) << "rotation " << rotation;
    }
  }
  // Above the floor the spread is the walks' own (AllWalks checks it at 4 deg).
  WalkFit a, b;
  a.rotation = 0.0;
  b.rotation = 1.0 * kDeg;
  a.scale = b.scale = 1.0;
  EXPECT_NEAR(fitBuilding({a, b}).heading_offset_sigma,
              std::sqrt(-2.0 * std::log(std::cos(0.5 * kDeg))), 1e-9);
}

TEST(BuildingConstants, RefusesTooLittle) {
  SurveyedWalk one_point = syntheticWalk(0.0, 1.0, 0.0, 0.0);
  one_point.waypoints.resize(1);
  EXPECT_THROW(fitWalk(one_point), std::invalid_argument);
  const std::vector<WalkFit> walks = fourWalks();
  EXPECT_THROW(fitBuilding({walks[0]}), std::invalid_argument);
  EXPECT_THROW(fitBuilding({walks[0], walks[1]}, 1), std::invalid_argument);
  WalkFit still = walks[0];
  still.scale = NAN;  // a track that did not move
  EXPECT_THROW(fitBuilding({still, still}), std::invalid_argument);
  const BuildingConstants no_field = fitBuilding({walks[2], walks[2]});
  EXPECT_EQ(no_field.field_walks, 0u);
  EXPECT_TRUE(std::isnan(no_field.mag_north_yaw));
}

}  // namespace
}  // namespace pdr_localization
