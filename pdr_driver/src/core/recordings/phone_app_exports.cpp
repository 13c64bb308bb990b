// Phone app exports (readPhoneAppExport, recognisePhoneAppExport): a preset's files and columns
// turned into CsvImportOptions and read by readImuCsv; gravity added back where the export has
// the accelerometer without it.
#include "pdr_driver/phone_app_exports.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/text_table.h"
#include "recordings/phone_app_presets.h"
#include "recordings/triad_merge.h"

namespace pdr_driver {
using namespace text;
namespace fs = std::filesystem;

namespace {

const PhoneAppPreset* findPreset(const std::string& format) {
  for (const PhoneAppPreset& p : phoneAppPresets())
    if (p.format == format) return &p;
  return nullptr;
}

// The first of the file's names present in `dir`, or "".
std::string findFile(const fs::path& dir, const PresetFile& f) {
  for (const std::string& name : f.names) {
    std::error_code ec;
    if (fs::is_regular_file(dir / name, ec)) return (dir / name).string();
  }
  return "";
}

// The first non-empty line of `path` (its byte-order mark removed); "" when none or unreadable.
std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) line = withoutBom(line);
    first = false;
    if (!trim(line).empty()) return trim(line);
  }
  return "";
}

// Whether the header line has all of `names` (case does not matter).
bool hasColumns(const std::string& header_line, const std::vector<std::string>& names) {
  std::vector<std::string> header = splitCells(header_line, TableFormat());
  for (std::string& h : header) h = lower(h);
  return std::all_of(names.begin(), names.end(), [&](const std::string& n) {
    return n.empty() || std::find(header.begin(), header.end(), lower(n)) != header.end();
  });
}

bool isZip(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

void mapTriad(CsvImportOptions& o, const char* x, const char* y, const char* z,
              const PresetFile& f) {
  o.columns[x] = f.x;
  o.columns[y] = f.y;
  o.columns[z] = f.z;
}

// The platform and standardisation a metadata file states: false with r.error set when it is
// not readable; `inverted` true for an iPhone's export that is not standardised (acceleration
// and gravity of the opposite sign to Android's).
bool readMetadata(const std::string& path, const PhoneAppPreset& p, bool& inverted, ReadResult& r) {
  std::ifstream in(path);
  TableFormat format;
  format.separator = TableFormat::Separator::kComma;
  TextTable table(in, path, format);
  const std::string purpose =
      p.app + "'s metadata, needed to tell an iPhone's export from an Android one";
  if (!table.readHeader(path + ": empty file (" + purpose + ")") ||
      !table.require({p.metadata.x}, purpose) || !table.next()) {
    r.error = !table.error().empty() ? table.error()
                                     : table.at() + "no row below the header (" + purpose + ")";
    return false;
  }
  const bool standardised = table.has(p.metadata.y);
  const std::string value = lower(table.cell(p.metadata.x));
  const std::string standard = standardised ? lower(table.cell(p.metadata.y)) : "false";
  // The first value that is neither of its two words, named with its column's header name.
  const std::string bad = value != "ios" && value != "android"        ? p.metadata.x
                          : standard != "true" && standard != "false" ? p.metadata.y
                                                                      : "";
  if (!bad.empty()) {
    r.error = table.at() + "column " + table.header()[table.find(bad)] + ": '" +
              printable(table.cell(bad), kQuotedBytes) + "' is neither " +
              (bad == p.metadata.x ? "ios nor android" : "true nor false");
    return false;
  }
  if (!standardised)
    r.notes.push_back(path + ": no column '" + p.metadata.y +
                      "' (an export from before the setting existed): read as false");
  inverted = value == "ios" && standard == "false";
  r.notes.push_back(path + ": platform " + value + ", " + p.metadata.y + " " + standard +
                    (inverted ? ": acceleration and gravity turned to the Android convention "
                                "(signs inverted: specific force, +z up when the phone lies flat)"
                              : ": acceleration in the Android convention as exported"));
  return true;
}

ReadResult failed(const std::string& error) {
  ReadResult r;
  r.error = error;
  return r;
}

}  // namespace

bool isPhoneAppFormat(const std::string& format) { return findPreset(format) != nullptr; }

