// The fuzzylite language (FLL) for Mamdani bases of the suite's shape: reader and writer.
#include <cctype>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "pdr_fuzzy/rule_base_io.h"
#include "rule_base_text.h"

namespace pdr_fuzzy {
namespace {

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  std::string x;
  while (in >> x) w.push_back(x);
  return w;
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool isIdentifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  }
  return true;
}

class FllReader {
 public:
  explicit FllReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw RuleBaseError(source_ + ":" + std::to_string(line) + ": " + field + ": " + what);
  }

  double number(int line, const std::string& field, const std::string& w) const {
    try {
      size_t used = 0;
      const double v = std::stod(w, &used);
      if (used != w.size()) throw std::invalid_argument(w);
      if (!std::isfinite(v)) fail(line, field, "must be finite (got '" + w + "')");
      return v;
    } catch (const std::logic_error&) {
      fail(line, field, "expected a number, got '" + w + "'");
    }
  }

  struct ParsedVariable {
    Variable v;
    int line = 0;
  };

  RuleBase read(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int line = 0;
    enum class Section { kNone, kEngine, kInput, kOutput, kRules } section = Section::kNone;
    std::vector<ParsedVariable> inputs;
    std::vector<ParsedVariable> outputs;
    struct RuleLine {
      int line;
      std::string text;
    };
    std::vector<RuleLine> rule_lines;
    RuleBase b;
    bool have_rule_block = false;
    while (std::getline(in, raw)) {
      ++line;
      const size_t hash = raw.find('#');
      if (hash != std::string::npos) raw.erase(hash);
      const size_t colon = raw.find(':');
      if (splitWords(raw).empty()) continue;
      if (colon == std::string::npos) fail(line, "line", "expected 'key: value'");
      std::string key = raw.substr(0, colon);
      key.erase(0, key.find_first_not_of(" \t"));
      key.erase(key.find_last_not_of(" \t") + 1);
      const std::string value = raw.substr(colon + 1);
      const std::vector<std::string> w = splitWords(value);
      const std::string field = key;
      if (key == "Engine") {
        section = Section::kEngine;
        b.name = w.empty() ? "unnamed" : value.substr(value.find_first_not_of(" \t"));
        b.name.erase(b.name.find_last_not_of(" \t\r") + 1);
      } else if (key == "InputVariable" || key == "OutputVariable") {
        if (w.size() != 1 || !isIdentifier(w[0])) fail(line, key, "expected one variable name");
        ParsedVariable pv;
        pv.v.name = w[0];
        pv.line = line;
        if (key == "InputVariable") {
          section = Section::kInput;
          inputs.push_back(pv);
        } else {
          section = Section::kOutput;
          outputs.push_back(pv);
        }
      } else if (key == "RuleBlock") {
        if (have_rule_block) fail(line, key, "only one rule block is supported");
        have_rule_block = true;
        section = Section::kRules;
      } else if (key == "description") {
        if (section == Section::kEngine)
          b.description = value.substr(std::min(value.size(), size_t{1}));
      } else if (section == Section::kInput || section == Section::kOutput) {
        Variable& v = section == Section::kInput ? inputs.back().v : outputs.back().v;
        const std::string vf = v.name + "." + key;
        if (key == "enabled") {
          if (w.size() != 1 || w[0] != "true")
            fail(line, vf, "disabled variables are not supported");
        } else if (key == "range") {
          if (w.size() != 2) fail(line, vf, "expected 'range: min max'");
          v.min = number(line, vf, w[0]);
          v.max = number(line, vf, w[1]);
          if (!(v.min < v.max)) fail(line, vf, "needs min < max");
        } else if (key == "lock-range" || key == "lock-previous") {
          if (w.size() != 1 || (w[0] != "true" && w[0] != "false"))
            fail(line, vf, "expected true or false");
        } else if (key == "term") {
          v.terms.push_back({w.empty() ? std::string() : w[0], term(line, v, w)});
        } else if (section == Section::kOutput && key == "aggregation") {
          if (w.size() != 1 || w[0] != "Maximum")
            fail(line, vf, "only Maximum is supported (max-min inference)");
        } else if (section == Section::kOutput && key == "defuzzifier") {
          if (w.empty() || w[0] != "Centroid" || w.size() > 2) {
            fail(line, vf, "only 'Centroid [resolution]' is supported");
          }
          if (w.size() == 2) {
            const double r = number(line, vf, w[1]);
            if (r != std::floor(r) || r < 10 || r > 1e6)
              fail(line, vf, "resolution must be an integer in [10, 1000000]");
            b.centroid_resolution = static_cast<int>(r);
          }
        } else if (section == Section::kOutput && key == "default") {
          // The value when no rule fires: never used, the coverage check rules that out.
        } else {
          fail(line, vf, "unknown or unsupported key");
        }
      } else if (section == Section::kRules) {
        const std::string rf = "RuleBlock." + key;
        if (key == "enabled") {
          if (w.size() != 1 || w[0] != "true")
            fail(line, rf, "a disabled rule block is not supported");
        } else if (key == "conjunction" || key == "implication") {
          if (w.size() != 1 || w[0] != "Minimum")
            fail(line, rf, "only Minimum is supported (max-min inference)");
        } else if (key == "disjunction") {
          // Unused: 'or' rules are not supported.
        } else if (key == "activation") {
          if (w.size() != 1 || (w[0] != "General" && w[0] != "none"))
            fail(line, rf, "only General activation is supported");
        } else if (key == "rule") {
          rule_lines.push_back({line, value});
        } else {
          fail(line, rf, "unknown or unsupported key");
        }
      } else if (section == Section::kEngine) {
        fail(line, key, "unknown key in Engine");
      } else {
        fail(line, key, "key outside a section (expected 'Engine:' first)");
      }
    }
    if (inputs.size() != 2)
      fail(line, "InputVariable",
           "expected exactly two input variables (frequency, strength), found " +
               std::to_string(inputs.size()));
    if (outputs.size() != 1)
      fail(
          line, "OutputVariable",
          "expected exactly one output variable (length), found " + std::to_string(outputs.size()));
    for (const auto* pv : {&inputs[0], &inputs[1], &outputs[0]}) {
      if (!(pv->v.min < pv->v.max)) fail(pv->line, pv->v.name + ".range", "missing");
      if (pv->v.terms.empty()) fail(pv->line, pv->v.name + ".term", "no terms");
    }
    if (inputs[0].v.name == inputs[1].v.name)
      fail(inputs[1].line, "InputVariable", "two inputs named '" + inputs[0].v.name + "'");
    b.frequency = inputs[0].v;
    b.strength = inputs[1].v;
    b.length = outputs[0].v;
    if (b.frequency.unit.empty()) b.frequency.unit = "Hz";
    if (b.strength.unit.empty()) b.strength.unit = "m/s";
    if (b.length.unit.empty()) b.length.unit = "m";
    b.rules.assign(b.frequency.terms.size(),
                   std::vector<int>(b.strength.terms.size(), RuleBase::kNoRule));
    if (rule_lines.empty()) fail(line, "RuleBlock.rule", "no rules");
    for (const RuleLine& r : rule_lines) rule(r.line, r.text, &b);
    validateRead(b, source_);
    return b;
  }

 private:
  MembershipFunction term(int line, const Variable& v, const std::vector<std::string>& w) const {
    const std::string f = v.name + ".term";
    if (w.size() < 2) fail(line, f, "expected 'term: NAME Shape parameters...'");
    const std::string& name = w[0];
    if (!isIdentifier(name)) fail(line, f, "bad term name '" + name + "'");
    if (v.findTerm(name) >= 0) fail(line, f, "term '" + name + "' defined twice");
    const std::string tf = v.name + ".term " + name;
    std::vector<double> p;
    for (size_t i = 2; i < w.size(); ++i) p.push_back(number(line, tf, w[i]));
    const std::string& shape = w[1];
    size_t n = 0;
    if (shape == "Triangle")
      n = 3;
    else if (shape == "Trapezoid")
      n = 4;
    else if (shape == "Gaussian")
      n = 2;
    else
      fail(line, tf, "unsupported term shape '" + shape + "' (Triangle, Trapezoid or Gaussian)");
    if (p.size() == n + 1) {
      if (p[n] != 1.0) fail(line, tf, "term heights other than 1 are not supported");
      p.pop_back();
    }
    if (p.size() != n)
      fail(line, tf,
           shape + " takes " + std::to_string(n) + " parameters, got " + std::to_string(p.size()));
    MembershipFunction mf = shape == "Triangle" ? MembershipFunction::triangle(p[0], p[1], p[2])
                            : shape == "Trapezoid"
                                ? MembershipFunction::trapezoid(p[0], p[1], p[2], p[3])
                                : MembershipFunction::gaussian(p[0], p[1]);
    try {
      mf.validate();
    } catch (const std::invalid_argument& e) {
      fail(line, tf, e.what());
    }
    (void)name;
    return mf;
  }

  // "if A is X and B is Y then L is Z" with A, B the two inputs in either order.
  void rule(int line, const std::string& text, RuleBase* b) const {
    const std::vector<std::string> w = splitWords(text);
    const std::string f = "RuleBlock.rule";
    const bool shape_ok = w.size() == 12 && w[0] == "if" && w[2] == "is" && w[4] == "and" &&
                          w[6] == "is" && w[8] == "then" && w[10] == "is";
    if (!shape_ok) {
      fail(line, f,
           "expected 'if <input> is <term> and <input> is <term> then <output> is <term>' "
           "(no hedges, 'or' or weights), got '" +
               trimmed(text) + "'");
    }
    int fi = -1, sj = -1;
    for (int a : {1, 5}) {
      const std::string& var = w[a];
      const std::string& t = w[a + 2];
      if (var == b->frequency.name) {
        if (fi >= 0) fail(line, f, "'" + var + "' appears twice");
        fi = b->frequency.findTerm(t);
        if (fi < 0) fail(line, f, "'" + t + "' is not a term of '" + var + "'");
      } else if (var == b->strength.name) {
        if (sj >= 0) fail(line, f, "'" + var + "' appears twice");
        sj = b->strength.findTerm(t);
        if (sj < 0) fail(line, f, "'" + t + "' is not a term of '" + var + "'");
      } else {
        fail(line, f, "'" + var + "' is not an input variable");
      }
    }
    if (w[9] != b->length.name) fail(line, f, "'" + w[9] + "' is not the output variable");
    const int k = b->length.findTerm(w[11]);
    if (k < 0) fail(line, f, "'" + w[11] + "' is not a term of '" + w[9] + "'");
    int& cell = b->rules[fi][sj];
    if (cell != RuleBase::kNoRule && cell != k) {
      fail(line, f,
           "a second rule for " + b->frequency.terms[fi].name + " and " +
               b->strength.terms[sj].name + " concludes a different term");
    }
    cell = k;
  }

  std::string source_;
};

