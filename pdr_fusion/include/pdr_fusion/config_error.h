// Validation of the fusion components' Config structs, all in one place (config_validation.cpp).
// An invalid value throws ConfigError whose message names the parameter, its value and the allowed
// range, e.g. "attitude.crossover_hz = -1 is out of range (0, 10]". ROS-free.
#pragma once

#include <stdexcept>
#include <string>

namespace pdr_fusion {

class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

struct AttitudeConfig;
struct HeadingConfig;
struct MovingDetectorConfig;
struct StepDetectorConfig;
struct PipelineConfig;

// Each throws ConfigError on the first invalid field; `prefix` is prepended to the field names
// (the nodes pass their parameter namespace so the message names the ROS parameter).
void validate(const AttitudeConfig& c, const std::string& prefix = "attitude.");
void validate(const HeadingConfig& c, const std::string& prefix = "heading.");
void validate(const MovingDetectorConfig& c, const std::string& prefix = "moving.");
void validate(const StepDetectorConfig& c, const std::string& prefix = "steps.");
void validate(const PipelineConfig& c);

}  // namespace pdr_fusion
