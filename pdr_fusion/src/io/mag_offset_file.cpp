#include "pdr_fusion/calibration/mag_offset_file.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

namespace pdr_fusion {
namespace calibration {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string lineOf(const YAML::Node& n) {
  return " (line " + std::to_string(n.Mark().line + 1) + ")";
}

// A map's keys must be among `keys`; another one is named with its line.
void onlyKeys(const std::string& path, const YAML::Node& map, const std::string& where,
              const std::set<std::string>& keys) {
  for (const auto& kv : map) {
    if (!keys.count(kv.first.Scalar()))
      fail(path, "field '" + where + kv.first.Scalar() + "'" + lineOf(kv.first) +
                     " is not one this file holds (heading.mag_offset, mag_offset_runs)");
  }
}

// Three finite numbers within kMaxMagOffset, `field` naming them in errors.
Eigen::Vector3d offsetOf(const std::string& path, const YAML::Node& v, const std::string& field) {
  if (!v.IsSequence() || v.size() != 3)
    fail(path, "field '" + field + "'" + lineOf(v) + " is not a list of 3 numbers");
  Eigen::Vector3d offset;
  for (int i = 0; i < 3; ++i) {
    try {
      offset(i) = v[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "field '" + field + "'" + lineOf(v) + ": '" + v[i].Scalar() + "' is not a number");
    }
    if (!std::isfinite(offset(i)))
      fail(path, "field '" + field + "'" + lineOf(v) + " is not finite");
    if (std::abs(offset(i)) > kMaxMagOffset)
      fail(path, "field '" + field + "'" + lineOf(v) + ": " + v[i].Scalar() +
                     " T is beyond any magnetometer's range (the file is in tesla, not uT)");
  }
  return offset;
}

// "[x, y, z]" with seven significant digits and a dot in each (YAML 1.1 reads 1e-5 as text).
std::string listOf(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.6e, %.6e, %.6e]", v.x(), v.y(), v.z());
  return text;
}

}  // namespace

Eigen::Vector3d medianOffset(const std::vector<Eigen::Vector3d>& runs) {
  if (runs.empty()) throw std::logic_error("medianOffset: no runs");
  Eigen::Vector3d m;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> c;
    for (const Eigen::Vector3d& r : runs) c.push_back(r(i));
    std::sort(c.begin(), c.end());
    const std::size_t n = c.size();
    m(i) = n % 2 ? c[n / 2] : 0.5 * (c[n / 2 - 1] + c[n / 2]);
  }
  return m;
}

MagOffsetFile addRun(const std::optional<MagOffsetFile>& store, const Eigen::Vector3d& run,
                     std::size_t keep) {
  if (keep < 1) throw std::logic_error("addRun: keep < 1");
  MagOffsetFile out;
  if (store)
    out.runs = store->runs.empty() ? std::vector<Eigen::Vector3d>{store->offset} : store->runs;
  out.runs.push_back(run);
  if (out.runs.size() > keep) out.runs.erase(out.runs.begin(), out.runs.end() - keep);
  out.offset = medianOffset(out.runs);
  return out;
}

void writeMagOffsetFile(const std::string& path, const MagOffsetFile& file,
                        const std::string& source) {
  // Written beside the file, then renamed over it: a reader (a node starting, rosparam load)
  // sees the old file or the new one, never part of one.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::ofstream out(tmp);
  if (!out) fail(path, "cannot open " + tmp + " for writing (" + std::strerror(errno) + ")");
  char ut[96];
  std::snprintf(ut, sizeof ut, "%.2f, %.2f, %.2f uT", file.offset.x() * 1e6, file.offset.y() * 1e6,
                file.offset.z() * 1e6);
  out << "# The magnetometer's hard-iron offset, device frame [T] (" << ut << "): " << source
      << ".\n# The fusion nodes' parameter heading/mag_offset: ./pdr launch pdr.launch "
         "mag_offset_file:=THIS_FILE;\n# ./pdr offline --mag-offset-file THIS_FILE.\n"
      << "heading:\n  mag_offset: " << listOf(file.offset) << "\n";
  if (!file.runs.empty()) {
    out << "# The runs' own offsets, oldest first; mag_offset is their median.\n"
        << "mag_offset_runs:\n";
    for (const Eigen::Vector3d& r : file.runs) out << "  - " << listOf(r) << "\n";
  }
  out.close();
  if (!out) {
    std::remove(tmp.c_str());
    fail(path, "write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    fail(path, "cannot replace it with " + tmp + " (" + why + ")");
  }
}

MagOffsetFile readMagOffsetFile(const std::string& path) {
  if (!std::ifstream(path).good()) fail(path, "cannot open the hard-iron offset file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    fail(path, "not YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!doc.IsMap()) fail(path, "expected 'heading: {mag_offset: [x, y, z]}' [T]");
  onlyKeys(path, doc, "", {"heading", "mag_offset_runs"});
  const YAML::Node heading = doc["heading"];
  if (!heading || !heading.IsMap()) fail(path, "field 'heading' is missing or not a map");
  onlyKeys(path, heading, "heading.", {"mag_offset"});
  const YAML::Node v = heading["mag_offset"];
  if (!v) fail(path, "field 'heading.mag_offset' is missing");
  MagOffsetFile file;
  file.offset = offsetOf(path, v, "heading.mag_offset");
  if (const YAML::Node runs = doc["mag_offset_runs"]) {
    if (!runs.IsSequence() || runs.size() == 0)
      fail(path, "field 'mag_offset_runs'" + lineOf(runs) + " is not a list of offsets");
    for (std::size_t k = 0; k < runs.size(); ++k)
      file.runs.push_back(offsetOf(path, runs[k], "mag_offset_runs[" + std::to_string(k) + "]"));
  }
  return file;
}

}  // namespace calibration
}  // namespace pdr_fusion
