#include <gtest/gtest.h>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace {

std::string errorOf(const PipelineConfig& c) {
  try {
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigValidation, DefaultsAreValid) { EXPECT_EQ(errorOf(PipelineConfig{}), ""); }

TEST(ConfigValidation, MessagesNameParameterValueAndRange) {
  PipelineConfig c;
  c.attitude.crossover_hz = -1;
  EXPECT_EQ(errorOf(c), "attitude.crossover_hz = -1 is outside (0, 10]");
  c = PipelineConfig{};
  c.moving.window = 0;
  EXPECT_EQ(errorOf(c), "moving.window = 0 is outside (0, 10]");
  c = PipelineConfig{};
  c.steps.max_step_interval = 0.1;  // below min_step_interval 0.25
  EXPECT_EQ(errorOf(c), "steps.max_step_interval = 0.1 is outside (0.25, 10]");
  c = PipelineConfig{};
  c.heading.bias_rate_threshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(c).find("heading.bias_rate_threshold = nan"), std::string::npos);
  c = PipelineConfig{};
  c.steps.cadence_fraction = 1.0;
  EXPECT_EQ(errorOf(c), "steps.cadence_fraction = 1 is outside [0, 1)");
  c = PipelineConfig{};
  c.steps.start_onset_fraction = 1.0;
  EXPECT_EQ(errorOf(c), "steps.start_onset_fraction = 1 is outside [0, 1)");
  c = PipelineConfig{};
  c.steps.turn_fill_ratio = 0.5;
  EXPECT_EQ(errorOf(c), "steps.turn_fill_ratio = 0.5 is outside [1, 5) (or 0 = off)");
  c = PipelineConfig{};
  c.steps.turn_fill_ratio = 0.0;  // off
  EXPECT_EQ(errorOf(c), "");
  c = PipelineConfig{};
  c.steps.turn_fill_max_ratio = 1.5;  // not above turn_fill_ratio 1.75
  EXPECT_EQ(errorOf(c), "steps.turn_fill_max_ratio = 1.5 is outside (1.75, 5]");
  c = PipelineConfig{};
  c.steps.turn_steady_ratio = 0.9;
  EXPECT_EQ(errorOf(c), "steps.turn_steady_ratio = 0.9 is outside [1, 3]");
  c = PipelineConfig{};
  c.steps.turn_min_rate = 0.0;
  EXPECT_EQ(errorOf(c), "steps.turn_min_rate = 0 is outside (0, 10]");
  c = PipelineConfig{};
  c.steps.stop_slow_fraction = 0.2;
  EXPECT_EQ(errorOf(c), "steps.stop_slow_fraction = 0.2 is outside [0.3, 3] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.stop_slow_fraction = 0.0;  // off
  EXPECT_EQ(errorOf(c), "");
  c = PipelineConfig{};
  c.steps.stop_trough_fraction = -0.5;
  EXPECT_EQ(errorOf(c), "steps.stop_trough_fraction = -0.5 is outside (0, 3] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.stop_trough_fraction = 0.0;  // off
  EXPECT_EQ(errorOf(c), "");
  c = PipelineConfig{};
  c.steps.stop_sway_fraction = 3.5;
  EXPECT_EQ(errorOf(c), "steps.stop_sway_fraction = 3.5 is outside (0, 3] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.stop_sway_fraction = -0.1;
  EXPECT_EQ(errorOf(c), "steps.stop_sway_fraction = -0.1 is outside (0, 3] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.stop_sway_fraction = 0.0;  // off
  EXPECT_EQ(errorOf(c), "");
  c = PipelineConfig{};
  c.steps.rest_activity_fraction = 1.5;
  EXPECT_EQ(errorOf(c), "steps.rest_activity_fraction = 1.5 is outside (0, 1] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.rest_activity_fraction = -0.05;
  EXPECT_EQ(errorOf(c), "steps.rest_activity_fraction = -0.05 is outside (0, 1] (or 0 = off)");
  c = PipelineConfig{};
  c.steps.rest_activity_fraction = 0.0;  // off
  EXPECT_EQ(errorOf(c), "");
}

TEST(ConfigValidation, EnumNamesAreChecked) {
  EXPECT_EQ(stepMethodFromString("combined"), StepMethod::Combined);
  EXPECT_EQ(std::string(toString(StepMethod::VerticalAcceleration)), "vertical_acceleration");
  try {
    stepMethodFromString("peaks", "~steps/method");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "~steps/method = 'peaks' is not one of: forward_velocity, vertical_acceleration, "
              "combined");
  }
}

TEST(ConfigValidation, PrefixNamesTheRosParameter) {
  AttitudeConfig a;
  a.gravity = 3.0;
  try {
    validate(a, "~attitude/");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "~attitude/gravity = 3 is outside [9.7, 9.9]");
  }
}

TEST(ConfigValidation, PipelinePrefixAndSeparatorNameEveryField) {
  const auto errorWithPrefix = [](const PipelineConfig& c) -> std::string {
    try {
      validate(c, "parameter /n/", "/");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  PipelineConfig c;
  c.heading.mag_gain = 11.0;
  EXPECT_EQ(errorWithPrefix(c), "parameter /n/heading/mag_gain = 11 is outside [0, 10]");
  c = PipelineConfig{};
  c.tilt_sigma = 0.0;
  EXPECT_EQ(errorWithPrefix(c), "parameter /n/tilt_sigma = 0 is outside (0, 1]");
  EXPECT_EQ(errorOf(c), "tilt_sigma = 0 is outside (0, 1]");
}

}  // namespace
}  // namespace pdr_fusion
