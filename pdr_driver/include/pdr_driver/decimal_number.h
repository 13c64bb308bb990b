// The number syntax of the suite's text readers (CSV recordings, step and waypoint CSVs, the
// live CSV stream): a decimal number as writers print it,
//   [+-] digits [. digits] [(e|E) [+-] digits]   or   [+-] . digits [(e|E) [+-] digits],
// and nothing else. std::strtod takes more: "1." (no digit after the point: what a file cut
// right after the point leaves of "1.5"), hexadecimal ("0x1p3"), "inf" and "nan", leading
// white space; those are refused here. A number cut inside its digits ("0.12" of "0.123456")
// is well formed and cannot be told from a complete one. ROS-free.
#pragma once

#include <string>

namespace pdr_driver {

// Whether `text` (all of it) is a decimal number in the syntax above. Syntax only: range and
// finiteness are the caller's (std::strtod's) to check.
bool isDecimalNumber(const std::string& text);

// `v` as std::ostream prints it by default (6 significant digits: 100, 0.2, 1e-07): how the
// suite's messages quote a parameter or option value.
std::string formatNumber(double v);

}  // namespace pdr_driver
