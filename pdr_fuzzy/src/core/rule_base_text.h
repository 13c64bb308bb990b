// Helpers shared by the rule-base readers and writers (private to pdr_fuzzy_core).
#pragma once

#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {

// 12 significant digits: a term parameter written and read back is the same to 1e-12.
inline std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

// validateRuleBase, its complaint rethrown as a RuleBaseError naming the file read.
inline void validateRead(const RuleBase& b, const std::string& source) {
  try {
    validateRuleBase(b);
  } catch (const std::invalid_argument& e) {
    throw RuleBaseError(source + ": " + e.what());
  }
}

}  // namespace pdr_fuzzy
