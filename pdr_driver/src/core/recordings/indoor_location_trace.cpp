// Microsoft Indoor Location Competition phone traces (readIndoorLocationTrace).
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/text_table.h"
#include "recordings/triad_merge.h"

namespace pdr_driver {
using namespace text;

namespace {

// Unix time in milliseconds has 13 digits from 2001 to 2286.
constexpr std::size_t kUnixMsDigits = 13;

bool startsWithType(const std::string& field) { return field.rfind("TYPE_", 0) == 0; }

bool endsWithDigits(const std::string& s, std::size_t n) {
  return s.size() >= n && std::all_of(s.end() - static_cast<long>(n), s.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) != 0;
         });
}

// The records of one trace line: one, or more when a line ran into the next. A run-on shows as a
// TYPE_ field after the first two, whose preceding field ends with the next record's time.
bool splitRecords(const std::vector<std::string>& fields,
                  std::vector<std::vector<std::string>>& records, std::string& error) {
  records.assign(1, {});
  for (const std::string& f : fields) {
    std::vector<std::string>& cur = records.back();
    if (cur.size() >= 3 && startsWithType(f)) {
      std::string joined = cur.back();
      if (!endsWithDigits(joined, kUnixMsDigits)) {
        error = "'" + printable(f, kQuotedBytes) +
                "' in the middle of the line, without a record time before it";
        return false;
      }
      cur.pop_back();
      const std::string time = joined.substr(joined.size() - kUnixMsDigits);
      joined.erase(joined.size() - kUnixMsDigits);
      if (!joined.empty()) cur.push_back(joined);
      records.push_back({time, f});
    } else {
      cur.push_back(f);
    }
  }
  return true;
}

}  // namespace

ReadResult readIndoorLocationTrace(const std::string& path, std::vector<Waypoint>* waypoints,
                                   const IndoorLocationOptions& o) {
  ReadResult r;
  std::ifstream in(path);
  r.error = openError(path, in);
  if (!r.error.empty()) return r;
  const std::string suffix = o.uncalibrated ? "_UNCALIBRATED" : "";
  const std::string accel_kind = "TYPE_ACCELEROMETER" + suffix;
  const std::string gyro_kind = "TYPE_GYROSCOPE" + suffix;
  const std::string mag_kind = "TYPE_MAGNETIC_FIELD" + suffix;
  ReadResult gyro, mag;  // their samples, merged onto the accelerometer's at the end
  std::map<std::string, std::size_t> other_kinds;
  std::map<std::string, std::string> header;
  std::size_t run_ons = 0, first_run_on = 0, repeated_stamps = 0;
  std::vector<std::vector<std::string>> records;
  std::string line, error;
  // An error about the current line (and whether it is a last line without a line end). The
  // result is moved out, not copied with every sample read so far: the reader returns it at once.
  const auto fail = [&](const std::string& message) {
    r.error = where(path, r.lines) + message + (in.eof() ? kCutShortNote : "");
    return std::move(r);
  };
  while (std::getline(in, line)) {
    ++r.lines;
    const std::string t = trim(line);
    if (t.empty()) {
      ++r.blank_lines;
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream ls(t);
    for (std::string f; std::getline(ls, f, '\t');) fields.push_back(trim(f));
    if (t[0] == '#') {
      for (std::size_t k = 1; k < fields.size(); ++k) {
        const auto colon = fields[k].find(':');
        if (colon != std::string::npos)
          header[fields[k].substr(0, colon)] = fields[k].substr(colon + 1);
      }
      continue;
    }
    if (!splitRecords(fields, records, error)) return fail(error);
    if (records.size() > 1 && run_ons++ == 0) first_run_on = r.lines;
    for (const std::vector<std::string>& rec : records) {
      if (rec.size() < 2 || rec[0].empty() || !endsWithDigits(rec[0], rec[0].size())) {
        return fail("expected <Unix time ms> TYPE_<KIND> <values>, got '" +
                    printable(rec.empty() ? std::string() : rec[0], kQuotedBytes) + "'");
      }
      const double time = std::strtod(rec[0].c_str(), nullptr) / 1000.0;
      const std::string& kind = rec[1];
      const bool waypoint = kind == "TYPE_WAYPOINT";
      if (kind != accel_kind && kind != gyro_kind && kind != mag_kind && !waypoint) {
        ++other_kinds[kind];
        continue;
      }
      const std::size_t values = waypoint ? 2 : 3;
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      if (rec.size() < 2 + values) {
        return fail(kind + ": expected " + std::to_string(values) + " values, got " +
                    std::to_string(rec.size() - 2));
      }
      for (std::size_t k = 0; k < values; ++k) {
        if (!toDouble(rec[2 + k], v[static_cast<int>(k)])) {
          return fail(kind + " value " + std::to_string(k + 1) + ": '" +
                      printable(rec[2 + k], kQuotedBytes) + "' is not a finite number");
        }
      }
      if (waypoint) {
        if (waypoints) waypoints->push_back({time, v.x(), v.y()});
        continue;
      }
      ReadResult& dest = kind == accel_kind ? r : kind == gyro_kind ? gyro : mag;
      if (!dest.samples.empty() && time <= dest.samples.back().t) {
        if (time == dest.samples.back().t) {
          ++repeated_stamps;  // a second reading at the same millisecond: the first is kept
          continue;
        }
        return fail(kind + " at " + rec[0] + " ms is earlier than the one before it");
      }
      ImuSample s;
      s.t = time;
      s.has_device_time = true;
      if (kind == accel_kind) {
        s.accel = v;
      } else if (kind == gyro_kind) {
        s.gyro = v;
      } else {
        s.mag = v * 1e-6;  // uT -> T
      }
      dest.samples.push_back(s);
    }
  }
  if (r.samples.empty()) {
    r.error = path + ": no " + accel_kind + " lines";
    return r;
  }
  std::string about;
  for (const char* key : {"SiteName", "SiteID", "FloorName", "Brand", "Model"}) {
    const auto it = header.find(key);
    if (it != header.end())
      about += std::string(about.empty() ? "" : ", ") + key + " " + it->second;
  }
  if (!about.empty()) r.notes.push_back("trace header: " + about);
  if (run_ons > 0)
    r.notes.push_back(std::to_string(run_ons) +
                      " lines ran into the next one and were split (first: line " +
                      std::to_string(first_run_on) + ")");
  if (repeated_stamps > 0)
    r.notes.push_back(std::to_string(repeated_stamps) +
                      " readings at the same millisecond as the one before them left out");
  for (const auto& [kind, count] : other_kinds)
    r.notes.push_back(printable(kind, kQuotedBytes) + ": " + std::to_string(count) +
                      " lines not imported");
  if (!gyro.samples.empty()) {
    mergeTriad(r, gyro, path + " (" + gyro_kind + ")", &ImuSample::gyro, &ImuSample::has_gyro,
               true);
    r.has_gyro = true;
    if (r.samples.empty()) {
      r.error = path + ": no " + accel_kind + " reading inside the span of the " + gyro_kind +
                " readings";
      return r;
    }
  } else {
    r.notes.push_back("no " + gyro_kind + " lines: accelerometer-only recording");
  }
  if (!mag.samples.empty()) {
    mergeTriad(r, mag, path + " (" + mag_kind + ")", &ImuSample::mag, &ImuSample::has_mag, false);
    r.has_mag = true;
  }
  r.ok = true;
  return r;
}

}  // namespace pdr_driver
