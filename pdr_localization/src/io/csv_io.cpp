#include "pdr_localization/io/csv_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"
#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace io {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  return out;
}

// Rows of the named columns as numbers; optional columns absent from the header give 0.
std::vector<std::vector<double>> readColumns(const std::string& path,
                                             const std::vector<std::string>& required,
                                             const std::vector<std::string>& optional) {
  std::ifstream in(path);
  if (!in) throw MapError(path + ": cannot open file");
  std::string line;
  if (!std::getline(in, line)) {
    if (std::filesystem::is_directory(path)) throw MapError(path + ": is a folder, not a file");
    throw MapError(path + ": empty file (no header)");
  }
  // A spreadsheet's "CSV UTF-8" starts with a byte-order mark: not part of the first name.
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  const auto header = splitCsv(line);
  std::map<std::string, int> index;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (!index.emplace(header[k], static_cast<int>(k)).second) {
      throw MapError(path + ": line 1: column '" +
                     pdr_driver::printable(header[k], pdr_driver::kQuotedBytes) +
                     "' appears twice");
    }
  }
  std::vector<int> cols;
  for (const auto& name : required) {
    const auto it = index.find(name);
    if (it == index.end()) throw MapError(path + ": line 1: missing column '" + name + "'");
    cols.push_back(it->second);
  }
  for (const auto& name : optional) {
    const auto it = index.find(name);
    cols.push_back(it == index.end() ? -1 : it->second);
  }
  std::vector<std::string> names = required;
  names.insert(names.end(), optional.begin(), optional.end());
  std::vector<std::vector<double>> rows;
  int line_no = 1;
  double last_t = -INFINITY;
  while (std::getline(in, line)) {
    ++line_no;
    // getline stopped at the end of the file, not at a line end: an error there says so.
    const std::string cut =
        in.eof() ? " (the last line, without a line end: is the file cut short?)" : "";
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCsv(line);
    // Every row has the header's width, as the recording readers require (pdr_driver's
    // text_table.h): a row with a value more (a decimal comma, "0,72") read shifted values.
    if (cells.size() != header.size()) {
      throw MapError(path + ": line " + std::to_string(line_no) + ": " +
                     std::to_string(cells.size()) + " values, the header has " +
                     std::to_string(header.size()) + " columns" + cut);
    }
    std::vector<double> row;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (cols[c] < 0) {
        row.push_back(0.0);
        continue;
      }
      const std::string where =
          path + ": line " + std::to_string(line_no) + ", column '" + names[c] + "'";
      if (cols[c] >= static_cast<int>(cells.size()))
        throw MapError(where + ": missing value" + cut);
      // The syntax of pdr_driver/decimal_number.h: not "1.", hexadecimal, inf or nan.
      const std::string& cell = cells[cols[c]];
      const double v = std::strtod(cell.c_str(), nullptr);
      if (!pdr_driver::isDecimalNumber(cell) || !std::isfinite(v)) {
        throw MapError(where + ": '" + pdr_driver::printable(cell, pdr_driver::kQuotedBytes) +
                       "' is not a finite number" + cut);
      }
      row.push_back(v);
    }
    if (row[0] < last_t) {
      throw MapError(path + ": line " + std::to_string(line_no) + ": t goes backwards");
    }
    last_t = row[0];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::vector<StepInput> readStepCsv(const std::string& path) {
  std::vector<StepInput> steps;
  for (const auto& r :
       readColumns(path, {"t", "length", "heading"}, {"length_variance", "heading_variance"})) {
    StepInput s;
    s.t = r[0];
    s.length = r[1];
    s.heading = r[2];
    s.length_variance = r[3];
    s.heading_variance = r[4];
    steps.push_back(s);
  }
  return steps;
}

std::vector<Waypoint> readWaypointCsv(const std::string& path) {
  std::vector<Waypoint> wps;
  for (const auto& r : readColumns(path, {"t", "x", "y"}, {})) wps.push_back({r[0], r[1], r[2]});
  return wps;
}

std::vector<std::string> listTraceIds(const std::string& folder, const std::string& suffix) {
  std::error_code ec;
  std::filesystem::directory_iterator it(folder, ec);
  if (ec) throw MapError(folder + ": cannot open folder (" + ec.message() + ")");
  std::vector<std::string> ids;
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      ids.push_back(name.substr(0, name.size() - suffix.size()));
    }
  }
  if (ec) throw MapError(folder + ": cannot read folder (" + ec.message() + ")");
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace io
}  // namespace pdr_localization
