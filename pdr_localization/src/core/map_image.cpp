#include "pdr_localization/map_image.h"

#include <stdexcept>

namespace pdr_localization {

bool parseMapMode(const std::string& text, MapMode* mode) {
  if (text == "trinary") {
    *mode = MapMode::kTrinary;
  } else if (text == "scale") {
    *mode = MapMode::kScale;
  } else if (text == "raw") {
    *mode = MapMode::kRaw;
  } else {
    return false;
  }
  return true;
}

const char* mapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "?";
}

int8_t pixelOccupancy(const uint8_t* pixel, int channels, bool has_alpha, const MapMetadata& meta) {
  const int averaged = (meta.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;
  int sum = 0;
  for (int k = 0; k < averaged; ++k) sum += pixel[k];
  double x = sum / static_cast<double>(averaged);
  const int alpha = channels == 1 ? 1 : pixel[channels - 1];
  if (meta.negate) x = 255.0 - x;
  if (meta.mode == MapMode::kRaw) {
    const int v = static_cast<int>(x);
    return static_cast<int8_t>(v > 127 ? v - 256 : v);
  }
  const double p = (255.0 - x) / 255.0;
  if (p > meta.occupied_thresh) return OccupancyGrid::kOccupied;
  if (p < meta.free_thresh) return OccupancyGrid::kFree;
  if (meta.mode == MapMode::kTrinary || alpha < 1) return OccupancyGrid::kUnknown;
  const double ratio = (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return static_cast<int8_t>(static_cast<int>(1.0 + 98.0 * ratio));
}

std::size_t countTransparent(const RasterImage& image) {
  if (!image.has_alpha) return 0;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k)
    count += image.pixels[k * image.channels + image.channels - 1] == 0;
  return count;
}

RasterImage flattenAlpha(const RasterImage& image, uint8_t background) {
  if (!image.has_alpha) return image;
  RasterImage out;
  out.width = image.width;
  out.height = image.height;
  out.channels = image.channels - 1;
  out.has_alpha = false;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  out.pixels.resize(n * out.channels);
  for (std::size_t k = 0; k < n; ++k) {
    const uint8_t* px = &image.pixels[k * image.channels];
    const int a = px[image.channels - 1];
    for (int c = 0; c < out.channels; ++c) {
      out.pixels[k * out.channels + c] =
          static_cast<uint8_t>((a * px[c] + (255 - a) * background + 127) / 255);
    }
  }
  return out;
}

OccupancyGrid occupancyFromImage(const RasterImage& image, const MapMetadata& meta) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("occupancyFromImage: empty image");
  }
  GridInfo info;
  info.width = image.width;
  info.height = image.height;
  info.resolution = meta.resolution;
  info.origin_x = meta.origin_x;
  info.origin_y = meta.origin_y;
  info.origin_yaw = meta.origin_yaw;
  OccupancyGrid grid(info);
  for (int r = 0; r < image.height; ++r) {
    const int j = image.height - 1 - r;  // top image row = highest grid row
    for (int i = 0; i < image.width; ++i) {
      const uint8_t* px =
          &image.pixels[(static_cast<std::size_t>(r) * image.width + i) * image.channels];
      grid.set(i, j, pixelOccupancy(px, image.channels, image.has_alpha, meta));
    }
  }
  return grid;
}

}  // namespace pdr_localization
