// Reading and writing maps: map_server YAML + PGM/PNG, OctoMap .bt/.ot buildings sliced per floor.
// Every error is a MapError whose message names the file and, where it applies, the field.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_localization/map_image.h"
#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {
namespace io {

class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// PGM (P2 ascii / P5 binary, maxval 1..65535, scaled to 0..255 as SDL_image does) or PNG (any
// colour type and depth; see map_image.h for the channel layout), chosen by the file's magic bytes.
RasterImage readImage(const std::string& path);
RasterImage readPgm(const std::string& path);
RasterImage readPng(const std::string& path);
void writePgm(const std::string& path, const RasterImage& image);  // 1 channel, P5
void writePng(const std::string& path, const RasterImage& image);  // 1, 3 or 4 channels

// The map_server YAML: required image, resolution (> 0), origin [x, y, yaw], negate (0/1 or
// false/true), occupied_thresh and free_thresh (0 <= free <= occupied <= 1); optional mode
// (trinary (default), scale, raw). image_path is resolved relative to the YAML's folder.
MapMetadata readMapYaml(const std::string& yaml_path);
void writeMapYaml(const std::string& yaml_path, const MapMetadata& meta);

struct LoadedMap {
  MapMetadata meta;
  OccupancyGrid grid;
  // What a user should know about the result, e.g. that most of the image is transparent and
  // map_server's rule made those pixels walls (see LoadOptions::flatten_alpha).
  std::vector<std::string> notes;
};
struct LoadOptions {
  // Composite transparent pixels over white before applying the map_server rule (see
  // flattenAlpha); false = map_server's exact behaviour.
  bool flatten_alpha = false;
};
LoadedMap loadMap(const std::string& yaml_path, const LoadOptions& options = LoadOptions());

// What loadMap notes about an image of which 1 % or more is fully transparent and was read by
// colour alone (`grid` made from it without flattening), naming `option` as the remedy; empty
// otherwise. pdr_make_map says the same of its --image (its PGM keeps no alpha to flatten later).
std::string transparencyNote(const RasterImage& image, const OccupancyGrid& grid,
                             const std::string& option);

// A grid as map_saver writes it: free 254, occupied 0, unknown 205 (grey, one channel).
RasterImage gridToImage(const OccupancyGrid& grid);

// ---- OctoMap buildings ----
// A floor: the horizontal slab [z_min, z_max) [m] of the building's octree, flattened. A cell is
// occupied when any occupied voxel of the slab lies over it, free when only free voxels do, unknown
// when no voxel does. The grid covers the octree's x-y bounding box at the tree's resolution.
OccupancyGrid sliceOctomap(const std::string& path, double z_min, double z_max);

// Stacks floor plans into an octree: floor k's cells occupy z in [base_k, base_k + height_k)
// (base_0 = 0, base_{k+1} = base_k + height_k) when occupied, and the voxel layer at base_k is
// free over its free cells. Every floor must have the same resolution and origin. .bt writes the
// binary (maximum-likelihood) format, .ot the full format.
void writeOctomapBuilding(const std::string& path, const std::vector<OccupancyGrid>& floors,
                          const std::vector<double>& floor_heights);

// Either a map_server YAML (.yaml/.yml) or an OctoMap (.bt/.ot) slice [z_min, z_max). The
// YAML's notes (LoadedMap::notes) are appended to *notes when given.
OccupancyGrid loadAnyMap(const std::string& path, double z_min = 0.0, double z_max = 2.0,
                         const LoadOptions& options = LoadOptions(),
                         std::vector<std::string>* notes = nullptr);

}  // namespace io
}  // namespace pdr_localization
