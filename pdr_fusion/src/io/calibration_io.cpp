#include "pdr_fusion/calibration/calibration_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <vector>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/text_table.h"

namespace pdr_fusion {
namespace calibration {
namespace {

using pdr_driver::TableFormat;
using pdr_driver::TextTable;

CalibrationError badFile(const std::string& message) {
  return makeError(CalibrationErrorCode::kBadFile, message);
}

CalibrationError fileError(const std::string& path, const std::string& what) {
  return badFile(path + ": " + what);
}

// A folder would read as an empty YAML file (the recordings: pdr_driver::text::openError).
bool isFolder(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

// A recording's table: cells split by commas as std::getline splits them (no quotes, names as
// written) or by runs of white space (IMU-TK), '#' comments, errors "<path>: line <n>: ...".
TableFormat recordingFormat(TableFormat::Separator separator) {
  TableFormat f = TableFormat::plainCsv(TableFormat::Wording::kHarness);
  f.separator = separator;
  f.comment_lines = true;
  f.same_width = false;  // the width error is worded below
  return f;
}

// The rows of `table`, its columns named (the time first), each passed to `sample` as numbers in
// file order; "" or the error: a row not as wide as the columns ("expected 4 fields (time x y
// z), got 3", `noun` and `listing`), a cell not a finite number in the text readers' syntax
// (pdr_driver/decimal_number.h: nan, inf, overflow, "1." left by a cut file and hexadecimal
// refused: a sample holding one would enter the fit), a time going back (a spliced or reordered
// file: the detectors and the gyro's integration take the samples in file order), no row.
std::string readSamples(const std::string& path, TextTable& table, const std::string& noun,
                        const std::string& listing,
                        const std::function<void(const std::vector<double>&)>& sample) {
  const std::vector<std::string> names = table.header();
  std::vector<double> v(names.size());
  double previous = -INFINITY;
  std::size_t samples = 0;
  for (; table.next(); ++samples) {
    if (table.width() != names.size()) {
      table.fail("expected " + std::to_string(names.size()) + " " + noun + "s (" + listing +
                 "), got " + std::to_string(table.width()));
      return table.error();
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!pdr_driver::text::toDouble(table.cell(names[k]), v[k])) {
        table.fail(noun + " " + names[k] + " is not a finite number: '" +
                   pdr_driver::printable(table.cell(names[k]), pdr_driver::kQuotedBytes) + "'");
        return table.error();
      }
    }
    if (v[0] < previous) {
      std::ostringstream m;
      m.precision(12);
      m << "time " << v[0] << " s goes back (the sample before it is at " << previous << " s)";
      table.fail(m.str());
      return table.error();
    }
    previous = v[0];
    sample(v);
  }
  return samples == 0 ? path + ": no samples" : "";
}

void emitVector(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z()
      << YAML::EndSeq;
}

}  // namespace

Outcome<TriadSeries> readImuTkFile(const std::string& path) {
  std::ifstream in(path);
  const std::string open = pdr_driver::text::openError(path, in);
  if (!open.empty()) return badFile(open);
  TextTable table(in, path, recordingFormat(TableFormat::Separator::kWhiteSpace));
  table.setHeader({"time", "x", "y", "z"});
  TriadSeries out;
  const std::string error =
      readSamples(path, table, "field", "time x y z", [&out](const std::vector<double>& v) {
        out.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3])});
      });
  if (!error.empty()) return badFile(error);
  return out;
}

Outcome<ImuRecording> readImuCsvFile(const std::string& path) {
  static const std::vector<std::string> kColumns = {"t", "ax", "ay", "az", "gx", "gy", "gz"};
  std::ifstream in(path);
  const std::string open = pdr_driver::text::openError(path, in);
  if (!open.empty()) return badFile(open);
  TableFormat format = recordingFormat(TableFormat::Separator::kComma);
  format.header_optional = true;
  TextTable table(in, path, format);
  // An empty file, or a header with a name twice: not the columns below.
  if (!table.readHeader(path + ": no samples") && table.header().empty())
    return badFile(table.error());
  // The columns are read by position: a header names them in their order.
  if (!table.header().empty() && table.header() != kColumns) {
    std::string line;
    for (std::size_t k = 0; k < table.header().size(); ++k)
      line += (k ? "," : "") + table.header()[k];
    table.fail("header must be t,ax,ay,az,gx,gy,gz, got '" +
               pdr_driver::printable(line, pdr_driver::kQuotedBytes) + "'");
    return badFile(table.error());
  }
  table.setHeader(kColumns);
  ImuRecording rec;
  const std::string error = readSamples(
      path, table, "column", "t,ax,ay,az,gx,gy,gz", [&rec](const std::vector<double>& v) {
        rec.accel.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3])});
        rec.gyro.push_back({v[0], Eigen::Vector3d(v[4], v[5], v[6])});
      });
  if (!error.empty()) return badFile(error);
  return rec;
}

