#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw MapError(path + ": " + what);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::unique_ptr<octomap::OcTree> readTree(const std::string& path) {
  // A folder opens as a stream on Linux; octomap's reader would then print its own complaint.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, not an OctoMap file");
  {
    std::ifstream probe(path);
    if (!probe) fail(path, "cannot open OctoMap file");
  }
  if (endsWith(path, ".bt")) {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path)) fail(path, "unreadable OctoMap binary (.bt) file");
    return tree;
  }
  if (endsWith(path, ".ot")) {
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(path));
    if (!abstract) fail(path, "unreadable OctoMap (.ot) file");
    auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
    if (!tree) fail(path, "OctoMap tree type '" + abstract->getTreeType() + "' is not OcTree");
    abstract.release();  // NOLINT(bugprone-unused-return-value): `tree` is the same object
    return std::unique_ptr<octomap::OcTree>(tree);
  }
  fail(path, "unknown OctoMap extension (expected .bt or .ot)");
}

}  // namespace

OccupancyGrid sliceOctomap(const std::string& path, double z_min, double z_max) {
  if (!(z_max > z_min)) {
    fail(path, "floor slice: z_max = " + std::to_string(z_max) +
                   " must exceed z_min = " + std::to_string(z_min));
  }
  const auto tree = readTree(path);
  if (tree->size() == 0) fail(path, "the OctoMap is empty");
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  const double res = tree->getResolution();
  GridInfo info;
  info.resolution = res;
  info.origin_x = std::floor(x0 / res + 0.5) * res;  // voxel boundaries are multiples of res
  info.origin_y = std::floor(y0 / res + 0.5) * res;
  info.width = static_cast<int>(std::lround((x1 - info.origin_x) / res));
  info.height = static_cast<int>(std::lround((y1 - info.origin_y) / res));
  if (info.width <= 0 || info.height <= 0) fail(path, "the OctoMap has no horizontal extent");
  // The slice is held whole, a cell and two flags each, and the filter's wall map is built on
  // it: 2^30 cells (32768 a side, 3.3 km at 0.1 m) is beyond any floor. A tree whose extent is
  // its whole key range (a uniform tree, one node: 65536 voxels a side) asked for gigabytes
  // and minutes.
  constexpr double kMaxSliceCells = 1073741824.0;  // 2^30
  if (static_cast<double>(info.width) * info.height > kMaxSliceCells) {
    char size[160];
    std::snprintf(size, sizeof size, "%d x %d cells (%g x %g m at %g m)", info.width, info.height,
                  info.width * res, info.height * res, res);
    fail(path, std::string("the floor slice would be ") + size +
                   ", more than 2^30: is the tree's extent a building's?");
  }
  OccupancyGrid grid(info, OccupancyGrid::kUnknown);
  std::vector<uint8_t> occupied(grid.data().size(), 0), free(grid.data().size(), 0);
  bool any = false;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    const double cz = it.getZ();
    if (cz + half <= z_min || cz - half >= z_max) continue;  // leaf outside [z_min, z_max)
    const bool occ = tree->isNodeOccupied(*it);
    const int i0 = static_cast<int>(std::lround((it.getX() - half - info.origin_x) / res));
    const int j0 = static_cast<int>(std::lround((it.getY() - half - info.origin_y) / res));
    const int n = static_cast<int>(std::lround(it.getSize() / res));
    for (int j = j0; j < j0 + n; ++j) {
      for (int i = i0; i < i0 + n; ++i) {
        if (!grid.contains(i, j)) continue;
        (occ ? occupied : free)[grid.index(i, j)] = 1;
        any = true;
      }
    }
  }
  if (!any) {
    fail(path, "no voxel between z = " + std::to_string(z_min) + " and " + std::to_string(z_max) +
                   " m (check the floor heights)");
  }
  for (std::size_t k = 0; k < grid.data().size(); ++k) {
    if (occupied[k]) {
      grid.data()[k] = OccupancyGrid::kOccupied;
    } else if (free[k]) {
      grid.data()[k] = OccupancyGrid::kFree;
    }
  }
  return grid;
}

