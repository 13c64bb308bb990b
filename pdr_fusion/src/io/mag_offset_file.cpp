#include "pdr_fusion/calibration/mag_offset_file.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace pdr_fusion {
namespace calibration {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string lineOf(const YAML::Node& n) {
  return " (line " + std::to_string(n.Mark().line + 1) + ")";
}

// The only key of a map: `key`; another one is named with its line.
void onlyKey(const std::string& path, const YAML::Node& map, const std::string& where,
             const std::string& key) {
  for (const auto& kv : map) {
    if (kv.first.Scalar() != key)
      fail(path, "field '" + where + kv.first.Scalar() + "'" + lineOf(kv.first) +
                     " is not one this file holds (heading.mag_offset only)");
  }
}

}  // namespace

void writeMagOffsetFile(const std::string& path, const Eigen::Vector3d& offset,
                        const std::string& source) {
  // Written beside the file, then renamed over it: a reader (a node starting, rosparam load)
  // sees the old file or the new one, never part of one.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::ofstream out(tmp);
  if (!out) fail(path, "cannot open " + tmp + " for writing (" + std::strerror(errno) + ")");
  char line[160];
  std::snprintf(line, sizeof line, "  mag_offset: [%.6e, %.6e, %.6e]\n", offset.x(), offset.y(),
                offset.z());
  char ut[96];
  std::snprintf(ut, sizeof ut, "%.2f, %.2f, %.2f uT", offset.x() * 1e6, offset.y() * 1e6,
                offset.z() * 1e6);
  out << "# The magnetometer's hard-iron offset, device frame [T] (" << ut << "): " << source
      << ".\n# The fusion nodes' parameter heading/mag_offset: ./pdr launch pdr.launch "
         "mag_offset_file:=THIS_FILE;\n# ./pdr offline --mag-offset-file THIS_FILE.\n"
      << "heading:\n"
      << line;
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

Eigen::Vector3d readMagOffsetFile(const std::string& path) {
  if (!std::ifstream(path).good()) fail(path, "cannot open the hard-iron offset file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    fail(path, "not YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!doc.IsMap()) fail(path, "expected 'heading: {mag_offset: [x, y, z]}' [T]");
  onlyKey(path, doc, "", "heading");
  const YAML::Node heading = doc["heading"];
  if (!heading || !heading.IsMap()) fail(path, "field 'heading' is missing or not a map");
  onlyKey(path, heading, "heading.", "mag_offset");
  const YAML::Node v = heading["mag_offset"];
  if (!v) fail(path, "field 'heading.mag_offset' is missing");
  if (!v.IsSequence() || v.size() != 3)
    fail(path, "field 'heading.mag_offset'" + lineOf(v) + " is not a list of 3 numbers");
  Eigen::Vector3d offset;
  for (int i = 0; i < 3; ++i) {
    try {
      offset(i) = v[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(path,
           "field 'heading.mag_offset'" + lineOf(v) + ": '" + v[i].Scalar() + "' is not a number");
    }
    if (!std::isfinite(offset(i)))
      fail(path, "field 'heading.mag_offset'" + lineOf(v) + " is not finite");
    if (std::abs(offset(i)) > kMaxMagOffset)
      fail(path, "field 'heading.mag_offset'" + lineOf(v) + ": " + v[i].Scalar() +
                     " T is beyond any magnetometer's range (the file is in tesla, not uT)");
  }
  return offset;
}

}  // namespace calibration
}  // namespace pdr_fusion