Outcome<bool> writeCalibrationSection(const std::string& path, const std::string& section,
                                      const TriadCalibration& c, const CalibrationFileInfo& info) {
  YAML::Node root;
  if (isFolder(path)) return fileError(path, "is a folder, not a file");
  {
    std::ifstream probe(path);
    if (probe) {
      try {
        root = YAML::LoadFile(path);
      } catch (const YAML::Exception& e) {
        return fileError(path, std::string("exists but is not valid YAML (") + e.what() +
                                   "); not overwriting it");
      }
      if (!root.IsNull() && !root.IsMap())
        return fileError(path, "exists but is not a YAML map; not overwriting it");
    }
  }
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::Comment(
             "Sensor calibration (pdr_calibrate): y = K T u + b, applied as u = T^-1 K^-1 (y - b)")
      << YAML::Newline
      << YAML::Comment(
             "K = diag(scale), T = [[1,0,0],[az,1,0],[-ay,ax,1]] with "
             "nonorthogonality = [ax, ay, az] rad");
  out << YAML::BeginMap;
  bool written = false;
  auto emitSection = [&]() {
    out << YAML::Key << section << YAML::Value << YAML::BeginMap;
    emitVector(out, "scale", c.model.scale);
    emitVector(out, "bias", c.model.bias);
    emitVector(out, "nonorthogonality", c.model.nonorthogonality);
    emitVector(out, "scale_stddev", c.scale_stddev);
    emitVector(out, "bias_stddev", c.bias_stddev);
    emitVector(out, "nonorthogonality_stddev", c.nonorthogonality_stddev);
    out << YAML::Key << "residual_rms_before" << YAML::Value << c.residual_rms_before;
    out << YAML::Key << "residual_rms_after" << YAML::Value << c.residual_rms_after;
    out << YAML::Key << "intervals_used" << YAML::Value << c.intervals_used;
    out << YAML::Key << "intervals_rejected" << YAML::Value << c.intervals_rejected;
    out << YAML::Key << "method" << YAML::Value << info.method;
    out << YAML::Key << "reference" << YAML::Value << c.reference;
    out << YAML::Key << "residual_unit" << YAML::Value << info.residual_unit;
    out << YAML::Key << "residual_before_reference" << YAML::Value << c.before_reference;
    if (!c.per_interval.empty()) {
      // [t_begin, t_end] of every interval used, in the recording's time base [s], so that any
      // program can apply the model to the same samples and find residual_rms_after again.
      out << YAML::Key << "intervals" << YAML::Value << YAML::BeginSeq;
      for (const IntervalResidual& r : c.per_interval) {
        out << YAML::Flow << YAML::BeginSeq << r.t_begin << r.t_end << YAML::EndSeq;
      }
      out << YAML::EndSeq;
    }
    if (c.frame_rotation.squaredNorm() > 0.0) {
      emitVector(out, "frame_rotation", c.frame_rotation);
      emitVector(out, "frame_rotation_stddev", c.frame_rotation_stddev);
    }
    out << YAML::EndMap;
    written = true;
  };
  if (root.IsMap()) {
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (key == section) {
        emitSection();
      } else {
        out << YAML::Key << key << YAML::Value << kv.second;
      }
    }
  }
  if (!written) emitSection();
  out << YAML::EndMap;
  if (!out.good()) return fileError(path, std::string("YAML emitter: ") + out.GetLastError());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) return fileError(path, "cannot write " + tmp);
    f << out.c_str() << "\n";
    f.close();  // flushes: a full disk shows here, before the rename replaces the file
    if (!f) {
      std::remove(tmp.c_str());
      return fileError(path, "write to " + tmp + " failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    return fileError(path, "cannot replace the file");
  return true;
}

namespace {

// The first key of `node` (or of a map inside it) given a second time, as "section.key: given
// twice (again at line N)"; "" when none is. yaml-cpp keeps both and answers with the first: the
// later value would be ignored.
std::string repeatedKey(const YAML::Node& node, const std::string& prefix) {
  if (!node.IsMap()) return "";
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.Scalar();
    if (!seen.insert(key).second)
      return key + ": given twice (again at line " + std::to_string(kv.first.Mark().line + 1) + ")";
    std::string inner = repeatedKey(kv.second, key + ".");
    if (!inner.empty()) return inner;
  }
  return "";
}

Outcome<YAML::Node> loadYamlFile(const std::string& path) {
  // yaml-cpp reads a folder through a stream that throws std::ios_base::failure, not its own
  // exception: the file would stop the program instead of being named.
  if (isFolder(path)) return fileError(path, "is a folder, not a file");
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const std::string repeated = repeatedKey(root, "");
    if (!repeated.empty()) return fileError(path, repeated);
    return root;
  } catch (const YAML::BadFile&) {
    return fileError(path, "cannot open for reading");
  } catch (const YAML::Exception& e) {
    return fileError(path, std::string("not valid YAML: ") + e.what());
  }
}

