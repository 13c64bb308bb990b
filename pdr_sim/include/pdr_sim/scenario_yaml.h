// Scenario files (pdr_sim/scenarios/*.yaml): reading and name lookup. ROS-free. The format is
// documented in pdr_sim/README.md; every key is checked, an unknown key is an error.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_sim/scenario.h"

namespace pdr_sim {

// A problem in a scenario file: the message names the file, line and field.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a scenario file (and validates it).
Scenario loadScenarioFile(const std::string& path);
// `name_or_path`: a file path (contains '/' or ends in .yaml) or the name of a shipped scenario.
Scenario loadScenario(const std::string& name_or_path);
// The directory of the shipped scenarios and their names.
std::string scenarioDirectory();
std::vector<std::string> shippedScenarios();

}  // namespace pdr_sim