void writeOctomapBuilding(const std::string& path, const std::vector<OccupancyGrid>& floors,
                          const std::vector<double>& floor_heights) {
  if (floors.empty()) fail(path, "no floor to write");
  if (floor_heights.size() != floors.size()) {
    fail(path, "need one floor height per floor: " + std::to_string(floors.size()) + " floors, " +
                   std::to_string(floor_heights.size()) + " heights");
  }
  const double res = floors.front().resolution();
  for (std::size_t k = 0; k < floors.size(); ++k) {
    const auto& f = floors[k].info();
    if (std::fabs(f.resolution - res) > 1e-9 * res || f.origin_yaw != 0.0 ||
        f.origin_x != floors.front().info().origin_x ||
        f.origin_y != floors.front().info().origin_y) {
      fail(path, "floor " + std::to_string(k) +
                     ": every floor needs the same resolution and origin, and yaw 0");
    }
    if (!(floor_heights[k] >= res)) {
      fail(path, "floor " + std::to_string(k) + ": height " + std::to_string(floor_heights[k]) +
                     " m is below the resolution " + std::to_string(res) + " m");
    }
  }
  octomap::OcTree tree(res);
  {
    // OctoMap's keys are 16 bits: a voxel farther than 32768 resolutions from 0 is dropped by
    // updateNode without a word (an origin 1e6 m away wrote an empty map; a floor 1e6 m high
    // looped over layers it then dropped). The stack's corners must have keys.
    const GridInfo& g = floors.front().info();
    double top = 0.0;
    for (double h : floor_heights) top += h;
    const octomap::point3d low(g.origin_x + 0.5 * res, g.origin_y + 0.5 * res, 0.5 * res);
    const octomap::point3d high(g.origin_x + (g.width - 0.5) * res,
                                g.origin_y + (g.height - 0.5) * res, top - 0.5 * res);
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(low, key) || !tree.coordToKeyChecked(high, key)) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "the building (x %.6g to %.6g m, y %.6g to %.6g m, z 0 to %.6g m) does not fit "
                    "in an OctoMap at %.6g m resolution (32768 voxels either side of 0, +-%.6g m)",
                    g.origin_x, g.origin_x + g.width * res, g.origin_y, g.origin_y + g.height * res,
                    top, res, 32768.0 * res);
      fail(path, text);
    }
  }
  double base = 0.0;
  for (std::size_t k = 0; k < floors.size(); ++k) {
    const auto& g = floors[k];
    const int layers = static_cast<int>(std::floor(floor_heights[k] / res + 1e-9));
    for (int j = 0; j < g.height(); ++j) {
      for (int i = 0; i < g.width(); ++i) {
        const int v = g.at(i, j);
        const Eigen::Vector2d c = g.cellCenter(i, j);
        if (v >= 50 && v <= 100) {
          for (int l = 0; l < layers; ++l) {
            tree.updateNode(octomap::point3d(c.x(), c.y(), base + (l + 0.5) * res), true, true);
          }
        } else if (v >= 0 && v < 50) {
          tree.updateNode(octomap::point3d(c.x(), c.y(), base + 0.5 * res), false, true);
        }
      }
    }
    base += floor_heights[k];
  }
  tree.updateInnerOccupancy();
  const bool ok = endsWith(path, ".bt") ? tree.writeBinary(path)
                  : endsWith(path, ".ot")
                      ? tree.write(path)
                      : (fail(path, "unknown OctoMap extension (.bt, .ot)"), false);
  if (!ok) fail(path, "cannot write the OctoMap");
}

OccupancyGrid loadAnyMap(const std::string& path, double z_min, double z_max,
                         const LoadOptions& options, std::vector<std::string>* notes) {
  if (endsWith(path, ".bt") || endsWith(path, ".ot")) return sliceOctomap(path, z_min, z_max);
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) {
    LoadedMap loaded = loadMap(path, options);
    if (notes) notes->insert(notes->end(), loaded.notes.begin(), loaded.notes.end());
    return std::move(loaded.grid);
  }
  fail(path, "unknown map type (expected .yaml, .yml, .bt or .ot)");
}

}  // namespace io
}  // namespace pdr_localization
