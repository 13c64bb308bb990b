#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace io {
namespace {

// The share of the grid's cells that are walls (100).
double occupiedShare(const OccupancyGrid& grid) {
  std::size_t n = 0;
  for (const int8_t v : grid.data()) n += v == OccupancyGrid::kOccupied;
  return grid.data().empty() ? 0.0 : static_cast<double>(n) / grid.data().size();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw MapError(path + ": " + what);
}

YAML::Node required(const YAML::Node& doc, const std::string& path, const char* field) {
  const YAML::Node n = doc[field];
  if (!n) fail(path, std::string("field '") + field + "' is missing");
  return n;
}

double readDouble(const YAML::Node& n, const std::string& path, const std::string& field) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(path, "field '" + field + "' is not finite");
    return v;
  } catch (const YAML::Exception&) {
    fail(path,
         "field '" + field + "' is not a number (line " + std::to_string(n.Mark().line + 1) + ")");
  }
}

std::string dirName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

MapMetadata readMapYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open map file");
  // yaml-cpp reads a folder through a stream that throws std::ios_base::failure, naming no file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, not a map file");
  YAML::Node doc;
  try {
    doc = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    fail(path, "bad YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!doc.IsMap()) fail(path, "bad YAML: the document is not a mapping of fields");
  // yaml-cpp keeps a repeated key and answers with the first: the later value would be ignored.
  std::set<std::string> seen;
  for (const auto& kv : doc) {
    if (!seen.insert(kv.first.Scalar()).second)
      fail(path, "field '" + kv.first.Scalar() + "' is given twice (again at line " +
                     std::to_string(kv.first.Mark().line + 1) + ")");
  }
  MapMetadata meta;
  const YAML::Node image = required(doc, path, "image");
  try {
    meta.image = image.as<std::string>();
  } catch (const YAML::Exception&) {
    fail(path, "field 'image' is not a string");
  }
  if (meta.image.empty()) fail(path, "field 'image' is empty");
  meta.image_path = meta.image[0] == '/' ? meta.image : dirName(path) + "/" + meta.image;

  meta.resolution = readDouble(required(doc, path, "resolution"), path, "resolution");
  if (!(meta.resolution > 0.0)) {
    fail(path, "field 'resolution' must be > 0 m/pixel, got " + std::to_string(meta.resolution));
  }
  const YAML::Node origin = required(doc, path, "origin");
  if (!origin.IsSequence() || origin.size() != 3) {
    fail(path, "field 'origin' must be a list [x, y, yaw]");
  }
  meta.origin_x = readDouble(origin[0], path, "origin[0]");
  meta.origin_y = readDouble(origin[1], path, "origin[1]");
  meta.origin_yaw = readDouble(origin[2], path, "origin[2]");

  const YAML::Node negate = required(doc, path, "negate");
  {
    const std::string s = negate.IsScalar() ? negate.Scalar() : "";
    if (s == "0" || s == "false") {
      meta.negate = false;
    } else if (s == "1" || s == "true") {
      meta.negate = true;
    } else {
      fail(path, "field 'negate' must be 0 or 1, got '" + s + "'");
    }
  }
  meta.occupied_thresh =
      readDouble(required(doc, path, "occupied_thresh"), path, "occupied_thresh");
  meta.free_thresh = readDouble(required(doc, path, "free_thresh"), path, "free_thresh");
  if (meta.occupied_thresh < 0.0 || meta.occupied_thresh > 1.0) {
    fail(path, "field 'occupied_thresh' = " + std::to_string(meta.occupied_thresh) +
                   " is outside [0, 1]");
  }
  if (meta.free_thresh < 0.0 || meta.free_thresh > meta.occupied_thresh) {
    fail(path, "field 'free_thresh' = " + std::to_string(meta.free_thresh) +
                   " is outside [0, occupied_thresh]");
  }
  if (const YAML::Node mode = doc["mode"]) {
    const std::string s = mode.IsScalar() ? mode.Scalar() : "";
    if (!parseMapMode(s, &meta.mode)) {
      fail(path, "field 'mode' must be trinary, scale or raw, got '" + s + "'");
    }
  }
  return meta;
}

void writeMapYaml(const std::string& path, const MapMetadata& meta) {
  std::ofstream out(path);
  if (!out) fail(path, "cannot create file");
  out.precision(12);
  out << "image: " << meta.image << "\n"
      << "resolution: " << meta.resolution << "\n"
      << "origin: [" << meta.origin_x << ", " << meta.origin_y << ", " << meta.origin_yaw << "]\n"
      << "negate: " << (meta.negate ? 1 : 0) << "\n"
      << "occupied_thresh: " << meta.occupied_thresh << "\n"
      << "free_thresh: " << meta.free_thresh << "\n"
      << "mode: " << mapModeName(meta.mode) << "\n";
  out.close();  // flushes: a full disk shows here
  if (!out) fail(path, "write failed");
}

LoadedMap loadMap(const std::string& yaml_path, const LoadOptions& options) {
  const MapMetadata meta = readMapYaml(yaml_path);
  RasterImage image;
  try {
    image = readImage(meta.image_path);
  } catch (const MapError& e) {
    fail(yaml_path, std::string("field 'image': ") + e.what());
  }
  if (options.flatten_alpha) image = flattenAlpha(image);
  LoadedMap loaded{meta, occupancyFromImage(image, meta), {}};
  if (!options.flatten_alpha) {
    const std::string note = transparencyNote(image, loaded.grid, "flatten_alpha");
    if (!note.empty()) loaded.notes.push_back(meta.image_path + ": " + note);
  }
  return loaded;
}

std::string transparencyNote(const RasterImage& image, const OccupancyGrid& grid,
                             const std::string& option) {
  const double share = static_cast<double>(countTransparent(image)) /
                       (static_cast<double>(image.width) * static_cast<double>(image.height));
  // map_server reads a transparent pixel by its colour, which is often black ("nothing drawn"
  // stored as 0,0,0,0): the walkways of such a plan become walls without a word.
  if (!(share >= 0.01)) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "%.1f %% of the image's pixels are fully transparent and were read by their "
                "colour alone, as map_server does (the grid is %.1f %% occupied); if they mean "
                "\"nothing drawn\", composite them over white (",
                100.0 * share, 100.0 * occupiedShare(grid));
  return text + option + ")";
}

RasterImage gridToImage(const OccupancyGrid& grid) {
  RasterImage img;
  img.width = grid.width();
  img.height = grid.height();
  img.channels = 1;
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int r = 0; r < img.height; ++r) {
    const int j = img.height - 1 - r;
    for (int i = 0; i < img.width; ++i) {
      const int v = grid.at(i, j);
      uint8_t px = 205;
      if (v == 0) {
        px = 254;
      } else if (v >= 1 && v <= 100) {
        // map_saver's trinary thresholds (65 / 25) for intermediate values.
        px = v >= 65 ? 0 : (v <= 25 ? 254 : 205);
      }
      img.pixels[static_cast<std::size_t>(r) * img.width + i] = px;
    }
  }
  return img;
}

}  // namespace io
}  // namespace pdr_localization
