// The numeric fields of a core's configuration with their allowed ranges, one table that both the
// core's validate() and its node (pdr_localization/ros/field_range_params.h, with pdr_driver's
// paramInRange) read, so that the two cannot disagree. ROS-free.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace pdr_localization {

template <typename Config>
struct FieldRange {
  const char* name;   // the field, in validate()'s message
  const char* param;  // the node's private parameter
  double Config::*field;
  double lo, hi;
  bool lo_open, hi_open;
};

// "" when every field is finite and in its range, else the first that is not: "NAME = V is
// outside (LO, HI]".
template <typename Config>
std::string firstFieldOutOfRange(const Config& c, const std::vector<FieldRange<Config>>& ranges) {
  for (const FieldRange<Config>& r : ranges) {
    const double v = c.*r.field;
    const bool ok = std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) &&
                    (r.hi_open ? v < r.hi : v <= r.hi);
    if (!ok) {
      std::ostringstream e;
      e << r.name << " = " << v << " is outside " << (r.lo_open ? '(' : '[') << r.lo << ", " << r.hi
        << (r.hi_open ? ')' : ']');
      return e.str();
    }
  }
  return "";
}

}  // namespace pdr_localization
