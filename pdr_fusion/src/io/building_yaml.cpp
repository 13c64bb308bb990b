#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "pdr_fusion/building/building_file.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace building {
namespace {

// The document's fields by name, each checked against the known ones and given once.
class Fields {
 public:
  Fields(const std::string& path, const YAML::Node& doc) : path_(path) {
    static const std::set<std::string> known = {
        "walks",         "placement",           "step_method",          "step_model",
        "step_constant", "step_scale",          "step_scale_p10",       "step_scale_p90",
        "scale_walks",   "heading_offset_mean", "heading_offset_sigma", "rotation_deviation_median",
        "mag_north_yaw", "mag_north_spread",    "field_walks",          "mag_sigma",
        "mag_hard_iron"};
    for (const auto& kv : doc) {
      const std::string key = kv.first.Scalar();
      const std::string line = std::to_string(kv.first.Mark().line + 1);
      // yaml-cpp keeps a repeated key and answers with the first: the later value would be
      // ignored.
      if (nodes_.count(key)) fail(key, "is given twice (again at line " + line + ")");
      if (!known.count(key)) fail(key, "is not a building.yaml field (line " + line + ")");
      nodes_[key] = kv.second;
    }
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw BuildingFileError(path_ + ": field '" + field + "' " + what);
  }
  bool has(const std::string& field) const { return nodes_.count(field) > 0; }
  const YAML::Node& node(const std::string& field) const {
    const auto it = nodes_.find(field);
    if (it == nodes_.end()) fail(field, "is missing");
    return it->second;
  }
  std::string text(const std::string& field) const {
    const YAML::Node& n = node(field);
    if (!n.IsScalar() || n.Scalar().empty()) fail(field, "is not a word" + at(n));
    return n.Scalar();
  }
  // A finite number within [lo, hi] (lo excluded when open_lo).
  double number(const std::string& field, double lo, double hi, bool open_lo = false) const {
    const YAML::Node& n = node(field);
    double v = NAN;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "is not a number" + at(n));
    }
    if (!std::isfinite(v)) fail(field, "is not finite" + at(n));
    if (v < lo || v > hi || (open_lo && v == lo)) {
      char range[96];
      std::snprintf(range, sizeof range, " is outside %c%.6g, %.6g]", open_lo ? '(' : '[', lo, hi);
      fail(field, "= " + n.Scalar() + range + at(n));
    }
    return v;
  }
  std::size_t count(const std::string& field, double lo) const {
    const double v = number(field, lo, 1e9);
    if (v != std::floor(v)) fail(field, "= " + node(field).Scalar() + " is not a whole number");
    return static_cast<std::size_t>(v);
  }

 private:
  static std::string at(const YAML::Node& n) {
    return " (line " + std::to_string(n.Mark().line + 1) + ")";
  }
  std::string path_;
  std::map<std::string, YAML::Node> nodes_;
};

}  // namespace

bool isMagHardIronMode(const std::string& mode) {
  return mode == "none" || mode == "walk" || mode == "running";
}

