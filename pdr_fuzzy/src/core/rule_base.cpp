#include "pdr_fuzzy/rule_base.h"

#include <cmath>
#include <set>

namespace pdr_fuzzy {

int Variable::findTerm(const std::string& term_name) const {
  for (size_t i = 0; i < terms.size(); ++i) {
    if (terms[i].name == term_name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

void validateVariable(const Variable& v, const char* role) {
  const std::string where = std::string(role) + " '" + v.name + "'";
  if (v.name.empty()) throw std::invalid_argument(std::string(role) + ": name is empty");
  if (!std::isfinite(v.min) || !std::isfinite(v.max) || !(v.min < v.max)) {
    throw std::invalid_argument(where + ": range must be finite with min < max, got [" +
                                std::to_string(v.min) + ", " + std::to_string(v.max) + "]");
  }
  if (v.terms.empty()) throw std::invalid_argument(where + ": has no terms");
  if (v.terms.size() > 64) throw std::invalid_argument(where + ": more than 64 terms");
  std::set<std::string> names;
  for (const Term& t : v.terms) {
    if (t.name.empty()) throw std::invalid_argument(where + ": a term has an empty name");
    if (!names.insert(t.name).second) {
      throw std::invalid_argument(where + ": term '" + t.name + "' is defined twice");
    }
    try {
      t.mf.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": term '" + t.name + "': " + e.what());
    }
  }
}

}  // namespace

void validateRuleBase(const RuleBase& base) {
  validateVariable(base.frequency, "input frequency");
  validateVariable(base.strength, "input strength");
  validateVariable(base.length, "output length");
  if (base.rules.size() != base.frequency.terms.size()) {
    throw std::invalid_argument("rules: " + std::to_string(base.rules.size()) + " rows for " +
                                std::to_string(base.frequency.terms.size()) + " frequency terms");
  }
  for (size_t i = 0; i < base.rules.size(); ++i) {
    const std::string row = "rules: row '" + base.frequency.terms[i].name + "'";
    if (base.rules[i].size() != base.strength.terms.size()) {
      throw std::invalid_argument(row + " has " + std::to_string(base.rules[i].size()) +
                                  " cells for " + std::to_string(base.strength.terms.size()) +
                                  " strength terms");
    }
    for (int cell : base.rules[i]) {
      if (cell != RuleBase::kNoRule &&
          (cell < 0 || cell >= static_cast<int>(base.length.terms.size()))) {
        throw std::invalid_argument(row + ": output term index " + std::to_string(cell) +
                                    " out of range");
      }
    }
  }
  if (base.centroid_resolution < 10 || base.centroid_resolution > 1000000) {
    throw std::invalid_argument("centroid resolution " + std::to_string(base.centroid_resolution) +
                                " outside [10, 1000000]");
  }
  if (!std::isfinite(base.model_std) || base.model_std < 0.0) {
    throw std::invalid_argument("model_std must be finite and >= 0");
  }
  if (!std::isfinite(base.reference_height) || base.reference_height < 0.0) {
    throw std::invalid_argument("reference_height must be finite and >= 0 (0 = unknown)");
  }
}

void scaleOutput(RuleBase* base, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("output scale factor must be finite and > 0");
  }
  base->length.min *= factor;
  base->length.max *= factor;
  for (Term& t : base->length.terms) {
    auto& p = t.mf.mutableParameters();
    for (int i = 0; i < t.mf.parameterCount(); ++i) p[i] *= factor;
  }
  base->model_std *= factor;
}

void scaleInput(Variable* input, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("input scale factor must be finite and > 0");
  }
  input->min *= factor;
  input->max *= factor;
  for (Term& t : input->terms) {
    auto& p = t.mf.mutableParameters();
    for (int i = 0; i < t.mf.parameterCount(); ++i) p[i] *= factor;
  }
}

void scaleForHeight(RuleBase* base, double height) {
  if (!(base->reference_height > 0.0)) {
    throw std::invalid_argument("rule base '" + base->name +
                                "' has no reference_height to scale from");
  }
  if (!(height > 0.0) || !std::isfinite(height)) {
    throw std::invalid_argument("walker height must be finite and > 0 m");
  }
  const double r = height / base->reference_height;
  scaleOutput(base, r);
  scaleInput(&base->frequency, 1.0 / std::sqrt(r));
  scaleInput(&base->strength, std::sqrt(r));
  base->reference_height = height;
}

}  // namespace pdr_fuzzy
