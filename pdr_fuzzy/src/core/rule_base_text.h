// Number formatting shared by the rule-base writers (private to pdr_fuzzy_core).
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace pdr_fuzzy {

// 12 significant digits: a term parameter written and read back is the same to 1e-12.
inline std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

}  // namespace pdr_fuzzy
