#include "pdr_fuzzy/io/steps_csv.h"

#include <filesystem>
#include <fstream>

#include "pdr_driver/text_table.h"
#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {

Walk readStepsCsv(const std::string& path, double distance) {
  if (std::filesystem::is_directory(path))
    throw RuleBaseError(path + ": is a folder, not a steps file");
  std::ifstream in(path);
  if (!in) throw RuleBaseError(path + ": cannot open the steps file");
  // '#' comments; every row as wide as the header (a decimal comma, "0,72", makes a row wider:
  // refused, not read shifted).
  auto format = pdr_driver::TableFormat::plainCsv(pdr_driver::TableFormat::Wording::kSteps);
  format.comment_lines = true;
  pdr_driver::TextTable table(in, path, format);
  if (!table.readHeader(path + ": empty file (expected a header line)") ||
      !table.require({"t", "frequency", "strength"}, "need t,frequency,strength[,vertical_p2p]"))
    throw RuleBaseError(table.error());
  const bool p2p = table.has("vertical_p2p");
  Walk walk;
  walk.name = path;
  walk.distance = distance;
  while (table.next()) {
    StepFeatures s;
    double t = 0.0;
    if (!table.number("t", t) || !table.number("frequency", s.frequency) ||
        !table.number("strength", s.strength) ||
        (p2p && !table.number("vertical_p2p", s.vertical_p2p)))
      throw RuleBaseError(table.error());
    if (!(s.frequency > 0.0))
      throw RuleBaseError(table.at() + "column 'frequency': must be > 0 Hz");
    if (s.strength < 0.0) throw RuleBaseError(table.at() + "column 'strength': must be >= 0 m/s");
    s.period = 1.0 / s.frequency;
    walk.steps.push_back(s);
  }
  if (!table.error().empty()) throw RuleBaseError(table.error());  // a row of the wrong width
  if (walk.steps.empty()) throw RuleBaseError(path + ": no steps after the header");
  return walk;
}

}  // namespace pdr_fuzzy
