// Validation of the fusion components' Config structs, all in one place (config_validation.cpp).
// An invalid value throws ConfigError whose message names the parameter, its value and the allowed
// range, e.g. "attitude.crossover_hz = -1 is outside (0, 10]". ROS-free.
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
struct ForwardAxisConfig;
struct RunningHardIronConfig;
struct PipelineConfig;

// Each throws ConfigError on the first invalid field; `prefix` is prepended to the field names
// (the nodes pass their parameter namespace so the message names the ROS parameter).
void validate(const AttitudeConfig& c, const std::string& prefix = "attitude.");
void validate(const HeadingConfig& c, const std::string& prefix = "heading.");
void validate(const MovingDetectorConfig& c, const std::string& prefix = "moving.");
void validate(const StepDetectorConfig& c, const std::string& prefix = "steps.");
void validate(const ForwardAxisConfig& c, const std::string& prefix = "forward_estimate.");
void validate(const RunningHardIronConfig& c, const std::string& prefix = "hard_iron.");
// The whole pipeline: the components' fields as prefix + "attitude" + separator + field (and
// heading, moving, steps), the pipeline's own as prefix + field; the nodes pass
// ("parameter /node/", "/"), giving "parameter /node/attitude/gravity = 3 is outside [9.7, 9.9]".
void validate(const PipelineConfig& c, const std::string& prefix = "",
              const std::string& separator = ".");

}  // namespace pdr_fusion
