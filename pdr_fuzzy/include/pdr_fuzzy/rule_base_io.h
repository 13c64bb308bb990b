// Rule-base files: the suite's YAML format (see README.md, "Rule-base files") and the fuzzylite
// language (FLL) for Mamdani bases of the same shape (two inputs, one output, and-rules).
// Every error is a RuleBaseError whose message names the file, the line and the field.
#pragma once

#include <string>

#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {

// Reads a .yaml/.yml or .fll file (chosen by extension), validates it and checks that it covers
// its input space (the MamdaniEngine load check).
RuleBase loadRuleBase(const std::string& path);

// Parsers of a file's text; `source` names the file in error messages. They validate the
// structure but do not run the coverage check.
RuleBase parseRuleBaseYaml(const std::string& text, const std::string& source);
RuleBase parseRuleBaseFll(const std::string& text, const std::string& source);

// Writers. toFll writes `Centroid <centroid_resolution>` and requires identifier names.
std::string toYaml(const RuleBase& base);
std::string toFll(const RuleBase& base);

// Writes toYaml or toFll by the extension of `path`; throws RuleBaseError on I/O failure.
void saveRuleBase(const RuleBase& base, const std::string& path);

}  // namespace pdr_fuzzy