BuildingFile readBuildingYaml(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw BuildingFileError(path + ": is a folder, not a building file");
  std::ifstream in(path);
  if (!in) throw BuildingFileError(path + ": cannot open the building file");
  YAML::Node doc;
  try {
    doc = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw BuildingFileError(path + ": bad YAML at line " + std::to_string(e.mark.line + 1) + ": " +
                            e.msg);
  }
  if (!doc.IsMap()) throw BuildingFileError(path + ": bad YAML: not a mapping of fields");
  const Fields f(path, doc);
  BuildingFile b;
  BuildingConstants& c = b.constants;
  c.walks = f.count("walks", 2);
  b.placement = f.text("placement");
  if (b.placement != "waist" && b.placement != "handheld")
    f.fail("placement", "= '" + b.placement + "' is not waist or handheld");
  b.step_method = f.text("step_method");
  try {
    stepMethodFromString(b.step_method, path + ": field 'step_method'");
  } catch (const ConfigError& e) {
    throw BuildingFileError(e.what());
  }
  b.step_model = f.text("step_model");
  if (b.step_model != "kim" && b.step_model != "weinberg" && b.step_model != "constant" &&
      b.step_model != "height")
    f.fail("step_model", "= '" + b.step_model + "' is not kim, weinberg, constant or height");
  b.step_constant = f.number("step_constant", 0.0, 10.0, true);
  c.step_scale = f.number("step_scale", 0.0, 100.0, true);
  c.heading_offset_mean = f.number("heading_offset_mean", -M_PI, M_PI);
  c.heading_offset_sigma = f.number("heading_offset_sigma", 0.0, M_PI, true);
  b.has_field = f.has("mag_north_yaw");
  if (b.has_field) {
    c.mag_north_yaw = f.number("mag_north_yaw", -M_PI, M_PI);
    b.mag_sigma = f.number("mag_sigma", 0.0, 10.0, true);
  } else if (f.has("mag_sigma")) {
    f.fail("mag_sigma", "is given without mag_north_yaw");
  } else {
    c.mag_north_yaw = c.mag_north_spread = NAN;
  }
  if (f.has("mag_hard_iron")) {
    b.mag_hard_iron = f.text("mag_hard_iron");
    if (!isMagHardIronMode(b.mag_hard_iron))
      f.fail("mag_hard_iron", "= '" + b.mag_hard_iron + "' is not " + kMagHardIronModes);
  }
  if (f.has("step_scale_p10")) c.step_scale_p10 = f.number("step_scale_p10", 0.0, 100.0);
  if (f.has("step_scale_p90")) c.step_scale_p90 = f.number("step_scale_p90", 0.0, 100.0);
  if (f.has("scale_walks")) c.scale_walks = f.count("scale_walks", 1);
  if (f.has("rotation_deviation_median"))
    c.rotation_deviation_median = f.number("rotation_deviation_median", 0.0, M_PI);
  if (f.has("mag_north_spread")) c.mag_north_spread = f.number("mag_north_spread", 0.0, M_PI);
  if (f.has("field_walks")) c.field_walks = f.count("field_walks", 0);
  return b;
}

void writeBuildingYaml(const std::string& path, const BuildingFile& b) {
  const BuildingConstants& c = b.constants;
  std::ofstream out(path);
  if (!out) throw BuildingFileError(path + ": cannot create the building file");
  char text[2048];
  std::snprintf(
      text, sizeof text,
      "# The building's constants from %zu surveyed walks (pdr_fit_building); pdr_offline "
      "--building and the nodes' ~building_file (roslaunch building:=) read them.\n"
      "walks: %zu\n"
      "placement: %s\n"
      "step_method: %s\n"
      "step_model: %s\n"
      "step_constant: %.17g  # the model's default x step_scale\n"
      "step_scale: %.17g  # median least-squares track scale of %zu walks\n"
      "step_scale_p10: %.17g\n"
      "step_scale_p90: %.17g\n"
      "scale_walks: %zu\n"
      "heading_offset_mean: %.17g  # [rad] map yaw - magnetic start heading, circular mean\n"
      "heading_offset_sigma: %.17g  # [rad] circular standard deviation over the walks (at least "
      "0.5 deg / sqrt(12))\n"
      "rotation_deviation_median: %.17g  # [rad] median |rotation - mean|\n"
      "mag_hard_iron: %s  # none: the field as recorded; walk: each walk's own offset removed; "
      "running: the pipeline's running estimate\n",
      c.walks, c.walks, b.placement.c_str(), b.step_method.c_str(), b.step_model.c_str(),
      b.step_constant, c.step_scale, c.scale_walks, c.step_scale_p10, c.step_scale_p90,
      c.scale_walks, c.heading_offset_mean, c.heading_offset_sigma, c.rotation_deviation_median,
      b.mag_hard_iron.c_str());
  out << text;
  if (b.has_field) {
    std::snprintf(text, sizeof text,
                  "mag_north_yaw: %.17g  # [rad] map yaw of the horizontal field, circular mean\n"
                  "mag_north_spread: %.17g  # [rad] circular standard deviation over the walks\n"
                  "field_walks: %zu\n"
                  "mag_sigma: %.17g  # [rad] per-step sigma of the field observation\n",
                  c.mag_north_yaw, c.mag_north_spread, c.field_walks, b.mag_sigma);
    out << text;
  }
  out.close();  // flushes: a full disk shows here
  if (!out) throw BuildingFileError(path + ": write failed");
}

}  // namespace building
}  // namespace pdr_fusion
