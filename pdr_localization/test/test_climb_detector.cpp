// ClimbDetector (climb_detector.h): the vertical rate from pressures made by the hypsometric
// equation here, which samples it uses, and what it does to a step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pdr_localization/climb_detector.h"

using pdr_localization::ClimbConfig;
using pdr_localization::ClimbDetector;
using pdr_localization::StepInput;

namespace {

// Static pressure [Pa] at height z [m] in an isothermal column at 20 degC (R_d = 287.05 J/(kg K),
// g = 9.80665 m/s^2), 101325 Pa at z = 0.
double pressureAt(double z) {
  const double scale_height = 287.05 * (20.0 + 273.15) / 9.80665;
  return 101325.0 * std::exp(-z / scale_height);
}

// Level until 10 s, then up at 0.3 m/s until 20 s (3 m), level again; 25 Hz. The detector keeps
// the samples of the last window + kHistory = 12 s.
double heightAt(double t) { return t < 10.0 ? 0.0 : t < 20.0 ? 0.3 * (t - 10.0) : 3.0; }

ClimbDetector climbing(double until) {
  ClimbDetector d{ClimbConfig()};
  for (int k = 0; k * 0.04 <= until + 1e-9; ++k)
    d.addPressure(k * 0.04, pressureAt(heightAt(k * 0.04)));
  return d;
}

StepInput step(double t, double length) {
  StepInput s;
  s.t = t;
  s.length = length;
  s.length_variance = 0.01;
  return s;
}

}  // namespace

TEST(ClimbDetector, RateIsTheAltitudesSlope) {
  const ClimbDetector d = climbing(16.0);
  EXPECT_NEAR(d.rateAt(5.0), 0.0, 1e-9);
  EXPECT_NEAR(d.rateAt(15.0), 0.3, 1e-4);
  const ClimbDetector later = climbing(30.0);
  EXPECT_NEAR(later.rateAt(19.9), 0.3, 1e-4);
  EXPECT_NEAR(later.rateAt(25.0), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(later.rateAt(15.0)));  // older than the samples kept
}

TEST(ClimbDetector, OnlyTheSamplesUpToTheStepCount) {
  // At 10.0 s the window (8, 10] is level: the climb after it must not be seen, though its
  // samples have come.
  const ClimbDetector d = climbing(16.0);
  EXPECT_NEAR(d.rateAt(10.0), 0.0, 1e-9);
  // One second into the climb half the window climbs: the least-squares slope of the hinge
  // z = 0.3 max(0, s - 10) on 50 samples over (9, 11], computed here.
  double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
  for (int k = 226; k <= 275; ++k) {
    const double s = k * 0.04, z = heightAt(s);
    n += 1, sx += s, sz += z, sxx += s * s, sxz += s * z;
  }
  EXPECT_NEAR(d.rateAt(11.0), (n * sxz - sx * sz) / (n * sxx - sx * sx), 1e-4);
}

TEST(ClimbDetector, StepsWhileClimbingOrFallingGetAWiderLength) {
  ClimbDetector up = climbing(16.0);
  const StepInput level = up.apply(step(5.0, 0.4));
  EXPECT_EQ(level.length_variance, 0.01);
  const StepInput stairs = up.apply(step(15.0, 0.4));
  EXPECT_EQ(stairs.length, 0.4);  // the length is not corrected
  EXPECT_TRUE(level.scaled);
  EXPECT_FALSE(stairs.scaled);  // nor scaled by a particle's level-walking scale
  EXPECT_NEAR(stairs.length_variance, 0.01 + 0.4 * 0.4, 1e-12);
  EXPECT_EQ(up.counters().climbing_steps, 1u);
  // Down the same stairs.
  ClimbDetector down{ClimbConfig()};
  for (int k = 0; k <= 400; ++k) down.addPressure(k * 0.04, pressureAt(3.0 - heightAt(k * 0.04)));
  EXPECT_NEAR(down.rateAt(15.0), -0.3, 1e-4);
  EXPECT_GT(down.apply(step(15.0, 0.4)).length_variance, 0.1);
  // length_sigma_ratio 0: off.
  ClimbConfig off;
  off.length_sigma_ratio = 0.0;
  ClimbDetector none(off);
  for (int k = 0; k <= 400; ++k) none.addPressure(k * 0.04, pressureAt(heightAt(k * 0.04)));
  EXPECT_EQ(none.apply(step(15.0, 0.4)).length_variance, 0.01);
}

// BMP280-like pressure as pdr_sim models it: white noise of `noise_sd` Pa, whole pascals, 25 Hz,
// and the waist's bounce (4 cm at 2 steps/s), over `height(t)`; a step every 0.48 s from 3 s to
// `duration`. The fraction of steps widened, and the largest |rate| seen.
struct Widened {
  double fraction = 0.0, worst_rate = 0.0;
};
Widened widenedSteps(double noise_sd, double duration, double (*height)(double)) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, noise_sd);
  ClimbDetector d{ClimbConfig()};
  int steps = 0, widened = 0;
  Widened w;
  for (int k = 0; k * 0.04 < duration; ++k) {
    const double t = k * 0.04;
    const double z = height(t) + 0.02 * std::sin(2 * M_PI * 2.0 * t);
    d.addPressure(t, std::round(pressureAt(z) + noise(rng)));
    if (k % 12 == 0 && t > 3.0) {
      w.worst_rate = std::max(w.worst_rate, std::fabs(d.rateAt(t)));
      widened += d.apply(step(t, 0.7)).length_variance > 0.01 ? 1 : 0;
      ++steps;
    }
  }
  w.fraction = static_cast<double>(widened) / steps;
  return w;
}

