#include "pdr_driver/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <utility>

namespace pdr_driver {

namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CommandLine::CommandLine(std::string tool, int argc, const char* const* argv, std::string usage)
    : tool_(std::move(tool)), usage_(std::move(usage)) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0 && a.find(":=") != std::string::npos) continue;  // roslaunch's
    args_.push_back(a);
  }
}

bool CommandLine::next() {
  if (next_ >= args_.size()) return false;
  arg_ = args_[next_++];
  if (arg_ == "--help" || arg_ == "-h") {
    std::cout << usage_;
    std::exit(0);
  }
  return true;
}

std::string CommandLine::value() {
  if (next_ >= args_.size()) fail(arg_ + " needs a value");
  return args_[next_++];
}

double CommandLine::parseNumber(const std::string& text, const std::string& what) const {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    fail(what + ": '" + text + "' is not a number");
  }
  return v;
}

double CommandLine::number() {
  const std::string option = arg_;
  return parseNumber(value(), option);
}

double CommandLine::number(double lo, double hi) {
  const std::string option = arg_;
  const std::string text = value();
  const double v = parseNumber(text, option);
  if (v < lo || v > hi) {
    fail(option + ": " + text + " is outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
  return v;
}

long CommandLine::integer(long lo, long hi) {
  const std::string option = arg_;
  const std::string text = value();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
    fail(option + ": '" + text + "' is not a whole number in [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  }
  return v;
}

std::vector<double> CommandLine::numbers(std::size_t count) {
  const std::string option = arg_;
  const std::string text = value();
  std::vector<double> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    out.push_back(parseNumber(text.substr(begin, comma - begin), option));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (out.size() != count) {
    fail(option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text +
         "'");
  }
  return out;
}

void CommandLine::fail(const std::string& message) const {
  std::cerr << tool_ << ": " << message << " (see --help)\n";
  std::exit(2);
}

void CommandLine::unknown() const {
  fail((isOption() ? "unknown option '" : "unexpected argument '") + arg_ + "'");
}

}  // namespace pdr_driver
