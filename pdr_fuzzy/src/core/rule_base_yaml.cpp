// The suite's YAML rule-base format (pdr_fuzzy/README.md, "Rule-base files"): reader and writer.
#include <yaml-cpp/yaml.h>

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

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    std::string line = node.IsDefined() && node.Mark().line >= 0
                           ? std::to_string(node.Mark().line + 1)
                           : std::string("?");
    throw RuleBaseError(source_ + ":" + line + ": " + field + ": " + what);
  }

  YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& field) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping");
    YAML::Node n = map[key];
    if (!n.IsDefined()) fail(map, field + "." + key, "missing");
    return n;
  }

  void onlyKeys(const YAML::Node& map, const std::string& field,
                const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping");
    std::set<std::string> seen;  // yaml-cpp answers a repeated key with its first value
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) fail(kv.first, field + "." + k, "unknown key");
      if (!seen.insert(k).second) fail(kv.first, field + "." + k, "given twice");
    }
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, field, "must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, field, "expected a number, got '" + n.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a string");
    return n.Scalar();
  }

  MembershipFunction term(const YAML::Node& n, const std::string& field) const {
    onlyKeys(n, field, {"name", "shape", "params"});
    const std::string shape = text(child(n, "shape", field), field + ".shape");
    const YAML::Node params = child(n, "params", field);
    if (!params.IsSequence()) fail(params, field + ".params", "expected a list of numbers");
    std::vector<double> p;
    for (size_t i = 0; i < params.size(); ++i) {
      p.push_back(number(params[i], field + ".params[" + std::to_string(i) + "]"));
    }
    auto need = [&](size_t count) {
      if (p.size() != count) {
        fail(params, field + ".params",
             shape + " takes " + std::to_string(count) + " numbers, got " +
                 std::to_string(p.size()));
      }
    };
    MembershipFunction mf = MembershipFunction::triangle(0, 0, 1);
    if (shape == "triangle") {
      need(3);
      mf = MembershipFunction::triangle(p[0], p[1], p[2]);
    } else if (shape == "trapezoid") {
      need(4);
      mf = MembershipFunction::trapezoid(p[0], p[1], p[2], p[3]);
    } else if (shape == "gaussian") {
      need(2);
      mf = MembershipFunction::gaussian(p[0], p[1]);
    } else {
      fail(n["shape"], field + ".shape",
           "unknown shape '" + shape + "' (triangle, trapezoid or gaussian)");
    }
    try {
      mf.validate();
    } catch (const std::invalid_argument& e) {
      fail(params, field + ".params", e.what());
    }
    return mf;
  }

  Variable variable(const YAML::Node& n, const std::string& name, const std::string& field,
                    int* resolution) const {
    std::set<std::string> keys{"unit", "range", "terms"};
    if (resolution) keys.insert("centroid_resolution");
    onlyKeys(n, field, keys);
    Variable v;
    v.name = name;
    if (n["unit"]) v.unit = text(n["unit"], field + ".unit");
    const YAML::Node range = child(n, "range", field);
    if (!range.IsSequence() || range.size() != 2) {
      fail(range, field + ".range", "expected [min, max]");
    }
    v.min = number(range[0], field + ".range[0]");
    v.max = number(range[1], field + ".range[1]");
    if (!(v.min < v.max)) fail(range, field + ".range", "needs min < max");
    const YAML::Node terms = child(n, "terms", field);
    if (!terms.IsSequence() || terms.size() == 0) {
      fail(terms, field + ".terms", "expected a non-empty list of terms");
    }
    for (size_t i = 0; i < terms.size(); ++i) {
      const std::string tf = field + ".terms[" + std::to_string(i) + "]";
      const std::string tname = text(child(terms[i], "name", tf), tf + ".name");
      if (v.findTerm(tname) >= 0)
        fail(terms[i], tf + ".name", "term '" + tname + "' defined twice");
      v.terms.push_back({tname, term(terms[i], tf)});
    }
    if (resolution && n["centroid_resolution"]) {
      const double r = number(n["centroid_resolution"], field + ".centroid_resolution");
      if (r != std::floor(r) || r < 10 || r > 1e6) {
        fail(n["centroid_resolution"], field + ".centroid_resolution",
             "must be an integer in [10, 1000000]");
      }
      *resolution = static_cast<int>(r);
    }
    return v;
  }

  RuleBase read(const std::string& text_in) const {
    YAML::Node root;
    try {
      root = YAML::Load(text_in);
    } catch (const YAML::Exception& e) {
      throw RuleBaseError(source_ + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (!root.IsMap()) throw RuleBaseError(source_ + ":1: the file is not a YAML mapping");
    onlyKeys(root, "root",
             {"name", "description", "reference_height", "model_std", "inputs", "output", "rules"});
    RuleBase b;
    b.name = root["name"] ? text(root["name"], "name") : std::string("unnamed");
    if (root["description"]) b.description = text(root["description"], "description");
    if (root["reference_height"]) {
      b.reference_height = number(root["reference_height"], "reference_height");
      if (b.reference_height < 0.0) {
        fail(root["reference_height"], "reference_height", "must be >= 0 [m] (0 = unknown)");
      }
    }
    if (root["model_std"]) {
      b.model_std = number(root["model_std"], "model_std");
      if (b.model_std < 0.0) fail(root["model_std"], "model_std", "must be >= 0 [m]");
    }
    const YAML::Node inputs = child(root, "inputs", "root");
    onlyKeys(inputs, "inputs", {"frequency", "strength"});
    b.frequency =
        variable(child(inputs, "frequency", "inputs"), "frequency", "inputs.frequency", nullptr);
    b.strength =
        variable(child(inputs, "strength", "inputs"), "strength", "inputs.strength", nullptr);
    const YAML::Node output = child(root, "output", "root");
    onlyKeys(output, "output", {"length"});
    b.length = variable(child(output, "length", "output"), "length", "output.length",
                        &b.centroid_resolution);

    const YAML::Node rules = child(root, "rules", "root");
    onlyKeys(rules, "rules", {"columns", "rows"});
    const YAML::Node columns = child(rules, "columns", "rules");
    if (!columns.IsSequence()) fail(columns, "rules.columns", "expected a list of strength terms");
    std::vector<int> column_term;
    std::set<int> seen_columns;
    for (size_t j = 0; j < columns.size(); ++j) {
      const std::string f = "rules.columns[" + std::to_string(j) + "]";
      const std::string t = text(columns[j], f);
      const int idx = b.strength.findTerm(t);
      if (idx < 0) fail(columns[j], f, "'" + t + "' is not a strength term");
      if (!seen_columns.insert(idx).second) fail(columns[j], f, "'" + t + "' listed twice");
      column_term.push_back(idx);
    }
    if (column_term.size() != b.strength.terms.size()) {
      fail(columns, "rules.columns",
           "must list each of the " + std::to_string(b.strength.terms.size()) +
               " strength terms once");
    }
    const YAML::Node rows = child(rules, "rows", "rules");
    if (!rows.IsMap()) fail(rows, "rules.rows", "expected a mapping: frequency term -> cells");
    b.rules.assign(b.frequency.terms.size(),
                   std::vector<int>(b.strength.terms.size(), RuleBase::kNoRule));
    std::set<int> seen_rows;
    for (const auto& kv : rows) {
      const std::string row = kv.first.as<std::string>();
      const std::string f = "rules.rows." + row;
      const int i = b.frequency.findTerm(row);
      if (i < 0) fail(kv.first, f, "'" + row + "' is not a frequency term");
      if (!seen_rows.insert(i).second) fail(kv.first, f, "row listed twice");
      if (!kv.second.IsSequence() || kv.second.size() != column_term.size()) {
        fail(kv.second, f, "expected " + std::to_string(column_term.size()) + " cells");
      }
      for (size_t j = 0; j < column_term.size(); ++j) {
        const std::string cf = f + "[" + std::to_string(j) + "]";
        const std::string cell = text(kv.second[j], cf);
        if (cell == "-") continue;
        const int k = b.length.findTerm(cell);
        if (k < 0) fail(kv.second[j], cf, "'" + cell + "' is not a length term (or '-')");
        b.rules[i][column_term[j]] = k;
      }
    }
    if (seen_rows.size() != b.frequency.terms.size()) {
      fail(rows, "rules.rows",
           "must have one row for each of the " + std::to_string(b.frequency.terms.size()) +
               " frequency terms");
    }
    validateRead(b, source_);
    return b;
  }

 private:
  std::string source_;
};

void writeYamlVariable(std::ostream& out, const Variable& v, const char* indent) {
  out << indent << "unit: " << v.unit << '\n';
  out << indent << "range: [" << fmt(v.min) << ", " << fmt(v.max) << "]\n";
  out << indent << "terms:\n";
  for (const Term& t : v.terms) {
    out << indent << "  - {name: " << t.name
        << ", shape: " << MembershipFunction::shapeName(t.mf.shape()) << ", params: [";
    for (int i = 0; i < t.mf.parameterCount(); ++i) {
      out << (i ? ", " : "") << fmt(t.mf.parameters()[i]);
    }
    out << "]}\n";
  }
}

}  // namespace

