// Fault injection: corrupted rule-base files give a RuleBaseError or a valid base, never a crash
// or another exception type.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base_io.h"

using namespace pdr_fuzzy;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string mutate(std::string s, std::mt19937* rng) {
  static const std::string alphabet = " \n\t:-[]{},.#'\"0123456789eE+abcxyzTriangle?&*!|>";
  std::uniform_int_distribution<int> kind(0, 4);
  const int edits = 1 + (*rng)() % 4;
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const size_t pos = (*rng)() % s.size();
    switch (kind(*rng)) {
      case 0:
        s[pos] = alphabet[(*rng)() % alphabet.size()];
        break;
      case 1:
        s.erase(pos, 1 + (*rng)() % 8);
        break;
      case 2:
        s.insert(pos, 1, alphabet[(*rng)() % alphabet.size()]);
        break;
      case 3: {  // duplicate a line
        const size_t a = s.rfind('\n', pos), b = s.find('\n', pos);
        if (a != std::string::npos && b != std::string::npos) s.insert(b, s.substr(a, b - a));
        break;
      }
      default:
        s.resize(pos);  // truncated file
    }
  }
  return s;
}

void fuzzParser(const std::string& original, bool fll, unsigned seed) {
  std::mt19937 rng(seed);
  int errors = 0, valid = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::string text = mutate(original, &rng);
    try {
      RuleBase b = fll ? parseRuleBaseFll(text, "m.fll") : parseRuleBaseYaml(text, "m.yaml");
      try {
        MamdaniEngine e(b);
        const FuzzyOutput o = e.evaluate(1.8, 0.9);
        EXPECT_TRUE(o.fired);
        ++valid;
      } catch (const std::invalid_argument&) {
        ++errors;  // e.g. a coverage hole made by the mutation
      }
    } catch (const RuleBaseError& err) {
      ++errors;
      EXPECT_EQ(std::string(err.what()).rfind(fll ? "m.fll" : "m.yaml", 0), 0u) << err.what();
    } catch (const std::exception& other) {
      ADD_FAILURE() << "unexpected exception type: " << other.what() << "\n--- input:\n" << text;
    }
  }
  std::printf("[ FIGURE ] %s mutations: %d rejected with an error, %d still valid\n",
              fll ? "FLL" : "YAML", errors, valid);
  EXPECT_GT(errors, 0);
}

}  // namespace

TEST(RuleBaseCorruption, YamlMutations) {
  fuzzParser(readFile(std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.yaml"), false, 1);
}

TEST(RuleBaseCorruption, FllMutations) {
  fuzzParser(readFile(std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.fll"), true, 2);
}
