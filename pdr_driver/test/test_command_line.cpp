// The shared command-line reader: values, numbers within ranges, positionals, and the exit status
// and one-line message of every kind of bad argument.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"

namespace {

using pdr_driver::CommandLine;

// A CommandLine over `args` (argv[0] is the tool).
struct Args {
  explicit Args(std::vector<std::string> a) : strings(std::move(a)) {
    pointers.push_back("tool");
    for (const std::string& s : strings) pointers.push_back(s.c_str());
  }
  CommandLine cli() const {
    return CommandLine("pdr_test", static_cast<int>(pointers.size()), pointers.data(), "usage\n");
  }
  std::vector<std::string> strings;
  std::vector<const char*> pointers;
};

TEST(CommandLine, ReadsOptionsFlagsAndPositionalsInOrder) {
  const Args a({"in.bag", "--out", "x.csv", "--quiet", "--rate", "2.5", "--n", "-3", "-",
                "--origin", "1.5,-2", "__name:=node", "__log:=/tmp/l.log"});
  CommandLine cli = a.cli();
  std::vector<std::string> positionals;
  std::string out;
  bool quiet = false;
  double rate = 0.0;
  long n = 0;
  std::vector<double> origin;
  while (cli.next()) {
    if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--quiet")) {
      quiet = true;
    } else if (cli.is("--rate")) {
      rate = cli.number(0.0, 10.0);
    } else if (cli.is("--n")) {
      n = cli.integer(-5, 5);
    } else if (cli.is("--origin")) {
      origin = cli.numbers(2);
    } else if (!cli.isOption()) {
      positionals.push_back(cli.arg());
    } else {
      cli.unknown();
    }
  }
  EXPECT_EQ(positionals, (std::vector<std::string>{"in.bag", "-"}));  // remappings passed over
  EXPECT_EQ(out, "x.csv");
  EXPECT_TRUE(quiet);
  EXPECT_EQ(rate, 2.5);
  EXPECT_EQ(n, -3);
  EXPECT_EQ(origin, (std::vector<double>{1.5, -2.0}));
}

// Runs `read` on a fresh reader over `args` advanced to the first argument.
template <typename F>
void readFirst(const std::vector<std::string>& args, F read) {
  const Args a(args);
  CommandLine cli = a.cli();
  cli.next();
  read(cli);
  std::exit(0);
}

TEST(CommandLineDeathTest, BadArgumentsExitTwoWithAMessageNamingOptionAndValue) {
  using testing::ExitedWithCode;
  EXPECT_EXIT(readFirst({"--out"}, [](CommandLine& c) { c.value(); }), ExitedWithCode(2),
              "^pdr_test: --out needs a value \\(see --help\\)\n$");
  EXPECT_EXIT(readFirst({"--rate", "12abc"}, [](CommandLine& c) { c.number(); }), ExitedWithCode(2),
              "--rate: '12abc' is not a number");
  EXPECT_EXIT(readFirst({"--rate", "nan"}, [](CommandLine& c) { c.number(); }), ExitedWithCode(2),
              "--rate: 'nan' is not a number");
  EXPECT_EXIT(readFirst({"--rate", "1e999"}, [](CommandLine& c) { c.number(); }), ExitedWithCode(2),
              "--rate: '1e999' is not a number");
  EXPECT_EXIT(readFirst({"--rate", "10.5"}, [](CommandLine& c) { c.number(0.0, 10.0); }),
              ExitedWithCode(2), "--rate: '10.5' is outside \\[0, 10\\]");
  EXPECT_EXIT(readFirst({"--rate", "1.5\r"}, [](CommandLine& c) { c.number(); }), ExitedWithCode(2),
              "--rate: '1.5\\\\r' is not a number");
  EXPECT_EXIT(readFirst({"--rate", "1\x01"}, [](CommandLine& c) { c.number(); }), ExitedWithCode(2),
              "--rate: '1\\\\x01' is not a number");
  EXPECT_EXIT(readFirst({"--n", "2.0"}, [](CommandLine& c) { c.integer(0, 9); }), ExitedWithCode(2),
              "--n: '2.0' is not a whole number in \\[0, 9\\]");
  EXPECT_EXIT(readFirst({"--n", "-1"}, [](CommandLine& c) { c.integer(0, 9); }), ExitedWithCode(2),
              "--n: '-1' is not a whole number in \\[0, 9\\]");
  EXPECT_EXIT(readFirst({"--origin", "1,2,3"}, [](CommandLine& c) { c.numbers(2); }),
              ExitedWithCode(2), "--origin: expected 2 comma-separated numbers, got '1,2,3'");
  EXPECT_EXIT(readFirst({"--pose", "1"}, [](CommandLine& c) { c.numbers(2, 3); }),
              ExitedWithCode(2), "--pose: expected 2 to 3 comma-separated numbers, got '1'");
  EXPECT_EXIT(readFirst({"--origin", "1,"}, [](CommandLine& c) { c.numbers(2); }),
              ExitedWithCode(2), "--origin: '' is not a number");
  EXPECT_EXIT(readFirst({"--bogus"}, [](CommandLine& c) { c.unknown(); }), ExitedWithCode(2),
              "pdr_test: unknown option '--bogus'");
  EXPECT_EXIT(readFirst({"extra"}, [](CommandLine& c) { c.unknown(); }), ExitedWithCode(2),
              "pdr_test: unexpected argument 'extra'");
}

