// Loading and saving rule-base files by their extension (.yaml / .yml or .fll), with the
// engine's coverage check at load.
#include "pdr_fuzzy/rule_base_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pdr_fuzzy/mamdani_engine.h"

namespace pdr_fuzzy {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RuleBase loadRuleBase(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RuleBaseError(path + ": cannot open the rule-base file");
  std::error_code ec;  // a folder opens as an empty stream, which would read as an empty base
  if (std::filesystem::is_directory(path, ec))
    throw RuleBaseError(path + ": is a folder, not a rule-base file");
  std::stringstream ss;
  ss << in.rdbuf();
  RuleBase b;
  if (endsWith(path, ".fll")) {
    b = parseRuleBaseFll(ss.str(), path);
  } else if (endsWith(path, ".yaml") || endsWith(path, ".yml")) {
    b = parseRuleBaseYaml(ss.str(), path);
  } else {
    throw RuleBaseError(path + ": unknown rule-base file type (expected .yaml, .yml or .fll)");
  }
  try {
    MamdaniEngine check(b);
  } catch (const std::invalid_argument& e) {
    throw RuleBaseError(path + ": " + e.what());
  }
  return b;
}

void saveRuleBase(const RuleBase& base, const std::string& path) {
  const std::string text = endsWith(path, ".fll") ? toFll(base) : toYaml(base);
  std::ofstream out(path);
  if (!out) throw RuleBaseError(path + ": cannot write the rule-base file");
  out << text;
  out.close();  // flushes: a full disk shows here
  if (!out) throw RuleBaseError(path + ": write failed");
}

}  // namespace pdr_fuzzy