void writeFllTerm(std::ostream& out, const Term& t) {
  const auto& p = t.mf.parameters();
  out << "  term: " << t.name << ' ';
  switch (t.mf.shape()) {
    case Shape::kTriangle:
      out << "Triangle " << fmt(p[0]) << ' ' << fmt(p[1]) << ' ' << fmt(p[2]);
      break;
    case Shape::kTrapezoid:
      out << "Trapezoid " << fmt(p[0]) << ' ' << fmt(p[1]) << ' ' << fmt(p[2]) << ' ' << fmt(p[3]);
      break;
    case Shape::kGaussian:
      out << "Gaussian " << fmt(p[0]) << ' ' << fmt(p[1]);
      break;
  }
  out << '\n';
}

}  // namespace

RuleBase parseRuleBaseFll(const std::string& text, const std::string& source) {
  return FllReader(source).read(text);
}

std::string toFll(const RuleBase& b) {
  for (const Variable* v : {&b.frequency, &b.strength, &b.length}) {
    if (!isIdentifier(v->name))
      throw RuleBaseError("toFll: variable name '" + v->name + "' is not an identifier");
    for (const Term& t : v->terms) {
      if (!isIdentifier(t.name))
        throw RuleBaseError("toFll: term name '" + t.name + "' is not an identifier");
    }
  }
  std::ostringstream out;
  out << "Engine: " << b.name << '\n';
  for (const Variable* v : {&b.frequency, &b.strength}) {
    out << "InputVariable: " << v->name << '\n';
    out << "  enabled: true\n";
    out << "  range: " << fmt(v->min) << ' ' << fmt(v->max) << '\n';
    out << "  lock-range: false\n";
    for (const Term& t : v->terms) writeFllTerm(out, t);
  }
  out << "OutputVariable: " << b.length.name << '\n';
  out << "  enabled: true\n";
  out << "  range: " << fmt(b.length.min) << ' ' << fmt(b.length.max) << '\n';
  out << "  lock-range: false\n";
  out << "  aggregation: Maximum\n";
  out << "  defuzzifier: Centroid " << b.centroid_resolution << '\n';
  out << "  default: nan\n";
  out << "  lock-previous: false\n";
  for (const Term& t : b.length.terms) writeFllTerm(out, t);
  out << "RuleBlock: rules\n";
  out << "  enabled: true\n";
  out << "  conjunction: Minimum\n";
  out << "  disjunction: Maximum\n";
  out << "  implication: Minimum\n";
  out << "  activation: General\n";
  for (size_t i = 0; i < b.rules.size(); ++i) {
    for (size_t j = 0; j < b.rules[i].size(); ++j) {
      const int k = b.rules[i][j];
      if (k == RuleBase::kNoRule) continue;
      out << "  rule: if " << b.frequency.name << " is " << b.frequency.terms[i].name << " and "
          << b.strength.name << " is " << b.strength.terms[j].name << " then " << b.length.name
          << " is " << b.length.terms[k].name << '\n';
    }
  }
  return out.str();
}

}  // namespace pdr_fuzzy
