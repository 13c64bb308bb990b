// Synthetic floor plans for the filter tests: walls everywhere except the given free rectangles.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "pdr_localization/wall_map.h"

namespace pdr_localization {
namespace testing {

struct Rect {
  double x0, y0, x1, y1;  // [m] free area
};

// A grid of `width_m` x `height_m` at `res` with origin (0, 0): cells whose centre lies in one of
// the rectangles are free, the others occupied.
inline OccupancyGrid rectangles(double width_m, double height_m, double res,
                                const std::vector<Rect>& free) {
  GridInfo info;
  info.width = static_cast<int>(std::lround(width_m / res));
  info.height = static_cast<int>(std::lround(height_m / res));
  info.resolution = res;
  OccupancyGrid g(info, OccupancyGrid::kOccupied);
  for (int j = 0; j < info.height; ++j) {
    for (int i = 0; i < info.width; ++i) {
      const Eigen::Vector2d c = g.cellCenter(i, j);
      for (const auto& r : free) {
        if (c.x() > r.x0 && c.x() < r.x1 && c.y() > r.y0 && c.y() < r.y1) {
          g.set(i, j, OccupancyGrid::kFree);
        }
      }
    }
  }
  return g;
}

inline std::shared_ptr<const WallMap> wallMap(const OccupancyGrid& g) {
  return std::make_shared<WallMap>(g, WallMapConfig());
}

}  // namespace testing
}  // namespace pdr_localization
