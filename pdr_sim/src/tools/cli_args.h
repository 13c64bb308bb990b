// Argument errors and numbers for the pdr_sim command-line tools: one-line messages naming the
// tool and the flag, exit status 2 (the suite's convention for bad arguments).
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

namespace pdr_sim {
namespace cli {

[[noreturn]] inline void usageError(const char* tool, const std::string& message) {
  std::cerr << tool << ": " << message << " (see --help)\n";
  std::exit(2);
}

// The whole of `value` as a number, or a usage error naming `flag`.
inline double number(const char* tool, const std::string& flag, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') {
    usageError(tool, flag + " needs a number, got '" + value + "'");
  }
  return v;
}

}  // namespace cli
}  // namespace pdr_sim