RuleBase parseRuleBaseYaml(const std::string& text, const std::string& source) {
  try {
    return YamlReader(source).read(text);
  } catch (const YAML::Exception& e) {
    // A node of the wrong kind where the reader converts (e.g. a list used as a key).
    throw RuleBaseError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::string toYaml(const RuleBase& b) {
  std::ostringstream out;
  out << "# pdr_fuzzy rule base (format: pdr_fuzzy/README.md, \"Rule-base files\")\n";
  out << "name: " << b.name << '\n';
  if (!b.description.empty()) {
    out << "description: >\n";
    std::istringstream d(b.description);
    std::string l;
    while (std::getline(d, l)) out << "  " << l << '\n';
  }
  out << "reference_height: " << fmt(b.reference_height) << "  # [m], 0 = unknown\n";
  out << "model_std: " << fmt(b.model_std) << "  # [m] per-step length error\n";
  out << "inputs:\n  frequency:\n";
  writeYamlVariable(out, b.frequency, "    ");
  out << "  strength:\n";
  writeYamlVariable(out, b.strength, "    ");
  out << "output:\n  length:\n";
  writeYamlVariable(out, b.length, "    ");
  out << "    centroid_resolution: " << b.centroid_resolution << "  # gaussian outputs only\n";
  out << "rules:  # rows: frequency terms, columns: strength terms, cells: length terms\n";
  out << "  columns: [";
  for (size_t j = 0; j < b.strength.terms.size(); ++j)
    out << (j ? ", " : "") << b.strength.terms[j].name;
  out << "]\n  rows:\n";
  for (size_t i = 0; i < b.frequency.terms.size(); ++i) {
    out << "    " << b.frequency.terms[i].name << ": [";
    for (size_t j = 0; j < b.strength.terms.size(); ++j) {
      const int k = b.rules[i][j];
      out << (j ? ", " : "")
          << (k == RuleBase::kNoRule ? std::string("'-'") : b.length.terms[k].name);
    }
    out << "]\n";
  }
  return out.str();
}

}  // namespace pdr_fuzzy
