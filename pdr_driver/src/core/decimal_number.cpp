#include "pdr_driver/decimal_number.h"

#include <sstream>

namespace pdr_driver {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Advances i over digits; returns how many.
std::size_t digits(const std::string& s, std::size_t& i) {
  const std::size_t from = i;
  while (i < s.size() && isDigit(s[i])) ++i;
  return i - from;
}

}  // namespace

bool isDecimalNumber(const std::string& s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t whole = digits(s, i);
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (digits(s, i) == 0) return false;  // "1." or "."
  } else if (whole == 0) {
    return false;  // "", "-", "e5"
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits(s, i) == 0) return false;  // "1e", "1e-"
  }
  return i == s.size();
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace pdr_driver
