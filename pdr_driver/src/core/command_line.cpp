#include "pdr_driver/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <utility>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"

namespace pdr_driver {

namespace {

// A value as typed between quotes, with invisible characters shown (the '\r' of a value cut
// from a CRLF file, a tab).
std::string quotedValue(const std::string& v) { return "'" + printable(v) + "'"; }

// Whether paths `a` and `b` name one file: the same file when both exist (a hard link, a
// symlink), else the same path once made absolute with ".", ".." and symlinks resolved.
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  // Absolute first: weakly_canonical leaves a relative path whose first part is not there yet
  // relative ("a.bag"), while "./a.bag" resolves through "." to an absolute one.
  std::error_code ea, eb;
  const std::filesystem::path ca =
      std::filesystem::weakly_canonical(std::filesystem::absolute(a, ea), ea);
  const std::filesystem::path cb =
      std::filesystem::weakly_canonical(std::filesystem::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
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

void CommandLine::repeatable(std::initializer_list<const char*> options) {
  for (const char* o : options) repeatable_.insert(o);
}

std::string CommandLine::value() {
  if (next_ >= args_.size()) fail(arg_ + " needs a value");
  const std::string& v = args_[next_++];
  if (isOption() && !repeatable_.count(arg_)) {
    const auto earlier = given_.find(arg_);
    if (earlier != given_.end()) {
      fail(arg_ + " is given twice (" + quotedValue(earlier->second) + ", then " + quotedValue(v) +
           ")");
    }
    given_[arg_] = v;
  }
  return v;
}

double CommandLine::toNumber(const std::string& text, const std::string& what) const {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    fail(what + ": " + quotedValue(text) + " is not a number");
  }
  return v;
}

double CommandLine::number() {
  const std::string option = arg_;
  return toNumber(value(), option);
}

double CommandLine::number(double lo, double hi) {
  const std::string option = arg_;
  const std::string text = value();
  const double v = toNumber(text, option);
  if (v < lo || v > hi) {
    fail(option + ": " + quotedValue(text) + " is outside [" + formatNumber(lo) + ", " +
         formatNumber(hi) + "]");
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
    fail(option + ": " + quotedValue(text) + " is not a whole number in [" + std::to_string(lo) +
         ", " + std::to_string(hi) + "]");
  }
  return v;
}

std::vector<double> CommandLine::numbers(std::size_t min_count, std::size_t max_count) {
  const std::string option = arg_;
  const std::string text = value();
  std::vector<double> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    out.push_back(toNumber(text.substr(begin, comma - begin), option));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (out.size() < min_count || out.size() > max_count) {
    std::string expected = std::to_string(min_count);
    if (max_count == kNoLimit) {
      expected += " or more";
    } else if (max_count != min_count) {
      expected += " to " + std::to_string(max_count);
    }
    fail(option + ": expected " + expected + " comma-separated numbers, got " + quotedValue(text));
  }
  return out;
}

void CommandLine::refuseOverwriting(const std::string& what, const std::string& output,
                                    const std::vector<std::string>& inputs) const {
  for (const std::string& input : inputs) {
    std::error_code ec;  // an output not there yet, or an input not given: not the same file
    if (!input.empty() && std::filesystem::equivalent(output, input, ec)) {
      fail(what + " " + quotedValue(output) + " would overwrite the input " + quotedValue(input));
    }
  }
}

void CommandLine::refuseSameFile(const std::vector<Output>& outputs) const {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t k = i + 1; k < outputs.size(); ++k) {
      const Output &a = outputs[i], &b = outputs[k];
      if (!a.path.empty() && !b.path.empty() && sameFile(a.path, b.path)) {
        fail(a.what + " " + quotedValue(a.path) + " and " + b.what + " " + quotedValue(b.path) +
             " are one file");
      }
    }
  }
}

void CommandLine::fail(const std::string& message) const {
  std::cerr << tool_ << ": " << message << " (see --help)\n";
  std::exit(2);
}

void CommandLine::unknown() const {
  fail((isOption() ? "unknown option " : "unexpected argument ") + quotedValue(arg_));
}

}  // namespace pdr_driver
