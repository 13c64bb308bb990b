// The map_server map format's meaning, ROS-free: the YAML metadata and the rule that turns image
// pixels into occupancy values. Reading files lives in pdr_localization_io (io/map_io.h).
//
// Pixel rule (ROS map_server image_loader, reproduced, not approximated):
// - A pixel's value x is the mean of its channels. In trinary mode, or when the image has no alpha
//   channel, every channel is averaged (so in trinary mode alpha is averaged in with the colour);
//   in scale and raw mode an image with alpha averages the colour channels only.
// - negate: x := 255 - x.
// - raw: the cell value is x truncated to an integer, stored as a signed byte (128..255 wrap to
//   -128..-1, as map_server's int -> int8 store does).
// - otherwise p = (255 - x) / 255; p > occupied_thresh -> 100; p < free_thresh -> 0; else in
// trinary
//   mode, or when alpha == 0 (fully transparent), -1; else (scale) 1 + 98 (p - free) / (occ - free)
//   truncated.
// - Row order: the image's top row is the grid's highest row (y grows upwards).
// Deviation: map_server averages the palette *indices* of palette images (SDL keeps them 8-bit
// indexed); here palette images are expanded to their colours first, which is what such an image
// shows. Grey images are one channel, grey+alpha are expanded to RGBA as SDL_image does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {

enum class MapMode { kTrinary, kScale, kRaw };

// Parses "trinary" / "scale" / "raw"; returns false on anything else.
bool parseMapMode(const std::string& text, MapMode* mode);
const char* mapModeName(MapMode mode);

struct MapMetadata {
  std::string image;        // image path as written in the YAML
  std::string image_path;   // resolved path (relative paths are relative to the YAML's folder)
  double resolution = 0.0;  // [m / pixel]
  double origin_x = 0.0;    // [m] world pose of the lower-left pixel
  double origin_y = 0.0;    // [m]
  double origin_yaw = 0.0;  // [rad]
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// An 8-bit image, rows top to bottom, channels interleaved: 1 (grey), 3 (RGB) or 4 (RGBA).
struct RasterImage {
  int width = 0;
  int height = 0;
  int channels = 1;
  bool has_alpha = false;  // true for 4 channels
  std::vector<uint8_t> pixels;
  uint8_t at(int x, int y_from_top, int c) const {
    return pixels[(static_cast<std::size_t>(y_from_top) * width + x) * channels + c];
  }
};

// Composites an image with alpha over an opaque grey background (out = a c + (1 - a) bg, rounded)
// and drops the alpha channel; images without alpha are returned unchanged. NOT map_server's rule
// (which averages alpha in, trinary, or marks transparent pixels unknown, scale): for floor-plan
// images whose transparent pixels mean "nothing drawn here" (see the README's maps section).
RasterImage flattenAlpha(const RasterImage& image, uint8_t background = 255);

// How many pixels have alpha 0 (none without an alpha channel).
std::size_t countTransparent(const RasterImage& image);

// The occupancy value map_server gives a pixel (see the rule above).
int8_t pixelOccupancy(const uint8_t* pixel, int channels, bool has_alpha, const MapMetadata& meta);

// The whole image as an occupancy grid with the metadata's resolution and origin.
// Throws std::invalid_argument on an empty image or a non-positive resolution.
OccupancyGrid occupancyFromImage(const RasterImage& image, const MapMetadata& meta);

}  // namespace pdr_localization
