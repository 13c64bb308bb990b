// libFuzzer target for the rule-base readers: any input must give a RuleBaseError or a base the
// engine accepts or rejects with std::invalid_argument; nothing else may escape, nothing may crash.
// The first byte picks the reader (even: YAML, odd: FLL).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool fll = data[0] & 1u;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    pdr_fuzzy::RuleBase b = fll ? pdr_fuzzy::parseRuleBaseFll(text, "fuzz.fll")
                                : pdr_fuzzy::parseRuleBaseYaml(text, "fuzz.yaml");
    pdr_fuzzy::MamdaniEngine e(b);
    const auto& f = e.ruleBase().frequency;
    const auto& s = e.ruleBase().strength;
    for (int i = 0; i <= 4; ++i) {
      const pdr_fuzzy::FuzzyOutput o =
          e.evaluate(f.min + (f.max - f.min) * i / 4.0, s.min + (s.max - s.min) * i / 4.0);
      if (!o.fired) __builtin_trap();  // the load check promised coverage
    }
  } catch (const pdr_fuzzy::RuleBaseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