ReadResult readPhoneAppExport(const std::string& path, const std::string& format) {
  const PhoneAppPreset* preset = findPreset(format);
  if (preset == nullptr) return failed("'" + format + "' is not a phone app format");
  const PhoneAppPreset& p = *preset;
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  if (!folder && isZip(path))
    return failed(path +
                  ": a .zip archive; the suite reads the unzipped folder (it has no zip "
                  "reader): unzip it, e.g. unzip '" +
                  path + "' -d DIR, and pass DIR");
  if (!folder && !fs::is_regular_file(path, ec))
    return failed(path + ": cannot open (no such file or folder)");
  if (!folder && p.format == kSensorLoggerFormat)
    return failed(path + ": " + p.app +
                  " exports one CSV per sensor: pass the export's folder, not one of its files");

  // The accelerometer: with gravity, or without it plus the gravity file.
  std::string main, gravity;
  const PresetFile* accel = &p.with_gravity;
  if (folder) {
    main = findFile(path, p.with_gravity);
    if (main.empty()) {
      main = findFile(path, p.without_gravity);
      gravity = findFile(path, p.gravity);
      accel = &p.without_gravity;
      if (main.empty() || gravity.empty())
        return failed(path + ": no " + p.with_gravity.names.front() + " (" + p.app +
                      "'s accelerometer with gravity)" +
                      (main.empty() ? " and no " + p.without_gravity.names.front()
                                    : " and no " + p.gravity.names.front() + " beside " +
                                          p.without_gravity.names.front() +
                                          " (without gravity, which the IMU message needs)") +
                      ": record with the accelerometer" +
                      (main.empty() ? "" : " or the gravity sensor") + " enabled");
    }
  } else {
    main = path;
    const std::string header = firstLine(path);
    if (!hasColumns(header, {p.with_gravity.x, p.with_gravity.y, p.with_gravity.z}) &&
        hasColumns(header, {p.without_gravity.x, p.without_gravity.y, p.without_gravity.z}))
      return failed(path + ":1: the acceleration without gravity (" + p.without_gravity.x +
                    "), and no gravity in the file: the IMU message needs the specific force; "
                    "export an experiment with the accelerometer (with g), or a folder with " +
                    p.gravity.names.front() + " beside it");
  }
  std::vector<std::string> files = {main};
  if (!gravity.empty()) files.push_back(gravity);

  CsvImportOptions o;
  o.time = p.time_unit;
  o.accel = p.accel_unit;
  o.gyro = p.gyro_unit;
  o.mag = p.mag_unit;
  o.pressure = p.pressure_unit;
  o.columns["t"] = p.time_column;
  o.drop_repeated_rows = p.drop_repeated_rows;
  mapTriad(o, "ax", "ay", "az", *accel);
  if (folder) {
    o.gyro_file = findFile(path, p.gyro);
    o.mag_file = findFile(path, p.mag);
    o.pressure_file = findFile(path, p.pressure);
    if (!o.gyro_file.empty()) mapTriad(o, "gx", "gy", "gz", p.gyro);
    if (!o.mag_file.empty()) mapTriad(o, "mx", "my", "mz", p.mag);
    if (!o.pressure_file.empty()) o.columns["p"] = p.pressure.x;
    for (const std::string* f : {&o.gyro_file, &o.mag_file, &o.pressure_file})
      if (!f->empty()) files.push_back(*f);
  }
  for (const std::string& f : files) {
    const std::string header = firstLine(f);
    if (!header.empty() && header.find(',') == std::string::npos)
      return failed(
          where(f, 1) + "the header has no comma: " + p.app +
          " exports read here are comma-separated with a decimal point" +
          (p.format == kPhyphoxFormat ? " (phyphox: export 'CSV (Comma, decimal point)')" : ""));
  }

  ReadResult r = readImuCsv(main, o);
  if (!r.ok) {
    if (p.format == kPhyphoxFormat && r.error.find("'NaN' is not") != std::string::npos)
      r.error += " (phyphox pads the shorter columns of an export set with NaN)";
    return r;
  }
  if (gravity.empty()) {
    r.notes.push_back("accelerometer: " + main + " (" + p.app +
                      "'s acceleration with gravity: the specific force as measured)");
  } else {
    CsvImportOptions og;
    og.time = p.time_unit;
    og.accel = p.accel_unit;
    og.columns["t"] = p.time_column;
    og.drop_repeated_rows = p.drop_repeated_rows;
    mapTriad(og, "ax", "ay", "az", p.gravity);
    const ReadResult g = readImuCsv(gravity, og);
    if (!g.ok) return failed(g.error);
    for (const std::string& note : g.notes)
      if (note.rfind("no gyro columns", 0) != 0) r.notes.push_back(gravity + ": " + note);
    addTriad(r, g, gravity, &ImuSample::accel);
    if (r.samples.empty()) return failed(main + ": no sample inside the time span of " + gravity);
    r.notes.push_back("accelerometer: " + main + " (gravity removed by the phone) + " + gravity +
                      " interpolated onto its stamps = the specific force");
  }
  if (!p.metadata.names.empty()) {
    const std::string metadata = findFile(path, p.metadata);
    bool inverted = false;
    if (metadata.empty() && !gravity.empty())
      return failed(path + ": no " + p.metadata.names.front() + ": " + p.app +
                    "'s metadata says whether an iPhone (acceleration and gravity of the "
                    "opposite sign unless standardised) or an Android phone recorded it");
    if (metadata.empty()) {
      r.notes.push_back("no " + p.metadata.names.front() + ": " + p.with_gravity.names.front() +
                        " is Android's, read in its convention");
    } else if (!readMetadata(metadata, p, inverted, r)) {
      return failed(r.error);
    }
    if (inverted)
      for (ImuSample& s : r.samples) s.accel = -s.accel;
  }
  return r;
}

std::string recognisePhoneAppExport(const std::string& path, std::string* why) {
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  std::string found;
  for (const PhoneAppPreset& p : phoneAppPresets()) {
    for (const PresetFile* accel : {&p.with_gravity, &p.without_gravity}) {
      const std::string file = folder ? findFile(path, *accel) : path;
      if (file.empty()) continue;
      const std::string header = firstLine(file);
      if (!hasColumns(header, p.signature) || !hasColumns(header, {accel->x, accel->y, accel->z}))
        continue;
      if (!found.empty() && found != p.format) return "";  // two apps' files: ambiguous
      found = p.format;
      if (why != nullptr)
        *why = "recognised as " + p.app + " (--format " + p.format + "): " + file +
               " has the app's header (" + header + ")";
      break;
    }
  }
  return found;
}

}  // namespace pdr_driver