double level(double) { return 0.0; }
double stairs(double t) { return 0.3 * t; }  // 0.3 m/s up, all the way

TEST(ClimbDetector, ABarometersNoiseOnTheLevelIsNoClimb) {
  // The BMP280's "indoor navigation" setting (0.19 Pa), pdr_sim's two_floors (1 Pa) and the
  // part's noisiest setting (3.1 Pa: ultra low power, no IIR filter); an hour on the level.
  for (double sd : {0.19, 1.0, 3.1}) {
    const Widened w = widenedSteps(sd, 3600.0, level);
    std::printf(
        "[ FIGURE ] level, 1 h of pressure with %.2f Pa noise: |rate| at most %.3f m/s, "
        "%.2f %% of the steps widened\n",
        sd, w.worst_rate, 100.0 * w.fraction);
    if (sd < 2.0) {
      EXPECT_EQ(w.fraction, 0.0) << sd << " Pa";
      EXPECT_LT(w.worst_rate, ClimbConfig().rate_threshold) << sd << " Pa";
    } else {
      // The rate passes the threshold often (0.26 m/s at most); the significance test keeps
      // about the Gaussian tail beyond 3 standard errors, 0.27 %.
      EXPECT_GT(w.worst_rate, ClimbConfig().rate_threshold);
      EXPECT_LT(w.fraction, 0.01);
    }
  }
}

TEST(ClimbDetector, StairsStandOutOfTheNoise) {
  // Up at 0.3 m/s: the slope's standard error with 3.1 Pa noise is ~0.065 m/s, so 0.3 m/s is
  // ~4.6 of them and all but a few % of the steps are widened.
  for (double sd : {0.19, 1.0, 3.1}) {
    const Widened w = widenedSteps(sd, 120.0, stairs);
    std::printf("[ FIGURE ] 0.3 m/s up, %.2f Pa noise: %.1f %% of the steps widened\n", sd,
                100.0 * w.fraction);
    EXPECT_GT(w.fraction, sd < 2.0 ? 0.999 : 0.8) << sd << " Pa";
  }
}

TEST(ClimbDetector, TooFewSamplesTellNothing) {
  ClimbDetector d{ClimbConfig()};
  EXPECT_TRUE(std::isnan(d.rateAt(1.0)));
  EXPECT_EQ(d.apply(step(1.0, 0.5)).length_variance, 0.01);
  EXPECT_EQ(d.counters().steps_no_rate, 1u);
  // Samples over less than half the window.
  for (int k = 0; k < 20; ++k) d.addPressure(10.0 + k * 0.04, pressureAt(0.0));
  EXPECT_TRUE(std::isnan(d.rateAt(10.76)));
  for (int k = 20; k < 60; ++k) d.addPressure(10.0 + k * 0.04, pressureAt(0.0));
  EXPECT_FALSE(std::isnan(d.rateAt(12.36)));
  // Older than the samples kept.
  for (int k = 60; k < 1000; ++k) d.addPressure(10.0 + k * 0.04, pressureAt(0.0));
  EXPECT_TRUE(std::isnan(d.rateAt(12.36)));
}

TEST(ClimbDetector, BadPressuresAreCountedAndTimeGoingBackRestarts) {
  ClimbDetector d = climbing(16.0);
  d.addPressure(16.1, NAN);
  d.addPressure(16.1, -5.0);
  d.addPressure(16.1, 2e5);
  EXPECT_EQ(d.counters().rejected, 3u);
  EXPECT_NEAR(d.rateAt(15.0), 0.3, 1e-4);
  // A bag looping: the samples before are forgotten, the new time line starts level.
  for (int k = 0; k <= 100; ++k) d.addPressure(k * 0.04, pressureAt(3.0));
  EXPECT_EQ(d.counters().time_resets, 1u);
  EXPECT_NEAR(d.rateAt(3.0), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(d.rateAt(15.0)));
}

TEST(ClimbDetector, BadConfigurationNamesTheField) {
  ClimbConfig c;
  c.window = 0.0;
  EXPECT_NE(c.validate().find("window = 0"), std::string::npos) << c.validate();
  c = ClimbConfig();
  c.rate_threshold = -1.0;
  EXPECT_NE(c.validate().find("rate_threshold"), std::string::npos);
  c = ClimbConfig();
  c.length_sigma_ratio = NAN;
  EXPECT_NE(c.validate().find("length_sigma_ratio"), std::string::npos);
  c = ClimbConfig();
  c.air_temperature = 80.0;
  EXPECT_THROW(ClimbDetector{c}, std::invalid_argument);
}
