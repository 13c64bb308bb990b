#include "pdr_fuzzy/io/steps_csv.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"
#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {
namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  return out;
}

std::string quoted(const std::string& text) {
  return "'" + pdr_driver::printable(text, pdr_driver::kQuotedBytes) + "'";
}

}  // namespace

Walk readStepsCsv(const std::string& path, double distance) {
  if (std::filesystem::is_directory(path))
    throw RuleBaseError(path + ": is a folder, not a steps file");
  std::ifstream in(path);
  if (!in) throw RuleBaseError(path + ": cannot open the steps file");
  Walk walk;
  walk.name = path;
  walk.distance = distance;
  std::string line;
  int line_no = 0;
  std::map<std::string, int> col;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    // A spreadsheet's "CSV UTF-8" starts with a byte-order mark: not part of the first name.
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCells(line);
    if (col.empty()) {
      for (size_t i = 0; i < cells.size(); ++i) {
        if (!col.emplace(cells[i], static_cast<int>(i)).second)
          throw RuleBaseError(at + "header: column " + quoted(cells[i]) + " appears twice");
      }
      for (const char* need : {"t", "frequency", "strength"}) {
        if (!col.count(need)) {
          throw RuleBaseError(at + "header: column '" + need +
                              "' missing (need t,frequency,strength[,vertical_p2p])");
        }
      }
      continue;
    }
    auto value = [&](const std::string& name) {
      const int i = col.at(name);
      const std::string where = at + "column '" + name + "'";
      if (i >= static_cast<int>(cells.size())) throw RuleBaseError(where + ": missing value");
      const double v = std::strtod(cells[i].c_str(), nullptr);
      if (!pdr_driver::isDecimalNumber(cells[i]) || !std::isfinite(v))
        throw RuleBaseError(where + ": expected a finite number, got " + quoted(cells[i]));
      return v;
    };
    StepFeatures s;
    value("t");
    s.frequency = value("frequency");
    s.strength = value("strength");
    if (col.count("vertical_p2p")) s.vertical_p2p = value("vertical_p2p");
    if (!(s.frequency > 0.0)) throw RuleBaseError(at + "column 'frequency': must be > 0 Hz");
    if (s.strength < 0.0) throw RuleBaseError(at + "column 'strength': must be >= 0 m/s");
    s.period = 1.0 / s.frequency;
    walk.steps.push_back(s);
  }
  if (col.empty()) throw RuleBaseError(path + ": empty file (expected a header line)");
  if (walk.steps.empty()) throw RuleBaseError(path + ": no steps after the header");
  return walk;
}

}  // namespace pdr_fuzzy
