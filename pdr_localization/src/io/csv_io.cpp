#include "pdr_localization/io/csv_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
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

// "nan" / "-nan" (any case): how a stream writes NaN, which errors.csv holds.
bool isNan(const std::string& cell) {
  std::string v = cell.size() > 0 && cell[0] == '-' ? cell.substr(1) : cell;
  for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return v == "nan";
}

// The named columns' rows as numbers, each row's line number, and which optional columns the
// header has (an absent one gives 0).
struct Columns {
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;
  std::vector<bool> present;  // per optional column
};

// Columns in `nan_ok` may hold NaN ("nan"); every other value is a finite number.
Columns readColumns(const std::string& path, const std::vector<std::string>& required,
                    const std::vector<std::string>& optional,
                    const std::vector<std::string>& nan_ok = {}) {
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
  Columns out;
  for (const auto& name : optional) {
    const auto it = index.find(name);
    cols.push_back(it == index.end() ? -1 : it->second);
    out.present.push_back(it != index.end());
  }
  std::vector<std::string> names = required;
  names.insert(names.end(), optional.begin(), optional.end());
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
      if (isNan(cell) && std::find(nan_ok.begin(), nan_ok.end(), names[c]) != nan_ok.end()) {
        row.push_back(NAN);
        continue;
      }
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
    out.rows.push_back(row);
    out.lines.push_back(line_no);
  }
  return out;
}

}  // namespace

std::vector<StepInput> readStepCsv(const std::string& path) {
  std::vector<StepInput> steps;
  for (const auto& r :
       readColumns(path, {"t", "length", "heading"}, {"length_variance", "heading_variance"})
           .rows) {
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
  for (const auto& r : readColumns(path, {"t", "x", "y"}, {}).rows)
    wps.push_back({r[0], r[1], r[2]});
  return wps;
}

WalkErrors readErrorsCsv(const std::string& path) {
  // The estimates' columns: the one every errors.csv has, then the optional ones.
  const std::vector<std::string> estimates{"error", "oracle_error", "smoothed_error"};
  const Columns c =
      readColumns(path, {"t", "scored", "error", "oracle_error"}, {"smoothed_error"}, estimates);
  WalkErrors walk;
  walk.name = path;
  walk.points = c.rows.size();
  const std::size_t n = c.present[0] ? 3 : 2;
  std::vector<EstimateErrors> found(n);
  std::vector<int> nan_line(n, 0);  // the first scored row where the estimate is NaN
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const std::vector<double>& r = c.rows[k];
    const std::string where = path + ": line " + std::to_string(c.lines[k]) + ", column ";
    if (r[1] != 0.0 && r[1] != 1.0) {
      char text[64];
      std::snprintf(text, sizeof text, "%g", r[1]);
      throw MapError(where + "'scored': '" + text + "' is not 0 or 1");
    }
    if (r[1] == 0.0) {
      ++walk.not_scored;
      continue;
    }
    for (std::size_t e = 0; e < n; ++e) {
      const double v = r[2 + e];
      if (std::isnan(v)) {
        if (nan_line[e] == 0) nan_line[e] = c.lines[k];
        continue;
      }
      if (v < 0.0) {
        char text[64];
        std::snprintf(text, sizeof text, "%g", v);
        throw MapError(where + "'" + estimates[e] + "': '" + text + "' is negative");
      }
      found[e].errors.push_back(v);
    }
  }
  for (std::size_t e = 0; e < n; ++e) {
    found[e].name = estimates[e];
    // An estimate is NaN at every scored point (no oracle: steps without a heading) or at none.
    if (nan_line[e] != 0 && !found[e].errors.empty())
      throw MapError(path + ": line " + std::to_string(nan_line[e]) + ", column '" + estimates[e] +
                     "': nan in a scored row where other scored rows have a value");
    if (nan_line[e] != 0 && e == 0)
      throw MapError(path + ": line " + std::to_string(nan_line[e]) +
                     ", column 'error': nan in a scored row (scored 1 has an error)");
    if (nan_line[e] == 0) walk.estimates.push_back(found[e]);
  }
  return walk;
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
