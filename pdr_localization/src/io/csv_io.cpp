#include "pdr_localization/io/csv_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "pdr_driver/text_table.h"
#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace io {
namespace {

// "nan" / "-nan" (any case): how a stream writes NaN, which errors.csv holds.
bool isNan(const std::string& cell) {
  const std::string v = pdr_driver::text::lower(cell);
  return v == "nan" || v == "-nan";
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
  if (std::filesystem::is_directory(path)) throw MapError(path + ": is a folder, not a file");
  // The header on line 1, whatever it holds (a blank line is a header without the columns).
  auto format = pdr_driver::TableFormat::plainCsv(pdr_driver::TableFormat::Wording::kHarness);
  format.header_on_first_line = true;
  pdr_driver::TextTable table(in, path, format);
  if (!table.readHeader(path + ": empty file (no header)") || !table.require(required))
    throw MapError(table.error());
  Columns out;
  for (const auto& name : optional) out.present.push_back(table.has(name));
  std::vector<std::string> names = required;
  names.insert(names.end(), optional.begin(), optional.end());
  double last_t = -INFINITY;
  while (table.next()) {
    std::vector<double> row(names.size(), 0.0);  // an absent optional column: 0
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c >= required.size() && !out.present[c - required.size()]) continue;
      if (isNan(table.cell(names[c])) &&
          std::find(nan_ok.begin(), nan_ok.end(), names[c]) != nan_ok.end()) {
        row[c] = NAN;
      } else if (!table.number(names[c], row[c])) {
        throw MapError(table.error());
      }
    }
    if (row[0] < last_t) throw MapError(table.at() + "t goes backwards");
    last_t = row[0];
    out.rows.push_back(row);
    out.lines.push_back(static_cast<int>(table.lines()));
  }
  if (!table.error().empty()) throw MapError(table.error());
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
