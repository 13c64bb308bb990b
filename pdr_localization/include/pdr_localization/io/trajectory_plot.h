// Draws trajectories over a map into an RGB image, for the offline runner's and the demo's
// trajectory.png: the map's cells (free white, occupied black, unknown grey) and polylines and
// point clouds in world coordinates [m]. ROS-free.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "pdr_localization/map_image.h"
#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {
namespace io {

using Rgb = std::array<uint8_t, 3>;

// [m] of the map the trajectory plots (pdr_offline, pdr_report) show around what they draw.
constexpr double kPlotMargin = 5.0;

// The part of `map` that holds `points` (world [m]) with `margin` [m] around them, whole cells,
// clamped to the map: what a plot of a walk over a large floor plan is drawn over. The cells are
// the map's, the origin moves to the window's lower-left cell (along the map's own axes, so a
// rotated map stays rotated). No points, or a window wholly off the map: the whole map. Throws
// std::invalid_argument on a negative or non-finite margin or a non-finite point.
OccupancyGrid plotWindow(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& points,
                         double margin);

class TrajectoryPlot {
 public:
  // One image pixel per map cell, scaled up by `scale` (1-8) for thin maps.
  explicit TrajectoryPlot(const OccupancyGrid& map, int scale = 1);

  // A polyline through world points, `width` pixels wide.
  void drawPath(const std::vector<Eigen::Vector2d>& points, const Rgb& colour, int width = 3);
  // A dot of `radius` pixels at each world point.
  void drawPoints(const std::vector<Eigen::Vector2d>& points, const Rgb& colour, int radius = 1);
  // A ring marking a point (start, end).
  void drawMarker(const Eigen::Vector2d& point, const Rgb& colour, int radius = 6);

  const RasterImage& image() const { return image_; }

 private:
  Eigen::Vector2d toPixel(const Eigen::Vector2d& world) const;
  void disc(double px, double py, double radius, const Rgb& colour);

  const OccupancyGrid& map_;
  int scale_;
  RasterImage image_;
};

}  // namespace io
}  // namespace pdr_localization