// Reads every argument as the tools do: --out and --rate once, --image as often as given.
void readAll(const std::vector<std::string>& args) {
  const Args a(args);
  CommandLine cli = a.cli();
  cli.repeatable({"--image"});
  while (cli.next()) {
    if (cli.is("--rate")) {
      cli.number();
    } else if (cli.isOption()) {
      cli.value();
    }
  }
  std::exit(0);
}

TEST(CommandLineDeathTest, AnOptionGivenTwiceExitsTwoNamingBothValues) {
  using testing::ExitedWithCode;
  EXPECT_EXIT(readAll({"--out", "a", "--rate", "2", "--out", "b"}), ExitedWithCode(2),
              "^pdr_test: --out is given twice \\('a', then 'b'\\) \\(see --help\\)\n$");
  EXPECT_EXIT(readAll({"--rate", "1", "--rate", "1"}), ExitedWithCode(2),
              "--rate is given twice \\('1', then '1'\\)");
  // A repeatable option, and two different options, are fine.
  EXPECT_EXIT(readAll({"--image", "a.png", "--image", "b.png", "--out", "x", "--rate", "1"}),
              ExitedWithCode(0), "");
}

// Two outputs naming one file (by another path, before either exists, or a link to one that does)
// exit 2 naming both; distinct ones and outputs not given ("") pass.
TEST(CommandLineDeathTest, TwoOutputsNamingOneFileExitTwoNamingBoth) {
  using testing::ExitedWithCode;
  char folder[] = "/tmp/pdr_command_lineXXXXXX";
  const std::string dir = mkdtemp(folder);
  const auto refuse = [](std::vector<CommandLine::Output> outputs) {
    readFirst({}, [&](CommandLine& c) { c.refuseSameFile(outputs); });
  };
  const std::string bag = dir + "/a.bag";
  EXPECT_EXIT(refuse({{"--out", bag}, {"--truth", dir + "/./a.bag"}}), ExitedWithCode(2),
              "^pdr_test: --out '" + bag + "' and --truth '" + dir +
                  "/./a.bag' are one file \\(see --help\\)\n$");
  EXPECT_EXIT(refuse({{"OUTPUT.bag", bag}, {"--plot", dir + "/b.png"}, {"--waypoints-out", bag}}),
              ExitedWithCode(2), "OUTPUT.bag '" + bag + "' and --waypoints-out '" + bag + "'");
  std::ofstream(bag) << "x";
  ASSERT_EQ(symlink(bag.c_str(), (dir + "/link.bag").c_str()), 0);
  EXPECT_EXIT(refuse({{"--out", dir + "/link.bag"}, {"--truth", bag}}), ExitedWithCode(2),
              "are one file");
  EXPECT_EXIT(refuse({{"--out", bag}, {"--truth", dir + "/b.csv"}, {"--plot", ""}, {"--x", ""}}),
              ExitedWithCode(0), "");
  // Relative to the working folder, neither there yet: `./pdr import trace.txt a.bag
  // --waypoints-out ./a.bag` (the waypoints were written, then the bag over them).
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_EXIT(refuse({{"OUTPUT.bag", "new.bag"}, {"--waypoints-out", "./new.bag"}}),
              ExitedWithCode(2),
              "OUTPUT.bag 'new.bag' and --waypoints-out './new.bag' are one file");
  EXPECT_EXIT(refuse({{"--out", "sub/../new.bag"}, {"--truth", "new.bag"}}), ExitedWithCode(2),
              "are one file");
  EXPECT_EXIT(refuse({{"--out", "new.bag"}, {"--truth", "./new.csv"}}), ExitedWithCode(0), "");
  std::filesystem::current_path(before);
  std::filesystem::remove_all(dir);
}

TEST(CommandLineDeathTest, HelpPrintsTheUsageAndExitsZero) {
  EXPECT_EXIT(readFirst({"--help"}, [](CommandLine&) { std::exit(1); }), testing::ExitedWithCode(0),
              "");
}

}  // namespace