Outcome<YAML::Node> loadSectionNode(const std::string& path, const std::string& section) {
  Outcome<YAML::Node> loaded = loadYamlFile(path);
  if (!loaded) return loaded;
  const YAML::Node& root = loaded.value();
  if (!root.IsMap()) return fileError(path, "expected a map with an '" + section + "' section");
  const YAML::Node node = root[section];
  if (!node) return fileError(path, "no '" + section + "' section");
  if (!node.IsMap()) return fileError(path, section + ": expected a map");
  return node;
}

Outcome<Eigen::Vector3d> vectorField(const std::string& path, const std::string& section,
                                     const YAML::Node& node, const char* key) {
  const std::string where = section + "." + key;
  const YAML::Node v = node[key];
  if (!v) return fileError(path, where + ": missing");
  if (!v.IsSequence() || v.size() != 3)
    return fileError(path, where + ": expected a list of 3 numbers");
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    try {
      out[k] = v[k].as<double>();
    } catch (const YAML::Exception&) {
      return fileError(path, where + "[" + std::to_string(k) + "]: not a number ('" +
                                 v[k].as<std::string>("?") + "')");
    }
    if (!std::isfinite(out[k]))
      return fileError(path, where + "[" + std::to_string(k) + "]: not finite");
  }
  return out;
}

}  // namespace

Outcome<SensorErrorModel> loadCalibrationSection(const std::string& path,
                                                 const std::string& section) {
  const Outcome<YAML::Node> node = loadSectionNode(path, section);
  if (!node.ok()) return node.error();
  SensorErrorModel m;
  const auto scale = vectorField(path, section, node.value(), "scale");
  if (!scale.ok()) return scale.error();
  const auto bias = vectorField(path, section, node.value(), "bias");
  if (!bias.ok()) return bias.error();
  const auto angles = vectorField(path, section, node.value(), "nonorthogonality");
  if (!angles.ok()) return angles.error();
  for (int k = 0; k < 3; ++k) {
    if (scale.value()[k] == 0.0)
      return fileError(path,
                       section + ".scale[" + std::to_string(k) + "]: zero (K must be invertible)");
    if (std::abs(angles.value()[k]) >= 0.5)
      return fileError(path, section + ".nonorthogonality[" + std::to_string(k) +
                                 "]: " + std::to_string(angles.value()[k]) +
                                 " rad; small angles (|alpha| < 0.5 rad) expected");
  }
  m.scale = scale.value();
  m.bias = bias.value();
  m.nonorthogonality = angles.value();
  return m;
}

Outcome<ImuCalibration> loadCalibrationFile(const std::string& path) {
  const Outcome<YAML::Node> loaded = loadYamlFile(path);
  if (!loaded) return loaded.error();
  const YAML::Node& root = loaded.value();
  if (!root.IsMap() || (!root["accelerometer"] && !root["gyroscope"]))
    return fileError(path, "neither an 'accelerometer' nor a 'gyroscope' section");
  ImuCalibration out;
  if (root["accelerometer"]) {
    auto a = loadCalibrationSection(path, "accelerometer");
    if (!a.ok()) return a.error();
    out.accelerometer = a.value();
  }
  if (root["gyroscope"]) {
    auto g = loadCalibrationSection(path, "gyroscope");
    if (!g.ok()) return g.error();
    out.gyroscope = g.value();
    auto r = loadFrameRotation(path, "gyroscope");
    if (!r.ok()) return r.error();
    out.gyro_frame_rotation = r.value();
  }
  return out;
}

std::vector<std::string> applyCalibration(const ImuCalibration& calibration,
                                          PipelineConfig& config) {
  std::vector<std::string> missing;
  if (calibration.accelerometer) {
    config.accel_calibration = *calibration.accelerometer;
  } else {
    missing.push_back("accelerometer");
  }
  if (calibration.gyroscope) {
    config.gyro_calibration = *calibration.gyroscope;
    config.gyro_frame_rotation =
        calibration.gyro_frame_rotation.value_or(Eigen::Vector3d::Zero().eval());
  } else {
    missing.push_back("gyroscope");
  }
  return missing;
}

Outcome<std::optional<Eigen::Vector3d>> loadFrameRotation(const std::string& path,
                                                          const std::string& section) {
  const Outcome<YAML::Node> node = loadSectionNode(path, section);
  if (!node.ok()) return node.error();
  if (!node.value()["frame_rotation"]) return std::optional<Eigen::Vector3d>();
  const auto v = vectorField(path, section, node.value(), "frame_rotation");
  if (!v.ok()) return v.error();
  return std::optional<Eigen::Vector3d>(v.value());
}

}  // namespace calibration
}  // namespace pdr_fusion
