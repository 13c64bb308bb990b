// The command-line reader the suite's tools share (pdr_import, pdr_calibrate, pdr_simulate,
// pdr_offline, ...), so that every tool treats its arguments alike: --help / -h print the usage
// and exit 0; a bad argument exits 2 with one line "<tool>: <what> (see --help)" naming the
// option and the value (invisible characters shown: '1.5\r'); numbers are read whole (no "12abc"),
// finite, and within their range; an option that takes a value may be given once unless it is
// declared repeatable (a second --out is refused, not silently taken over the first); roslaunch's
// remappings (__name:=..., __log:=...) are passed over.
//
//   pdr_driver::CommandLine cli("pdr_report", argc, argv, kUsage);
//   cli.repeatable({"--input"});
//   while (cli.next()) {
//     if (cli.is("--out")) out = cli.value();
//     else if (cli.is("--particles")) particles = cli.integer(1, 10000000);
//     else if (!cli.isOption()) inputs.push_back(cli.arg());
//     else cli.unknown();
//   }
#pragma once

#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pdr_driver {

class CommandLine {
 public:
  CommandLine(std::string tool, int argc, const char* const* argv, std::string usage);

  // Options whose value may be given more than once (each value is taken: --image A --image B).
  // Any other option's value is read once; a second one exits 2 naming both.
  void repeatable(std::initializer_list<const char*> options);

  // Moves to the next argument; false after the last. Prints the usage and exits 0 on --help.
  bool next();
  const std::string& arg() const { return arg_; }
  bool is(const char* option) const { return arg_ == option; }
  // "-x" or "--x" (a lone "-" is a positional: standard input by convention).
  bool isOption() const { return arg_.size() > 1 && arg_[0] == '-'; }

  // The current option's value: the next argument, which must exist (and the option not given
  // before, unless repeatable).
  std::string value();
  // The value as a finite number, optionally within [lo, hi].
  double number();
  double number(double lo, double hi);
  // The value as a whole number within [lo, hi].
  long integer(long lo, long hi);
  // The value as comma-separated finite numbers ("X,Y"): exactly `count`, or from min_count to
  // max_count of them (kNoLimit: any number from min_count on).
  static constexpr std::size_t kNoLimit = static_cast<std::size_t>(-1);
  std::vector<double> numbers(std::size_t count) { return numbers(count, count); }
  std::vector<double> numbers(std::size_t min_count, std::size_t max_count);

  // `text` (a part of a value, e.g. the distance of FILE:DISTANCE) as a finite number, else
  // fail() naming `what`.
  double toNumber(const std::string& text, const std::string& what) const;

  // fail() when the file an output is written to (`what`: "OUTPUT.bag", "--out") is one of
  // `inputs` (the same file by any path; an input not given is ""): writing it would destroy the
  // input that was read ("OUTPUT.bag 'a.csv' would overwrite the input 'a.csv'").
  void refuseOverwriting(const std::string& what, const std::string& output,
                         const std::vector<std::string>& inputs) const;

  // An output a tool writes: what its messages call it ("--truth", "OUTPUT.bag") and the path
  // ("" when not given).
  struct Output {
    std::string what, path;
  };
  // fail() when two of `outputs` name one file (by any path, whether it exists yet or not): the
  // one written last would replace the other ("--out 'a.bag' and --truth './a.bag' are one
  // file").
  void refuseSameFile(const std::vector<Output>& outputs) const;

  const std::string& tool() const { return tool_; }
  // "<tool>: <message> (see --help)" on stderr, exit status 2.
  [[noreturn]] void fail(const std::string& message) const;
  // fail() for an argument the tool does not know.
  [[noreturn]] void unknown() const;

 private:
  std::string tool_, usage_;
  std::vector<std::string> args_;
  std::size_t next_ = 0;
  std::string arg_;
  std::set<std::string> repeatable_;
  std::map<std::string, std::string> given_;  // option -> its value, for the "given twice" error
};

}  // namespace pdr_driver
