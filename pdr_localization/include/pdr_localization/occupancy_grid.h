// Occupancy grid in the nav_msgs/OccupancyGrid layout, ROS-free.
//
// Frames and units: world (map frame) coordinates in metres, REP-103 ENU. The grid's origin is the
// world pose (x, y, yaw) of the lower-left corner of cell (0, 0); cell (i, j) covers the square
// [i, i+1) x [j, j+1) in grid units (one unit = resolution metres), i along the grid's x axis
// (columns), j along its y axis (rows), row 0 at the bottom (lowest y), as in OccupancyGrid.
// Cell values follow OccupancyGrid: 0 free, 100 occupied, 1..99 in between, -1 unknown (any value
// outside 0..100 is unknown).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace pdr_localization {

struct GridInfo {
  int width = 0;            // cells along x
  int height = 0;           // cells along y
  double resolution = 0.0;  // [m / cell]
  double origin_x = 0.0;    // [m] world position of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;    // [m]
  double origin_yaw = 0.0;  // [rad] counter-clockwise rotation of the grid in the world
};

class OccupancyGrid {
 public:
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  OccupancyGrid() = default;
  // A grid of the given size filled with `fill`. Throws std::invalid_argument on a non-positive
  // size or resolution.
  OccupancyGrid(const GridInfo& info, int8_t fill = kUnknown);

  const GridInfo& info() const { return info_; }
  int width() const { return info_.width; }
  int height() const { return info_.height; }
  double resolution() const { return info_.resolution; }

  bool contains(int i, int j) const {
    return i >= 0 && j >= 0 && i < info_.width && j < info_.height;
  }
  int8_t at(int i, int j) const { return data_[index(i, j)]; }
  void set(int i, int j, int8_t value) { data_[index(i, j)] = value; }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(info_.width) +
           static_cast<std::size_t>(i);
  }
  // Row-major, row 0 = bottom, as OccupancyGrid::data.
  const std::vector<int8_t>& data() const { return data_; }
  std::vector<int8_t>& data() { return data_; }

  // World [m] -> continuous grid coordinates [cells]; the cell is the floor of each component.
  Eigen::Vector2d worldToGrid(const Eigen::Vector2d& world) const {
    const double dx = world.x() - info_.origin_x;
    const double dy = world.y() - info_.origin_y;
    return Eigen::Vector2d((cos_yaw_ * dx + sin_yaw_ * dy) / info_.resolution,
                           (-sin_yaw_ * dx + cos_yaw_ * dy) / info_.resolution);
  }
  // Continuous grid coordinates [cells] -> world [m].
  Eigen::Vector2d gridToWorld(const Eigen::Vector2d& grid) const;
  // World position of the centre of cell (i, j).
  Eigen::Vector2d cellCenter(int i, int j) const {
    return gridToWorld(Eigen::Vector2d(i + 0.5, j + 0.5));
  }
  // Cell holding a world point (may lie outside the grid; check contains()).
  Eigen::Vector2i cellOf(const Eigen::Vector2d& world) const;

 private:
  GridInfo info_;
  std::vector<int8_t> data_;
  double cos_yaw_ = 1.0;
  double sin_yaw_ = 0.0;
};

}  // namespace pdr_localization
